/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The JSON Schema (draft 2020-12) of model files, generated from the key
 * table (model_schema.c) and, on request, from the schema of every plugin
 * the registry finds: what `cellclutch schema [--plugins]` prints, for
 * editors (yaml-language-server) and other tools to complete and check
 * model files. The loader stays the judge: the schema cannot express the
 * checks across keys (a polarity list's length against count, overlapping
 * cells, moved keys against the chosen plugin). */
#ifndef CC_MODEL_SCHEMA_JSON_H
#define CC_MODEL_SCHEMA_JSON_H

#include <stdio.h>

#include "cellclutch/error.h"
#include "plugin_registry.h"

/* Write the schema to out. reg NULL: mechanisms name any plugin and take
 * any parameters; otherwise `plugin` is one of the plugins reg lists (or a
 * path to a .so) and each plugin's block takes exactly its parameters, with
 * their types, units, defaults, ranges and help. 0, or -1 with a message
 * when a write failed or the key table has a field the generator cannot
 * describe. */
int cc_model_schema_json(FILE *out, cc_plugin_registry *reg, cc_error *err);

#endif
