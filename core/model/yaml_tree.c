/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Reading YAML into a cc_ynode tree with libyaml's event parser, keeping
 * every node's position (core/model/yaml_tree.h). */
#include "yaml_tree.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#define CC_YAML_MAX_DEPTH 200

cc_ynode *cc_ynode_new(cc_ynode_type type, const char *origin, long line, long col)
{
    cc_ynode *n = calloc(1, sizeof *n);
    if (!n) return NULL;
    n->type = type;
    n->origin = origin;
    n->line = line;
    n->col = col;
    return n;
}

cc_ynode *cc_ynode_new_scalar(const char *value, int plain, const char *origin, long line, long col)
{
    cc_ynode *n = cc_ynode_new(CC_YNODE_SCALAR, origin, line, col);
    if (!n) return NULL;
    size_t len = strlen(value) + 1;
    n->value = malloc(len);
    if (!n->value) {
        free(n);
        return NULL;
    }
    memcpy(n->value, value, len);
    n->plain = plain;
    return n;
}

int cc_ynode_append(cc_ynode *node, cc_ynode *key, cc_ynode *item)
{
    if (node->n == node->cap) {
        size_t cap = node->cap ? 2 * node->cap : 4;
        cc_ynode **items = realloc(node->items, cap * sizeof *items);
        if (!items) return -1;
        node->items = items;
        if (node->type == CC_YNODE_MAP) {
            cc_ynode **keys = realloc(node->keys, cap * sizeof *keys);
            if (!keys) return -1;
            node->keys = keys;
        }
        node->cap = cap;
    }
    if (node->type == CC_YNODE_MAP) node->keys[node->n] = key;
    node->items[node->n++] = item;
    return 0;
}

cc_ynode *cc_ynode_get(const cc_ynode *map, const char *key, size_t *index)
{
    if (!map || map->type != CC_YNODE_MAP) return NULL;
    for (size_t i = 0; i < map->n; i++)
        if (strcmp(map->keys[i]->value, key) == 0) {
            if (index) *index = i;
            return map->items[i];
        }
    return NULL;
}

void cc_ynode_remove(cc_ynode *node, size_t i)
{
    if (i >= node->n) return;
    if (node->type == CC_YNODE_MAP) {
        cc_ynode_free(node->keys[i]);
        memmove(node->keys + i, node->keys + i + 1, (node->n - i - 1) * sizeof *node->keys);
    }
    cc_ynode_free(node->items[i]);
    memmove(node->items + i, node->items + i + 1, (node->n - i - 1) * sizeof *node->items);
    node->n--;
}

void cc_ynode_free(cc_ynode *node)
{
    if (!node) return;
    for (size_t i = 0; i < node->n; i++) {
        if (node->keys) cc_ynode_free(node->keys[i]);
        cc_ynode_free(node->items[i]);
    }
    free(node->keys);
    free(node->items);
    free(node->value);
    free(node);
}

int cc_ynode_is_null(const cc_ynode *node)
{
    if (!node || node->type != CC_YNODE_SCALAR || !node->plain) return 0;
    const char *v = node->value;
    return !*v || !strcmp(v, "~") || !strcmp(v, "null") || !strcmp(v, "Null") || !strcmp(v, "NULL");
}

const char *cc_ynode_describe(const cc_ynode *node)
{
    if (!node) return "nothing";
    if (node->type == CC_YNODE_MAP) return "a mapping";
    if (node->type == CC_YNODE_SEQ) return "a sequence";
    if (cc_ynode_is_null(node)) return "null";
    double v;
    int b, is_int;
    if (node->plain && cc_yaml_number(node->value, &v, &is_int)) return "a number";
    if (node->plain && cc_yaml_bool(node->value, &b)) return "a boolean";
    return "a string";
}

/* ---- scalar syntax ------------------------------------------------------ */

static int all_digits(const char *s, const char *set)
{
    if (!*s) return 0;
    for (; *s; s++)
        if (!strchr(set, *s)) return 0;
    return 1;
}

