/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The keys a model file may hold: the blocks, their fields with types,
 * defaults and ranges, and help for unknown keys (did-you-mean by edit
 * distance, keys that belong in another block). One table is the truth for
 * loading, printing and documentation. */
#ifndef CC_MODEL_SCHEMA_H
#define CC_MODEL_SCHEMA_H

#include <stddef.h>

#include "model.h"

typedef enum {
    CC_FIELD_REAL = 1, /* double */
    CC_FIELD_INT,      /* int */
    CC_FIELD_LONG,     /* long */
    CC_FIELD_U64,      /* unsigned long long */
    CC_FIELD_SPECIAL   /* read by hand in model.c (strings, enums, lists) */
} cc_field_type;

#define CC_FIELD_MIN_EXCLUSIVE 0x1u
#define CC_FIELD_MAX_EXCLUSIVE 0x2u
#define CC_FIELD_COMPUTED      0x4u /* default depends on other values (see help) */

typedef struct cc_field {
    const char *name;
    cc_field_type type;
    size_t offset; /* into cc_params for params:, into cc_model for other blocks */
    double default_value;
    double min, max;
    unsigned flags;
    const char *unit;
    const char *help;
} cc_field;

typedef struct cc_block {
    const char *name; /* "params", "cells", "run", "output"; "" for the top level */
    const cc_field *fields;
    size_t n_fields;
} cc_block;

/* The top level and every block with fixed keys (mechanisms is not one). */
extern const cc_block cc_model_blocks[];
extern const size_t cc_model_n_blocks;

const cc_block *cc_model_block(const char *name);
const cc_field *cc_block_field(const cc_block *b, const char *key);

/* The params: block's defaults, the paper's Table 1 (models/MODEL.md §9):
 * what a model file that sets no parameter runs with. */
cc_params cc_model_default_params(void);

/* Store v in the field f of the struct at base, as f's type (CC_FIELD_SPECIAL
 * fields are left as they are). */
void cc_field_store(const cc_field *f, void *base, double v);
/* Store v in a plugin's config as the parameter p's type; NAN stores "not
 * given": NAN for a real, CC_PARAM_UNSET_INT for an integer, 0 (false) for a
 * boolean. */
void cc_param_store(const cc_param_spec *p, void *config, double v);

/* The words a CC_FIELD_SPECIAL field accepts as a scalar, in the order of
 * its enum in model.h (polarity: random, split, ...), or NULL with *n = 0
 * when it takes no fixed words. The loader reads with them and the JSON
 * Schema (model_schema_json.h) lists them. */
const char *const *cc_field_choices(const char *block, const char *field, size_t *n);

/* The unit of the params: field `key` ("" when dimensionless), or NULL
 * when there is no such field (cc_model.param_unit). */
const char *cc_param_unit(const char *key);

/* Levenshtein distance between a and b. */
size_t cc_edit_distance(const char *a, const char *b);
/* The candidate closest to `key` when close enough to be a likely typo, else NULL. */
const char *cc_suggest(const char *key, const char *const *candidates, size_t n);
/* The block (other than `block`) holding a field named key, or NULL. */
const char *cc_key_home(const char *key, const char *block);

/* "> 0", ">= 1", "in (0, 1)", "in [1, 10000000]"; "" when unbounded. */
void cc_range_text(char *buf, size_t size, double min, double max, int min_exclusive,
                   int max_exclusive);

/* A key of params: that moved into the schema of the plugin of a kind
 * (ABI 2). The table names kinds, never plugins: an old `params.KEY` is
 * handed, with a warning, to the chosen plugin of that kind when its schema
 * declares KEY, and is an error naming that plugin otherwise (unless KEY is
 * still a field of params:, as k_w is until the boundary plugin that uses
 * it declares it). */
typedef struct cc_moved_key {
    const char *key;
    cc_kind kind;
} cc_moved_key;

/* The entry for `key`, or NULL. */
const cc_moved_key *cc_moved_key_find(const char *key);
/* The i-th entry, or NULL past the last. */
const cc_moved_key *cc_moved_key_at(size_t i);

#endif
