/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Reading and expanding a sweep: block (core/model/sweep.h). */
#include "sweep.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model_schema.h"
#include "model_set.h"

/* Every point is loaded and validated before anything runs and keeps its
 * own model (with the model's text): the size a sweep may have. */
#define CC_SWEEP_MAX_POINTS 100000
#define CC_SWEEP_MAX_BYTES  4e9

static void error_at(cc_diag *d, const cc_ynode *n, const char *fmt, const char *a, const char *b)
{
    char msg[512];
    snprintf(msg, sizeof msg, fmt, a, b);
    cc_diag_error(d, n->origin, n->line, n->col, "%s", msg);
}

static int add_key(cc_sweep *s, const cc_ynode *key, const cc_ynode *list, cc_diag *d)
{
    const char *k = key->value;
    const char *dot = strchr(k, '.');
    if (!dot || dot == k || dot[1] == '\0') {
        error_at(d, key,
                 "sweep key '%s' must be a dotted path to a model key, e.g. params.k or "
                 "run.seed%s",
                 k, "");
        return -1;
    }
    if (strncmp(k, "sweep.", 6) == 0) {
        error_at(d, key, "sweep key '%s': a sweep cannot sweep itself%s", k, "");
        return -1;
    }
    for (size_t i = 0; i < s->n_keys; i++)
        if (strcmp(s->keys[i], k) == 0) {
            char where[64];
            snprintf(where, sizeof where, "line %ld", s->key_nodes[i]->line);
            error_at(d, key, "sweep key '%s' is swept twice (first at %s)", k, where);
            return -1;
        }
    if (list->type != CC_YNODE_SEQ) {
        error_at(d, list, "sweep values of '%s' must be a list, e.g. %s: [0.5, 1, 2]", k, k);
        return -1;
    }
    if (list->n == 0) {
        error_at(d, list, "sweep values of '%s' are an empty list; expected at least one%s", k, "");
        return -1;
    }
    size_t n = s->n_keys + 1;
    char **keys = realloc(s->keys, n * sizeof *keys);
    if (keys) s->keys = keys;
    const cc_ynode **kn = realloc(s->key_nodes, n * sizeof *kn);
    if (kn) s->key_nodes = kn;
    const cc_ynode **ln = realloc(s->lists, n * sizeof *ln);
    if (ln) s->lists = ln;
    char *copy = keys && kn && ln ? malloc(strlen(k) + 1) : NULL;
    if (!copy) {
        cc_diag_error(d, key->origin, key->line, key->col, "out of memory");
        return -1;
    }
    strcpy(copy, k);
    s->keys[s->n_keys] = copy;
    s->key_nodes[s->n_keys] = key;
    s->lists[s->n_keys] = list;
    s->n_keys = n;
    return 0;
}

static int add_factor(cc_sweep *s, size_t first_key, size_t n_values, cc_diag *d,
                      const cc_ynode *at)
{
    cc_sweep_factor *f = realloc(s->factors, (s->n_factors + 1) * sizeof *f);
    if (!f) {
        cc_diag_error(d, at->origin, at->line, at->col, "out of memory");
        return -1;
    }
    s->factors = f;
    f[s->n_factors++] = (cc_sweep_factor){
        .n_values = n_values, .first_key = first_key, .n_keys = s->n_keys - first_key};
    return 0;
}

/* One zip group: a mapping of keys to lists of the same length. */
static int read_zip_group(cc_sweep *s, const cc_ynode *g, cc_diag *d)
{
    if (g->type != CC_YNODE_MAP || g->n == 0) {
        error_at(d, g,
                 "'zip' must be a mapping of keys to lists of equal length (or a list of such "
                 "mappings), got %s%s",
                 g->type == CC_YNODE_MAP ? "an empty mapping" : cc_ynode_describe(g), "");
        return -1;
    }
    size_t first = s->n_keys;
    int rc = 0;
    for (size_t i = 0; i < g->n; i++) {
        if (add_key(s, g->keys[i], g->items[i], d) != 0) {
            rc = -1;
            continue;
        }
        const cc_ynode *list = g->items[i], *first_list = s->lists[first];
        if (list->n != first_list->n) {
            char msg[512];
            snprintf(msg, sizeof msg,
                     "zipped lists must have equal lengths: '%s' has %zu values but '%s' "
                     "(line %ld) has %zu",
                     g->keys[i]->value, list->n, s->keys[first], s->key_nodes[first]->line,
                     first_list->n);
            cc_diag_error(d, list->origin, list->line, list->col, "%s", msg);
            rc = -1;
        }
    }
    if (rc == 0) rc = add_factor(s, first, s->lists[first]->n, d, g);
    return rc;
}

/* The number of points, the product of the factors' lengths, counted
 * without overflow (the product stops growing once past the limit). */