int cc_yaml_number(const char *text, double *value, int *is_integer)
{
    const char *s = text;
    double sign = 1.0;
    if (*s == '+' || *s == '-') {
        sign = *s == '-' ? -1.0 : 1.0;
        s++;
    }
    *is_integer = 0;
    if (!strcmp(s, ".inf") || !strcmp(s, ".Inf") || !strcmp(s, ".INF")) {
        *value = sign * HUGE_VAL;
        return 1;
    }
    if (s == text && (!strcmp(s, ".nan") || !strcmp(s, ".NaN") || !strcmp(s, ".NAN"))) {
        *value = NAN;
        return 1;
    }
    if ((s[0] == '0' && (s[1] == 'x' || s[1] == 'o')) && s == text) {
        int hex = s[1] == 'x';
        if (!all_digits(s + 2, hex ? "0123456789abcdefABCDEF" : "01234567")) return 0;
        errno = 0;
        unsigned long long u = strtoull(s + 2, NULL, hex ? 16 : 8);
        *value = errno == ERANGE ? HUGE_VAL : (double)u;
        *is_integer = 1;
        return 1;
    }
    /* Decimal: digits, at most one '.', an optional exponent; at least one digit
     * before the exponent. */
    const char *p = s;
    int digits = 0, dot = 0, exponent = 0;
    for (; *p; p++) {
        if (*p >= '0' && *p <= '9')
            digits++;
        else if (*p == '.' && !dot)
            dot = 1;
        else
            break;
    }
    if (!digits) return 0;
    if (*p == 'e' || *p == 'E') {
        exponent = 1;
        p++;
        if (*p == '+' || *p == '-') p++;
        if (!(*p >= '0' && *p <= '9')) return 0;
        while (*p >= '0' && *p <= '9')
            p++;
    }
    if (*p) return 0;
    *value = strtod(text, NULL); /* ERANGE gives +-HUGE_VAL: reported as not finite */
    *is_integer = !dot && !exponent;
    return 1;
}

int cc_yaml_bool(const char *text, int *value)
{
    static const char *const yes[] = {"true", "True", "TRUE", "yes", "Yes",
                                      "YES",  "on",   "On",   "ON"};
    static const char *const no[] = {"false", "False", "FALSE", "no", "No",
                                     "NO",    "off",   "Off",   "OFF"};
    for (size_t i = 0; i < sizeof yes / sizeof yes[0]; i++) {
        if (!strcmp(text, yes[i])) {
            *value = 1;
            return 1;
        }
        if (!strcmp(text, no[i])) {
            *value = 0;
            return 1;
        }
    }
    return 0;
}

void cc_text_position(const char *text, size_t offset, long *line, long *col)
{
    *line = 1;
    *col = 1;
    for (size_t i = 0; i < offset; i++) {
        unsigned char c = (unsigned char)text[i];
        if (c == '\n') {
            ++*line;
            *col = 1;
        } else if ((c & 0xC0) != 0x80) { /* not a UTF-8 continuation byte */
            ++*col;
        }
    }
}

/* ---- the event parser ---------------------------------------------------- */

typedef struct parse_ctx {
    yaml_parser_t parser;
    const char *text;
    size_t len;
    const char *origin;
    long col_offset;
    cc_diag *d;
    int failed;   /* a syntax error: stop reading */
    int reported; /* anything was reported */
} parse_ctx;

static long mark_line(const yaml_mark_t *m)
{
    return (long)m->line + 1;
}

static long mark_col(const parse_ctx *c, const yaml_mark_t *m)
{
    return (long)m->column + 1 + (m->line == 0 ? c->col_offset : 0);
}

/* Where a syntax error is. libyaml places an error at the end of the input
 * on the line after the last one even when the text has no final newline
 * (a --set value): put it just past the last character instead, so that
 * the position stays inside the text it names. */
static void error_pos(const parse_ctx *c, const yaml_mark_t *m, long *line, long *col)
{
    size_t newlines = 0, last_start = 0;
    for (size_t i = 0; i < c->len; i++)
        if (c->text[i] == '\n') {
            newlines++;
            last_start = i + 1;
        }
    yaml_mark_t end = {.index = c->len, .line = newlines, .column = c->len - last_start};
    if (m->line > newlines) m = &end;
    *line = mark_line(m);
    *col = mark_col(c, m);
}

