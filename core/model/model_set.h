/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `--set KEY=VALUE` overrides applied to a parsed model tree before it is
 * validated, so an override is checked exactly like the file. */
#ifndef CC_MODEL_SET_H
#define CC_MODEL_SET_H

#include "diag.h"
#include "yaml_tree.h"

/* Apply `set` ("KEY=VALUE", KEY a dotted path, VALUE a YAML flow node) to
 * *root, creating missing mappings. `label` ("--set KEY=VALUE") is the origin
 * of the new nodes and of diagnostics, whose columns count in the label; it
 * must outlive the tree. `file_origin` is the origin of the file's nodes:
 * when the override changes mechanisms.KIND.plugin, the block's other keys
 * from the file are dropped with a warning. Returns 0, or -1 after reporting. */
int cc_model_apply_set(cc_ynode **root, const char *set, const char *label, const char *file_origin,
                       cc_diag *d);

/* The same for a value node already parsed (a sweep entry): `value` is
 * taken over and put at the dotted `key` (key_len bytes). Diagnostics about
 * the path point at (origin, line, col + offset of the segment in key). */
int cc_model_set_node(cc_ynode **root, const char *key, size_t key_len, cc_ynode *value,
                      const char *origin, long line, long col, const char *file_origin, cc_diag *d);

#endif