static size_t product_of_factors(const cc_sweep *s, int *over)
{
    size_t n = 1;
    *over = 0;
    for (size_t f = 0; f < s->n_factors; f++) {
        size_t v = s->factors[f].n_values;
        if (v && n > CC_SWEEP_MAX_POINTS / v) {
            *over = 1;
            return n;
        }
        n *= v;
    }
    return n;
}

/* The factors' lengths as "3 x 2 x 2" (truncated to fit). */
static void factor_text(const cc_sweep *s, char *buf, size_t size)
{
    size_t len = 0;
    buf[0] = '\0';
    for (size_t f = 0; f < s->n_factors && len + 1 < size; f++)
        len += (size_t)snprintf(buf + len, size - len, "%s%zu", f ? " x " : "",
                                s->factors[f].n_values);
    if (len >= size && size > 4) strcpy(buf + size - 4, "...");
}

/* Count the points and refuse a sweep above the limit before anything is
 * allocated for them. */
static int count_points(cc_sweep *s, const cc_ynode *at, cc_diag *d)
{
    int over;
    size_t n = product_of_factors(s, &over);
    if (over || n > CC_SWEEP_MAX_POINTS) {
        char factors[128];
        factor_text(s, factors, sizeof factors);
        cc_diag_error(d, at->origin, at->line, at->col,
                      "'sweep' has more than %d points (%s); expected at most %d: sweep "
                      "fewer values, or split it into several model files",
                      CC_SWEEP_MAX_POINTS, factors, CC_SWEEP_MAX_POINTS);
        return -1;
    }
    s->n_points = n;
    return 0;
}

static int read_block(cc_sweep *s, const cc_ynode *sweep_key, const cc_ynode *block, cc_diag *d)
{
    if (block->type != CC_YNODE_MAP) {
        error_at(d, block, "'sweep' must be a mapping with 'product:' and/or 'zip:', got %s%s",
                 cc_ynode_describe(block), "");
        return -1;
    }
    static const char *const parts[] = {"product", "zip"};
    int rc = 0;
    for (size_t i = 0; i < block->n; i++) {
        const cc_ynode *key = block->keys[i], *v = block->items[i];
        if (strcmp(key->value, "product") == 0) {
            if (v->type != CC_YNODE_MAP || v->n == 0) {
                error_at(d, v,
                         "'product' must be a mapping of keys to lists, e.g. "
                         "{params.k: [0.5, 1, 2]}, got %s%s",
                         v->type == CC_YNODE_MAP ? "an empty mapping" : cc_ynode_describe(v), "");
                rc = -1;
                continue;
            }
            for (size_t j = 0; j < v->n; j++) {
                size_t first = s->n_keys;
                if (add_key(s, v->keys[j], v->items[j], d) != 0 ||
                    add_factor(s, first, v->items[j]->n, d, v) != 0)
                    rc = -1;
            }
        } else if (strcmp(key->value, "zip") == 0) {
            if (v->type == CC_YNODE_SEQ) {
                if (v->n == 0) {
                    error_at(d, v, "'zip' is an empty list%s%s", "", "");
                    rc = -1;
                }
                for (size_t j = 0; j < v->n; j++)
                    if (read_zip_group(s, v->items[j], d) != 0) rc = -1;
            } else if (read_zip_group(s, v, d) != 0) {
                rc = -1;
            }
        } else {
            const char *near = cc_suggest(key->value, parts, 2);
            if (near)
                error_at(d, key, "unknown key '%s' in 'sweep'; did you mean '%s'?", key->value,
                         near);
            else
                error_at(d, key, "unknown key '%s' in 'sweep'; expected product or zip%s",
                         key->value, "");
            rc = -1;
        }
    }
    if (rc == 0 && s->n_factors == 0) {
        error_at(d, block, "'sweep' has no values; expected product: and/or zip:%s%s", "", "");
        rc = -1;
    }
    if (rc != 0) return -1;
    return count_points(s, sweep_key, d);
}

int cc_sweep_read(cc_sweep *s, const char *source, const char *text, const char *const *sets,
                  size_t n_sets, cc_diag *d)
{
    memset(s, 0, sizeof *s);
    s->n_points = 1;
    cc_diag scratch = {0}; /* the loader reports these problems itself */
    cc_yaml_parse(text, strlen(text), source, 0, &scratch, &s->root);
    s->labels = calloc(n_sets ? n_sets : 1, sizeof *s->labels);
    if (!s->labels) {
        cc_diag_free(&scratch);
        cc_diag_error(d, source, 0, 0, "out of memory");
        return -1;
    }
    for (size_t i = 0; i < n_sets; i++) {
        size_t n = strlen(sets[i]) + 7;
        if (!(s->labels[i] = malloc(n))) break;
        s->n_labels = i + 1;
        snprintf(s->labels[i], n, "--set %s", sets[i]);
        cc_model_apply_set(&s->root, sets[i], s->labels[i], source, &scratch);
    }
    cc_diag_free(&scratch);
    size_t at = 0;
    const cc_ynode *block =
        s->root && s->root->type == CC_YNODE_MAP ? cc_ynode_get(s->root, "sweep", &at) : NULL;
    if (!block || cc_ynode_is_null(block)) return 0;
    const cc_ynode *key = s->root->keys[at];
    s->present = 1;
    if (read_block(s, key, block, d) != 0) return -1;
    /* every point keeps a copy of the model's text */
    double bytes = (double)s->n_points * ((double)strlen(text) + 4096.0);
    if (bytes > CC_SWEEP_MAX_BYTES) {
        cc_diag_error(d, key->origin, key->line, key->col,
                      "'sweep': its %zu points would hold about %.1f GB (each keeps the model's "
                      "%zu-byte text); expected at most %.0f GB: sweep fewer values or shorten "
                      "the model file",
                      s->n_points, bytes / 1e9, strlen(text), CC_SWEEP_MAX_BYTES / 1e9);
        return -1;
    }
    return 0;
}