static void syntax_error(parse_ctx *c)
{
    yaml_parser_t *p = &c->parser;
    c->failed = 1;
    c->reported = 1;
    const char *problem = p->problem ? p->problem : "malformed YAML";
    if (p->error == YAML_READER_ERROR) {
        /* an encoding problem: point at its byte */
        size_t at = p->problem_offset < c->len ? p->problem_offset : c->len;
        long line, col;
        cc_text_position(c->text, at, &line, &col);
        if (line == 1) col += c->col_offset;
        if (p->problem_value >= 0)
            cc_diag_error(c->d, c->origin, line, col,
                          "cannot read the YAML text: %s (0x%02X at offset %zu); expected "
                          "UTF-8 text",
                          problem, (unsigned)p->problem_value, at);
        else
            cc_diag_error(c->d, c->origin, line, col,
                          "cannot read the YAML text: %s (at offset %zu); expected UTF-8 text",
                          problem, at);
        return;
    }
    long line, col, context_line, context_col;
    error_pos(c, &p->problem_mark, &line, &col);
    error_pos(c, &p->context_mark, &context_line, &context_col);
    if (p->context)
        cc_diag_error(c->d, c->origin, line, col,
                      "YAML syntax error: %s (%s at line %ld, column %ld)", problem, p->context,
                      context_line, context_col);
    else
        cc_diag_error(c->d, c->origin, line, col, "YAML syntax error: %s", problem);
}

/* Next event into *e; 0 on success. */
static int next_event(parse_ctx *c, yaml_event_t *e)
{
    if (c->failed) return -1;
    if (!yaml_parser_parse(&c->parser, e)) {
        syntax_error(c);
        return -1;
    }
    return 0;
}

static cc_ynode *parse_node(parse_ctx *c, yaml_event_t *e, int depth);

/* Read the rest of a mapping or sequence whose start event was `start`. */
static cc_ynode *parse_collection(parse_ctx *c, cc_ynode *node, int depth)
{
    int is_map = node->type == CC_YNODE_MAP;
    for (;;) {
        yaml_event_t e;
        if (next_event(c, &e) != 0) return node;
        if (e.type == YAML_MAPPING_END_EVENT || e.type == YAML_SEQUENCE_END_EVENT) {
            yaml_event_delete(&e);
            return node;
        }
        cc_ynode *first = parse_node(c, &e, depth + 1);
        if (!first) return node;
        if (!is_map) {
            if (cc_ynode_append(node, NULL, first) != 0) cc_ynode_free(first);
            continue;
        }
        yaml_event_t ve;
        if (next_event(c, &ve) != 0) {
            cc_ynode_free(first);
            return node;
        }
        cc_ynode *value = parse_node(c, &ve, depth + 1);
        if (!value) {
            cc_ynode_free(first);
            return node;
        }
        if (first->type != CC_YNODE_SCALAR) {
            c->reported = 1;
            cc_diag_error(c->d, c->origin, first->line, first->col,
                          "expected a plain key, got %s as a key", cc_ynode_describe(first));
            cc_ynode_free(first);
            cc_ynode_free(value);
            continue;
        }
        size_t at;
        if (cc_ynode_get(node, first->value, &at)) {
            c->reported = 1;
            cc_diag_error(c->d, c->origin, first->line, first->col,
                          "duplicate key '%s' (first given at line %ld, column %ld)", first->value,
                          node->keys[at]->line, node->keys[at]->col);
            cc_ynode_free(first);
            cc_ynode_free(value);
            continue;
        }
        if (cc_ynode_append(node, first, value) != 0) {
            cc_ynode_free(first);
            cc_ynode_free(value);
        }
    }
}

/* Build the node starting with event e (consumed). NULL after a syntax error. */
static cc_ynode *parse_node(parse_ctx *c, yaml_event_t *e, int depth)
{
    long line = mark_line(&e->start_mark), col = mark_col(c, &e->start_mark);
    cc_ynode *node = NULL;
    if (depth > CC_YAML_MAX_DEPTH) {
        c->failed = c->reported = 1;
        cc_diag_error(c->d, c->origin, line, col, "YAML nested deeper than %d levels",
                      CC_YAML_MAX_DEPTH);
        yaml_event_delete(e);
        return NULL;
    }
    switch (e->type) {
    case YAML_SCALAR_EVENT: {
        int plain = e->data.scalar.style == YAML_PLAIN_SCALAR_STYLE && !e->data.scalar.tag;
        node = cc_ynode_new_scalar((const char *)e->data.scalar.value, plain, c->origin, line, col);
        break;
    }
    case YAML_ALIAS_EVENT:
        c->reported = 1;
        cc_diag_error(c->d, c->origin, line, col,
                      "YAML aliases (*%s) are not supported in model files; write the value out",
                      (const char *)e->data.alias.anchor);
        node = cc_ynode_new_scalar("", 1, c->origin, line, col);
        break;
    case YAML_MAPPING_START_EVENT:
    case YAML_SEQUENCE_START_EVENT:
        node = cc_ynode_new(e->type == YAML_MAPPING_START_EVENT ? CC_YNODE_MAP : CC_YNODE_SEQ,
                            c->origin, line, col);
        yaml_event_delete(e);
        if (!node) return NULL;
        return parse_collection(c, node, depth);
    default:
        break;
    }
    yaml_event_delete(e);
    return node;
}

