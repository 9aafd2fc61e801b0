/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A parsed YAML document as a plain tree of nodes that remember where they
 * came from (origin label, 1-based line and column), so that every later
 * check can point at the text at fault. Mapping keys are scalars and unique
 * (a duplicate is reported and dropped); aliases are not supported. */
#ifndef CC_YAML_TREE_H
#define CC_YAML_TREE_H

#include <stddef.h>

#include "diag.h"

typedef enum { CC_YNODE_SCALAR = 1, CC_YNODE_MAP = 2, CC_YNODE_SEQ = 3 } cc_ynode_type;

typedef struct cc_ynode cc_ynode;
struct cc_ynode {
    cc_ynode_type type;
    const char *origin; /* file name or "--set KEY=VALUE"; not owned */
    long line, col;     /* 1-based */
    char *value;        /* scalar text (NUL-terminated) */
    int plain;          /* scalar written without quotes or tag: may be a number, bool or null */
    size_t n, cap;      /* children */
    cc_ynode **keys;    /* mapping keys (scalars), n entries; NULL for sequences */
    cc_ynode **items;   /* mapping values or sequence items */
};

/* Parse `text` (len bytes). Nodes get `origin` and 1-based positions;
 * `col_offset` is added to the columns of the first line (for a value cut
 * out of a longer string). Syntax errors, duplicate keys and aliases are
 * reported to d. *root is NULL for a stream without a document. Returns 0
 * when nothing was reported; 1 when duplicates or aliases were reported but
 * the tree is otherwise complete; -1 after a syntax error (*root then holds
 * what was read before it, or NULL). */
int cc_yaml_parse(const char *text, size_t len, const char *origin, long col_offset, cc_diag *d,
                  cc_ynode **root);

cc_ynode *cc_ynode_new(cc_ynode_type type, const char *origin, long line, long col);
cc_ynode *cc_ynode_new_scalar(const char *value, int plain, const char *origin, long line,
                              long col);
/* Append to a mapping (key non-NULL) or sequence (key NULL); 0 on success. */
int cc_ynode_append(cc_ynode *node, cc_ynode *key, cc_ynode *item);
/* The value of `key` in mapping `map` (NULL when absent or map is not a
 * mapping); *index, when given, receives its position. */
cc_ynode *cc_ynode_get(const cc_ynode *map, const char *key, size_t *index);
/* Remove (and free) entry i of a mapping or sequence. */
void cc_ynode_remove(cc_ynode *node, size_t i);
void cc_ynode_free(cc_ynode *node);
/* A deep copy that keeps every node's origin and position; NULL when out of
 * memory. */
cc_ynode *cc_ynode_clone(const cc_ynode *node);
/* The node as one line of flow YAML ("0.5", "[1, -1]", "{plugin: none}"),
 * truncated to fit size bytes. */
void cc_ynode_flow(const cc_ynode *node, char *buf, size_t size);

/* A plain scalar "", "~", "null", "Null" or "NULL". */
int cc_ynode_is_null(const cc_ynode *node);
/* "a mapping", "a sequence", "null", "a number", "a boolean" or "a string". */
const char *cc_ynode_describe(const cc_ynode *node);

/* Number syntax of a plain scalar (YAML 1.2 core schema: decimal, 0x, 0o,
 * .inf, .nan). Returns 1 and the value (*is_integer set for an integer
 * literal), 0 when the text is not a number. */
int cc_yaml_number(const char *text, double *value, int *is_integer);
/* The 1-based line and column of byte `offset` of `text` (columns count
 * UTF-8 characters, as the parser's do). */
void cc_text_position(const char *text, size_t offset, long *line, long *col);

/* true/false (also True, TRUE, yes, no, on, off): 1 and *value, else 0. */
int cc_yaml_bool(const char *text, int *value);

#endif