void cc_sweep_point(const cc_sweep *s, size_t p, cc_model_override *out)
{
    for (size_t f = s->n_factors; f-- > 0;) {
        const cc_sweep_factor *fac = &s->factors[f];
        size_t v = p % fac->n_values;
        p /= fac->n_values;
        for (size_t k = fac->first_key; k < fac->first_key + fac->n_keys; k++)
            out[k] = (cc_model_override){
                .key = s->keys[k], .key_node = s->key_nodes[k], .value = s->lists[k]->items[v]};
    }
}

void cc_sweep_free(cc_sweep *s)
{
    for (size_t i = 0; i < s->n_keys; i++)
        free(s->keys[i]);
    free(s->keys);
    free(s->key_nodes);
    free(s->lists);
    free(s->factors);
    cc_ynode_free(s->root);
    for (size_t i = 0; i < s->n_labels; i++)
        free(s->labels[i]);
    free(s->labels);
    memset(s, 0, sizeof *s);
}

/* A growing string; failed once memory ran out. */
typedef struct text_buf {
    char *s;
    size_t len, cap;
    int failed;
} text_buf;

static void put(text_buf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void put(text_buf *b, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (b->failed || n < 0) return;
    if (b->len + (size_t)n + 1 > b->cap) {
        size_t cap = b->cap ? b->cap : 64;
        while (b->len + (size_t)n + 1 > cap)
            cap *= 2;
        char *g = realloc(b->s, cap);
        if (!g) {
            b->failed = 1;
            return;
        }
        b->s = g;
        b->cap = cap;
    }
    va_start(ap, fmt);
    vsnprintf(b->s + b->len, b->cap - b->len, fmt, ap);
    va_end(ap);
    b->len += (size_t)n;
}

char *cc_sweep_ablation_set(const char *source, const char *text, const char *const *sets,
                            size_t n_sets, const char *const *kinds, const char *const *base_names,
                            const char *const *off_names, size_t n, cc_diag *d)
{
    /* the tree with the sets applied (its sweep block, if any, unused) */
    cc_sweep s;
    cc_diag scratch = {0};
    cc_sweep_read(&s, source, text, sets, n_sets, &scratch);
    cc_diag_free(&scratch);
    const cc_ynode *mech =
        s.root && s.root->type == CC_YNODE_MAP ? cc_ynode_get(s.root, "mechanisms", NULL) : NULL;
    if (mech && mech->type != CC_YNODE_MAP) mech = NULL;
    text_buf b = {0};
    int bad = 0;
    put(&b, "sweep={zip: {");
    for (size_t i = 0; i < n && !bad; i++) {
        for (size_t j = 0; j < i; j++)
            if (!strcmp(kinds[i], kinds[j])) {
                cc_diag_error(d, source, 0, 0, "--ablate names '%s' twice", kinds[i]);
                bad = 1;
            }
        char base[4096];
        const cc_ynode *block = mech ? cc_ynode_get(mech, kinds[i], NULL) : NULL;
        if (block && !cc_ynode_is_null(block))
            cc_ynode_flow(block, base, sizeof base);
        else
            snprintf(base, sizeof base, "%s", base_names[i]);
        if (!bad && strlen(base) + 1 >= sizeof base) {
            cc_diag_error(d, source, 0, 0, "--ablate: the mechanisms.%s block is too long",
                          kinds[i]);
            bad = 1;
        }
        put(&b, "%smechanisms.%s: [%s", i ? ", " : "", kinds[i], base);
        for (size_t p = 0; p < n; p++)
            put(&b, ", %s", p == i ? off_names[i] : base);
        put(&b, "]");
    }
    put(&b, "}}");
    cc_sweep_free(&s);
    if (b.failed && !bad) cc_diag_error(d, source, 0, 0, "out of memory");
    if (bad || b.failed) {
        free(b.s);
        return NULL;
    }
    return b.s;
}