int cc_yaml_parse(const char *text, size_t len, const char *origin, long col_offset, cc_diag *d,
                  cc_ynode **root)
{
    parse_ctx c = {.text = text, .len = len, .origin = origin, .col_offset = col_offset, .d = d};
    *root = NULL;
    if (!yaml_parser_initialize(&c.parser)) {
        cc_diag_error(d, origin, 0, 0, "cannot start the YAML parser");
        return -1;
    }
    yaml_parser_set_input_string(&c.parser, (const unsigned char *)text, len);
    int documents = 0;
    for (;;) {
        yaml_event_t e;
        if (next_event(&c, &e) != 0) break;
        yaml_event_type_t type = e.type;
        if (type == YAML_STREAM_END_EVENT) {
            yaml_event_delete(&e);
            break;
        }
        if (type == YAML_DOCUMENT_START_EVENT && documents++ > 0) {
            c.reported = 1;
            cc_diag_error(d, origin, mark_line(&e.start_mark), mark_col(&c, &e.start_mark),
                          "a second YAML document; a model holds exactly one");
            yaml_event_delete(&e);
            break;
        }
        if (type == YAML_DOCUMENT_START_EVENT || type == YAML_DOCUMENT_END_EVENT ||
            type == YAML_STREAM_START_EVENT) {
            yaml_event_delete(&e);
            continue;
        }
        cc_ynode *node = parse_node(&c, &e, 0);
        if (node && !*root)
            *root = node;
        else
            cc_ynode_free(node);
    }
    yaml_parser_delete(&c.parser);
    return c.failed ? -1 : c.reported ? 1 : 0;
}

cc_ynode *cc_ynode_clone(const cc_ynode *node)
{
    if (!node) return NULL;
    cc_ynode *c = node->type == CC_YNODE_SCALAR
                      ? cc_ynode_new_scalar(node->value ? node->value : "", node->plain,
                                            node->origin, node->line, node->col)
                      : cc_ynode_new(node->type, node->origin, node->line, node->col);
    if (!c) return NULL;
    for (size_t i = 0; i < node->n; i++) {
        cc_ynode *k = node->keys ? cc_ynode_clone(node->keys[i]) : NULL;
        cc_ynode *v = cc_ynode_clone(node->items[i]);
        if (!v || (node->keys && !k) || cc_ynode_append(c, k, v) != 0) {
            cc_ynode_free(k);
            cc_ynode_free(v);
            cc_ynode_free(c);
            return NULL;
        }
    }
    return c;
}

static void flow_put(char *buf, size_t size, size_t *len, const char *s)
{
    size_t n = strlen(s);
    if (*len + 1 >= size) return;
    if (n > size - 1 - *len) n = size - 1 - *len;
    memcpy(buf + *len, s, n);
    *len += n;
    buf[*len] = '\0';
}

static void flow_scalar(const cc_ynode *n, char *buf, size_t size, size_t *len)
{
    if (n->plain) {
        flow_put(buf, size, len, n->value);
        return;
    }
    flow_put(buf, size, len, "\"");
    for (const char *p = n->value; *p; p++) {
        char one[3] = {*p, 0, 0};
        if (*p == '"' || *p == '\\') {
            one[0] = '\\';
            one[1] = *p;
        }
        flow_put(buf, size, len, one);
    }
    flow_put(buf, size, len, "\"");
}

static void flow_node(const cc_ynode *n, char *buf, size_t size, size_t *len)
{
    if (n->type == CC_YNODE_SCALAR) {
        flow_scalar(n, buf, size, len);
        return;
    }
    int map = n->type == CC_YNODE_MAP;
    flow_put(buf, size, len, map ? "{" : "[");
    for (size_t i = 0; i < n->n; i++) {
        if (i) flow_put(buf, size, len, ", ");
        if (map) {
            flow_scalar(n->keys[i], buf, size, len);
            flow_put(buf, size, len, ": ");
        }
        flow_node(n->items[i], buf, size, len);
    }
    flow_put(buf, size, len, map ? "}" : "]");
}

void cc_ynode_flow(const cc_ynode *node, char *buf, size_t size)
{
    size_t len = 0;
    if (size == 0) return;
    buf[0] = '\0';
    if (node) flow_node(node, buf, size, &len);
}
