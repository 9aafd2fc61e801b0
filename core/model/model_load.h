/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Loading a model from YAML (models/MODEL.md, README "Model files"): every
 * key, type and range is checked before anything runs, and each problem is
 * reported as FILE:LINE:COL in a cc_diag. */
#ifndef CC_MODEL_LOAD_H
#define CC_MODEL_LOAD_H

#include <stddef.h>

#include "diag.h"
#include "model.h"
#include "plugin_registry.h"

/* Load and validate. `sets` are "KEY=VALUE" strings applied on top of the
 * file (by dotted path, validated the same way; errors name the option as
 * "--set KEY=VALUE"). Returns 0 on success; on failure returns -1, with
 * every problem found in diag, and leaves *model zeroed. */
int cc_model_load_file(cc_model *model, const char *path, const char *const *sets, size_t n_sets,
                       cc_plugin_registry *reg, cc_diag *diag);
int cc_model_load_text(cc_model *model, const char *source, const char *text,
                       const char *const *sets, size_t n_sets, cc_plugin_registry *reg,
                       cc_diag *diag);
/* A value for a dotted key taken from a node of a parsed YAML tree (an
 * entry of a sweep: block). It is applied after the --set overrides and
 * validated like them; diagnostics point at the node's FILE:LINE:COL. */
typedef struct cc_model_override {
    const char *key;                 /* dotted path, e.g. "params.k" */
    const struct cc_ynode *key_node; /* where errors about the path point */
    const struct cc_ynode *value;    /* copied into the model's tree */
} cc_model_override;

/* cc_model_load_text with overrides on top of the file and the sets. */
int cc_model_load_text_with(cc_model *model, const char *source, const char *text,
                            const char *const *sets, size_t n_sets,
                            const cc_model_override *overrides, size_t n_overrides,
                            cc_plugin_registry *reg, cc_diag *diag);
/* The largest model file read, in bytes (64 MiB), and the longest `name`. */
#define CC_MODEL_MAX_BYTES (64 * 1024 * 1024)
#define CC_MODEL_MAX_NAME  200

/* A model file's text, NUL-terminated and malloc'd; NULL after reporting
 * why it cannot be read (missing, larger than CC_MODEL_MAX_BYTES, a NUL
 * byte: at its FILE:LINE:COL) to diag. */
char *cc_model_read_file(const char *path, cc_diag *diag);

/* The embedded default model's YAML (models/cluster50_random.yaml). */
const char *cc_model_default_text(void);
void cc_model_free(cc_model *model);

#endif
