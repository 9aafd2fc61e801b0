/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Loading a model: YAML text -> tree (yaml_tree.c) -> --set overrides
 * (model_set.c) -> every key checked against the schema (model_schema.c) and
 * the plugins' own schemas -> a filled cc_model (core/engine/model.h). Every
 * problem is reported with FILE:LINE:COL; loading goes on after an error so
 * that one pass reports them all. */
#include "model_load.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model_schema.h"
#include "model_set.h"
#include "plugin_kinds.h"
#include "yaml_tree.h"

/* The mechanism a model gets for a kind it does not name: the paper's. */
static const char *default_plugin(cc_kind kind)
{
    return cc_kind_info_of(kind)->default_plugin;
}

typedef struct loader {
    cc_model *m;
    cc_diag *d;
    cc_plugin_registry *reg;
    const cc_ynode *polarity_node;
    const cc_ynode *count_node;
    const cc_ynode *params_map; /* the params: block, for keys that moved to a plugin */
} loader;

static char *dup_text(const char *s)
{
    size_t n = strlen(s) + 1;
    char *c = malloc(n);
    if (c) memcpy(c, s, n);
    return c;
}

/* Report at the place of node n. */
#define error_at(ld, n, ...) cc_diag_error((ld)->d, (n)->origin, (n)->line, (n)->col, __VA_ARGS__)
#define warning_at(ld, n, ...)                                                                     \
    cc_diag_warning((ld)->d, (n)->origin, (n)->line, (n)->col, __VA_ARGS__)

/* "unknown key 'X' in BLOCK; did you mean 'Y'?" with the candidates listed
 * when nothing is close. */
static void unknown_key(loader *ld, const cc_ynode *key, const char *block,
                        const char *const *names, size_t n_names)
{
    const char *near = cc_suggest(key->value, names, n_names);
    const char *home = block ? cc_key_home(key->value, block) : NULL;
    char where[96];
    if (block && block[0])
        snprintf(where, sizeof where, " in '%s'", block);
    else if (block)
        snprintf(where, sizeof where, " at the top level");
    else
        where[0] = '\0';
    if (near) {
        error_at(ld, key, "unknown key '%s'%s; did you mean '%s'?", key->value, where, near);
    } else if (home) {
        error_at(ld, key, "unknown key '%s'%s; it belongs in '%s:'", key->value, where, home);
    } else {
        char list[512] = "";
        size_t len = 0;
        for (size_t i = 0; i < n_names && len + 1 < sizeof list; i++)
            len += (size_t)snprintf(list + len, sizeof list - len, "%s%s", i ? ", " : "", names[i]);
        error_at(ld, key, "unknown key '%s'%s; expected one of: %s", key->value, where, list);
    }
}

/* A number from a plain scalar; reports and returns -1 otherwise. */
static int read_number(loader *ld, const cc_ynode *v, const char *key, int want_integer,
                       double *out)
{
    int is_integer = 0;
    if (v->type != CC_YNODE_SCALAR || !v->plain || cc_ynode_is_null(v) ||
        !cc_yaml_number(v->value, out, &is_integer)) {
        error_at(ld, v, "'%s' must be %s, got %s%s%s%s", key,
                 want_integer ? "an integer" : "a number", cc_ynode_describe(v),
                 v->type == CC_YNODE_SCALAR ? " '" : "", v->type == CC_YNODE_SCALAR ? v->value : "",
                 v->type == CC_YNODE_SCALAR ? "'" : "");
        return -1;
    }
    if (!isfinite(*out)) {
        error_at(ld, v, "'%s' must be a finite number, got %s", key, v->value);
        return -1;
    }
    if (want_integer && !is_integer && *out != floor(*out)) {
        error_at(ld, v, "'%s' must be an integer, got %s", key, v->value);
        return -1;
    }
    return 0;
}

static int check_range(loader *ld, const cc_ynode *v, const char *key, double x, double min,
                       double max, int min_excl, int max_excl)
{
    int below = min_excl ? !(x > min) : !(x >= min);
    int above = max_excl ? !(x < max) : !(x <= max);
    if (below || above) {
        char range[128];
        cc_range_text(range, sizeof range, min, max, min_excl, max_excl);
        error_at(ld, v, "'%s' = %s is out of range; expected %s", key, v->value, range);
        return -1;
    }
    return 0;
}

static int read_string(loader *ld, const cc_ynode *v, const char *key, const char **out)
{
    if (v->type != CC_YNODE_SCALAR || cc_ynode_is_null(v) || v->value[0] == '\0') {
        error_at(ld, v, "'%s' must be a non-empty string, got %s", key, cc_ynode_describe(v));
        return -1;
    }
    *out = v->value;
    return 0;
}

/* A scalar that must be one of `choices`; returns its index or -1. */
static int read_choice(loader *ld, const cc_ynode *v, const char *key, const char *const *choices,
                       size_t n)
{
    const char *s;
    if (read_string(ld, v, key, &s) != 0) return -1;
    for (size_t i = 0; i < n; i++)
        if (strcmp(s, choices[i]) == 0) return (int)i;
    char list[256] = "";
    size_t len = 0;
    for (size_t i = 0; i < n && len + 1 < sizeof list; i++)
        len += (size_t)snprintf(list + len, sizeof list - len, "%s%s", i ? " | " : "", choices[i]);
    const char *near = cc_suggest(s, choices, n);
    if (near)
        error_at(ld, v, "'%s' = '%s' is not allowed; did you mean '%s'? (expected %s)", key, s,
                 near, list);
    else
        error_at(ld, v, "'%s' = '%s' is not allowed; expected %s", key, s, list);
    return -1;
}

static int expect_map(loader *ld, const cc_ynode *v, const char *what)
{
    if (v->type == CC_YNODE_MAP) return 0;
    error_at(ld, v, "'%s' must be a mapping of keys to values, got %s", what, cc_ynode_describe(v));
    return -1;
}

/* ---- fixed blocks --------------------------------------------------------- */

static void set_field_default(const cc_field *f, char *base)
{
    cc_field_store(f, base, f->default_value);
}

static void read_field(loader *ld, const cc_field *f, const cc_ynode *v, char *base)
{
    void *p = base + f->offset;
    double x;
    int integer = f->type != CC_FIELD_REAL;
    if (f->type == CC_FIELD_U64) {
        /* Seeds use the full 64 bits: parse the digits exactly, with the
         * YAML 1.2 integer forms (decimal, 0x hex, 0o octal; a leading zero
         * is still decimal, as cc_yaml_number reads it). */
        char *end = NULL;
        errno = 0;
        if (v->type == CC_YNODE_SCALAR && v->plain && v->value[0] >= '0' && v->value[0] <= '9') {
            const char *digits = v->value;
            int radix = 10;
            if (digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'o')) {
                radix = digits[1] == 'x' ? 16 : 8;
                digits += 2;
            }
            size_t n = strspn(digits, radix == 16  ? "0123456789abcdefABCDEF"
                                      : radix == 8 ? "01234567"
                                                   : "0123456789");
            unsigned long long u = 0;
            if (n > 0 && digits[n] == '\0') u = strtoull(digits, &end, radix);
            if (errno == 0 && end && *end == '\0') {
                *(unsigned long long *)p = u;
                return;
            }
        }
        error_at(ld, v, "'%s' must be an integer in [0, 18446744073709551615], got %s '%s'",
                 f->name, cc_ynode_describe(v), v->type == CC_YNODE_SCALAR ? v->value : "");
        return;
    }
    if (read_number(ld, v, f->name, integer, &x) != 0) return;
    if (check_range(ld, v, f->name, x, f->min, f->max, (f->flags & CC_FIELD_MIN_EXCLUSIVE) != 0,
                    (f->flags & CC_FIELD_MAX_EXCLUSIVE) != 0) != 0)
        return;
    cc_field_store(f, base, x);
}

static void read_special(loader *ld, const char *block, const cc_field *f, const cc_ynode *v);

/* Every field of block `b` from mapping `map` (NULL: all defaults). */
static void read_block(loader *ld, const cc_block *b, const cc_ynode *map, char *base)
{
    for (size_t i = 0; i < b->n_fields; i++)
        set_field_default(&b->fields[i], base);
    if (!map || cc_ynode_is_null(map)) return;
    if (expect_map(ld, map, b->name) != 0) return;
    const char *names[32];
    for (size_t i = 0; i < b->n_fields && i < 32; i++)
        names[i] = b->fields[i].name;
    for (size_t i = 0; i < map->n; i++) {
        const cc_ynode *key = map->keys[i], *v = map->items[i];
        const cc_field *f = cc_block_field(b, key->value);
        if (!f && strcmp(b->name, "params") == 0 && cc_moved_key_find(key->value))
            continue; /* handed to its plugin by read_mechanism */
        if (!f) {
            unknown_key(ld, key, b->name, names, b->n_fields);
            continue;
        }
        if (f->type == CC_FIELD_SPECIAL)
            read_special(ld, b->name, f, v);
        else
            read_field(ld, f, v, base);
        if (strcmp(b->name, "cells") == 0 && strcmp(f->name, "count") == 0) ld->count_node = v;
    }
}

static void read_polarity(loader *ld, const cc_ynode *v)
{
    ld->polarity_node = v;
    if (v->type == CC_YNODE_SEQ) {
        cc_model *m = ld->m;
        if (v->n == 0) {
            error_at(ld, v, "'polarity' list is empty; expected one of 1 or -1 per cell");
            return;
        }
        m->polarity = CC_POLARITY_LIST;
        free(m->polarity_list);
        m->polarity_list = malloc(v->n * sizeof *m->polarity_list);
        if (!m->polarity_list) {
            error_at(ld, v, "out of memory reading the polarity list");
            return;
        }
        for (size_t i = 0; i < v->n; i++) {
            double p;
            const cc_ynode *item = v->items[i];
            if (read_number(ld, item, "polarity", 1, &p) != 0) continue;
            if (p != 1 && p != -1) {
                error_at(ld, item, "polarity of cell %zu is %s; expected 1 (right) or -1 (left)", i,
                         item->value);
                continue;
            }
            m->polarity_list[i] = (int)p;
        }
        return;
    }
    size_t n_rules;
    const char *const *rules = cc_field_choices("cells", "polarity", &n_rules);
    int r = read_choice(ld, v, "polarity", rules, n_rules);
    if (r >= 0) ld->m->polarity = (cc_polarity_rule)r;
}

/* A list of the words of output.KEY (or all | none), each one of bits
 * (the bits of the words in order; mask: all of them), into the model's
 * observables, whose other bits stay. */
static void read_word_list(loader *ld, const cc_ynode *v, const char *key, const unsigned *bits,
                           unsigned mask)
{
    size_t n_names;
    const char *const *names = cc_field_choices("output", key, &n_names);
    unsigned *obs = &ld->m->observables;
    if (v->type == CC_YNODE_SCALAR && !cc_ynode_is_null(v)) {
        if (strcmp(v->value, "all") == 0) {
            *obs |= mask;
            return;
        }
        if (strcmp(v->value, "none") == 0) {
            *obs &= ~mask;
            return;
        }
    }
    if (v->type != CC_YNODE_SEQ) {
        char words[128] = "";
        for (size_t i = 0; i < n_names; i++)
            snprintf(words + strlen(words), sizeof words - strlen(words), "%s%s", i ? ", " : "",
                     names[i]);
        error_at(ld, v, "'%s' must be a list of %s (or all | none), got %s", key, words,
                 cc_ynode_describe(v));
        return;
    }
    unsigned listed = 0;
    for (size_t i = 0; i < v->n; i++) {
        int c = read_choice(ld, v->items[i], key, names, n_names);
        if (c < 0) continue;
        if (listed & bits[c]) warning_at(ld, v->items[i], "'%s' is listed twice", names[c]);
        listed |= bits[c];
    }
    *obs = (*obs & ~mask) | listed;
}

/* output.compression: a word, or a deflate level. */
static void read_compression(loader *ld, const cc_ynode *v)
{
    if (v->type == CC_YNODE_SCALAR && v->value && v->value[0] >= '0' && v->value[0] <= '9') {
        char *end;
        long level = strtol(v->value, &end, 10);
        if (*end || level < 1 || level > CC_COMPRESSION_LEVEL_MAX)
            error_at(ld, v, "'compression' = '%s' is not allowed; expected a deflate level 1 to %d",
                     v->value, CC_COMPRESSION_LEVEL_MAX);
        else
            ld->m->compression = (int)level;
        return;
    }
    size_t n;
    const char *const *words = cc_field_choices("output", "compression", &n);
    static const int values[] = {CC_COMPRESSION_DEFAULT, CC_COMPRESSION_FAST, CC_COMPRESSION_NONE};
    int r = read_choice(ld, v, "compression", words, n);
    if (r >= 0) ld->m->compression = values[r];
}

static void read_special(loader *ld, const char *block, const cc_field *f, const cc_ynode *v)
{
    cc_model *m = ld->m;
    if (strcmp(block, "cells") == 0 && strcmp(f->name, "polarity") == 0) {
        read_polarity(ld, v);
    } else if (strcmp(block, "run") == 0 && strcmp(f->name, "detach_probability") == 0) {
        size_t n;
        const char *const *forms = cc_field_choices(block, f->name, &n);
        int r = read_choice(ld, v, "detach_probability", forms, n);
        if (r >= 0) m->probability = (cc_probability_form)r;
    } else if (strcmp(block, "run") == 0 && strcmp(f->name, "integrator") == 0) {
        size_t n;
        const char *const *integrators = cc_field_choices(block, f->name, &n);
        int r = read_choice(ld, v, "integrator", integrators, n);
        if (r >= 0) m->integrator = (cc_integrator)r;
    } else if (strcmp(block, "output") == 0 && strcmp(f->name, "path") == 0) {
        const char *s;
        if (cc_ynode_is_null(v)) {
            free(m->output_path);
            m->output_path = NULL;
        } else if (read_string(ld, v, "path", &s) == 0) {
            free(m->output_path);
            m->output_path = dup_text(s);
        }
    } else if (strcmp(block, "output") == 0 && strcmp(f->name, "observables") == 0) {
        static const unsigned bits[] = {CC_OBS_CELLS, CC_OBS_SPRINGS, CC_OBS_EVENTS};
        read_word_list(ld, v, "observables", bits, CC_OBS_ALL);
    } else if (strcmp(block, "output") == 0 && strcmp(f->name, "substrate") == 0) {
        static const unsigned bits[] = {CC_OBS_ANCHORS, CC_OBS_GRID};
        read_word_list(ld, v, "substrate", bits, CC_OBS_SUBSTRATE);
    } else if (strcmp(block, "output") == 0 && strcmp(f->name, "compression") == 0) {
        read_compression(ld, v);
    }
}

/* ---- mechanisms ----------------------------------------------------------- */

static void fill_plugin_default(const cc_param_spec *p, char *config)
{
    cc_param_store(p, config, (p->flags & CC_PARAM_OPTIONAL) ? NAN : p->default_value);
}

static void set_place(cc_place *pl, const cc_ynode *n)
{
    free(pl->origin);
    pl->origin = n && n->origin ? dup_text(n->origin) : NULL;
    pl->line = n ? n->line : 0;
    pl->col = n ? n->col : 0;
}

static void read_plugin_param(loader *ld, const cc_plugin_descriptor *desc, const cc_param_spec *p,
                              const cc_ynode *v, char *config)
{
    if (p->type == CC_PARAM_BOOL) {
        int b;
        if (v->type != CC_YNODE_SCALAR || !v->plain || !cc_yaml_bool(v->value, &b)) {
            error_at(ld, v, "'%s' of plugin '%s' must be true or false, got %s", p->name,
                     desc->name, cc_ynode_describe(v));
            return;
        }
        cc_param_store(p, config, b);
        return;
    }
    double x;
    if (read_number(ld, v, p->name, p->type == CC_PARAM_INT, &x) != 0) return;
    if (check_range(ld, v, p->name, x, p->min, p->max, (p->flags & CC_PARAM_MIN_EXCLUSIVE) != 0,
                    (p->flags & CC_PARAM_MAX_EXCLUSIVE) != 0) != 0)
        return;
    cc_param_store(p, config, x);
}

static const cc_param_spec *plugin_param(const cc_plugin_descriptor *desc, const char *key)
{
    for (size_t j = 0; j < desc->n_params; j++)
        if (strcmp(desc->params[j].name, key) == 0) return &desc->params[j];
    return NULL;
}

/* The keys of params: that moved to the plugin of `kind` (model_schema.h):
 * read into the plugin's config with a warning that names the new key, or
 * refused when the chosen plugin does not declare them. */
static void read_moved_keys(loader *ld, cc_kind kind, const cc_ynode *block, cc_mechanism *mech)
{
    const cc_ynode *map = ld->params_map;
    if (!map || map->type != CC_YNODE_MAP) return;
    const cc_plugin_descriptor *desc = mech->descriptor;
    const char *kn = cc_kind_name(kind);
    for (size_t i = 0; i < map->n; i++) {
        const cc_ynode *key = map->keys[i], *v = map->items[i];
        const cc_moved_key *moved = cc_moved_key_find(key->value);
        if (!moved || moved->kind != kind) continue;
        const cc_param_spec *p = plugin_param(desc, key->value);
        if (!p) {
            if (cc_block_field(cc_model_block("params"), key->value))
                continue; /* still a model parameter too */
            error_at(ld, key,
                     "'params.%s' is no longer a model parameter: it belongs to the %s plugin "
                     "(mechanisms.%s.%s), and %s plugin '%s' takes no parameter '%s'",
                     key->value, kn, kn, key->value, kn, desc->name, key->value);
            continue;
        }
        const cc_ynode *given = block ? cc_ynode_get(block, key->value, NULL) : NULL;
        int old_set = v->origin && strncmp(v->origin, "--set ", 6) == 0;
        int new_set = given && given->origin && strncmp(given->origin, "--set ", 6) == 0;
        if (given && !(old_set && !new_set)) { /* an old --set key overrides the file's new one */
            error_at(ld, key, "'params.%s' and 'mechanisms.%s.%s' are both given; keep only %s",
                     key->value, kn, key->value, "the second");
            continue;
        }
        warning_at(ld, key,
                   "'params.%s' is deprecated; write 'mechanisms.%s.%s' (a parameter of "
                   "the %s plugin '%s')",
                   key->value, kn, key->value, kn, desc->name);
        read_plugin_param(ld, desc, p, v, mech->config);
        set_place(&mech->places[p - desc->params], v);
    }
}

/* Find the plugin and fill its config from `block` (NULL: the default plugin
 * with default parameters; `at` then positions errors). */
static void read_mechanism(loader *ld, cc_kind kind, const cc_ynode *block, const cc_ynode *at)
{
    const char *kind_name = cc_kind_name(kind);
    const char *plugin = default_plugin(kind);
    const cc_ynode *plugin_node = at;
    if (block) {
        if (cc_ynode_is_null(block)) {
            error_at(ld, block, "'%s' needs a plugin, e.g. %s: {plugin: %s}", kind_name, kind_name,
                     default_plugin(kind));
            return;
        }
        if (block->type == CC_YNODE_SCALAR) {
            /* `division: none` reads as `division: {plugin: none}`. */
            plugin = block->value;
            plugin_node = block;
        } else if (expect_map(ld, block, kind_name) != 0) {
            return;
        } else {
            plugin_node = cc_ynode_get(block, "plugin", NULL);
            if (!plugin_node) {
                error_at(ld, block, "'%s' has no 'plugin:' key; expected e.g. plugin: %s",
                         kind_name, default_plugin(kind));
                return;
            }
            if (read_string(ld, plugin_node, "plugin", &plugin) != 0) return;
        }
    }
    cc_error err = {{0}};
    const char *path = NULL;
    const cc_plugin_descriptor *desc = cc_registry_find(ld->reg, kind, plugin, &path, &err);
    if (!desc) {
        error_at(ld, plugin_node, "%s", err.message);
        return;
    }
    cc_mechanism *mech = &ld->m->mechanism[kind];
    mech->descriptor = desc;
    mech->path = path;
    mech->config = calloc(1, desc->config_size ? desc->config_size : 1);
    if (!mech->config) {
        error_at(ld, plugin_node, "out of memory for the config of plugin '%s'", desc->name);
        return;
    }
    for (size_t i = 0; i < desc->n_params; i++)
        fill_plugin_default(&desc->params[i], mech->config);
    set_place(&mech->at, plugin_node);
    mech->places = calloc(desc->n_params ? desc->n_params : 1, sizeof *mech->places);
    if (!mech->places) {
        error_at(ld, plugin_node, "out of memory for the config of plugin '%s'", desc->name);
        return;
    }
    if (!block || block->type != CC_YNODE_MAP) {
        read_moved_keys(ld, kind, NULL, mech);
        return;
    }

    const char *names[65];
    size_t n_names = 0;
    names[n_names++] = "plugin";
    for (size_t i = 0; i < desc->n_params && n_names < 65; i++)
        names[n_names++] = desc->params[i].name;
    for (size_t i = 0; i < block->n; i++) {
        const cc_ynode *key = block->keys[i];
        if (strcmp(key->value, "plugin") == 0) continue;
        const cc_param_spec *p = plugin_param(desc, key->value);
        if (!p) {
            const char *near = cc_suggest(key->value, names, n_names);
            const char *home = cc_key_home(key->value, "");
            if (near)
                error_at(ld, key, "plugin '%s' (%s) has no parameter '%s'; did you mean '%s'?",
                         desc->name, kind_name, key->value, near);
            else if (home)
                error_at(ld, key, "plugin '%s' (%s) has no parameter '%s'; it belongs in '%s:'",
                         desc->name, kind_name, key->value, home);
            else if (desc->n_params == 0)
                error_at(ld, key, "plugin '%s' (%s) takes no parameters, got '%s'", desc->name,
                         kind_name, key->value);
            else {
                char list[512] = "";
                size_t len = 0;
                for (size_t j = 1; j < n_names && len + 1 < sizeof list; j++)
                    len += (size_t)snprintf(list + len, sizeof list - len, "%s%s",
                                            j > 1 ? ", " : "", names[j]);
                error_at(ld, key, "plugin '%s' (%s) has no parameter '%s'; expected one of: %s",
                         desc->name, kind_name, key->value, list);
            }
            continue;
        }
        read_plugin_param(ld, desc, p, block->items[i], mech->config);
        set_place(&mech->places[p - desc->params], block->items[i]);
    }
    read_moved_keys(ld, kind, block, mech); /* after the block: an old --set key wins */
}

static void read_mechanisms(loader *ld, const cc_ynode *map, const cc_ynode *root)
{
    const cc_ynode *given[CC_KIND_COUNT] = {0};
    if (map && !cc_ynode_is_null(map) && expect_map(ld, map, "mechanisms") == 0) {
        const char *kinds[CC_KIND_COUNT];
        for (int k = 0; k < CC_KIND_COUNT; k++)
            kinds[k] = cc_kind_name((cc_kind)k);
        for (size_t i = 0; i < map->n; i++) {
            int k = cc_kind_from_name(map->keys[i]->value);
            if (k < 0) {
                unknown_key(ld, map->keys[i], "mechanisms", kinds, CC_KIND_COUNT);
                continue;
            }
            given[k] = map->items[i];
        }
    }
    for (int k = 0; k < CC_KIND_COUNT; k++)
        read_mechanism(ld, (cc_kind)k, given[k], map ? map : root);
}

/* ---- the whole model ------------------------------------------------------ */

static char *base_name(const char *path)
{
    const char *slash = strrchr(path, '/');
    const char *b = slash ? slash + 1 : path;
    size_t n = strlen(b);
    const char *dot = strrchr(b, '.');
    if (dot && dot != b && (strcmp(dot, ".yaml") == 0 || strcmp(dot, ".yml") == 0))
        n = (size_t)(dot - b);
    char *s = malloc(n + 1);
    if (s) {
        memcpy(s, b, n);
        s[n] = '\0';
    }
    return s;
}

/* Why `name` cannot be a file name of its own, or NULL: it names the
 * default outputs (cellclutch-out/NAME.h5), so it may not leave that
 * folder or carry bytes a terminal or a shell would act on. */
static const char *name_problem(const char *name)
{
    if (!strcmp(name, ".") || !strcmp(name, "..")) return "it names a folder";
    if (strlen(name) > CC_MODEL_MAX_NAME) return "it is longer than 200 bytes";
    for (const unsigned char *p = (const unsigned char *)name; *p; p++) {
        if (*p == '/') return "it contains '/'";
        if (*p < 0x20 || *p == 0x7f) return "it contains a control character";
    }
    return NULL;
}

static int check_name(loader *ld, const cc_ynode *v)
{
    const char *why = name_problem(v->value);
    if (!why) return 0;
    error_at(ld, v,
             "'name' is not a plain file name: %s; expected a name such as my_model (it names "
             "the default output cellclutch-out/NAME.h5)",
             why);
    return -1;
}

/* Combinations no single key can catch. */
static void check_consistency(loader *ld, const cc_ynode *root)
{
    cc_model *m = ld->m;
    cc_params *P = &m->params;
    if (isnan(m->spacing)) m->spacing = 2 * P->L0 + P->l0;

    const cc_ynode *cells = cc_ynode_get(root, "cells", NULL);
    const cc_ynode *at = ld->count_node ? ld->count_node : cells ? cells : root;
    if (m->polarity == CC_POLARITY_LIST && ld->polarity_node) {
        long n_list = (long)ld->polarity_node->n;
        if (!ld->count_node)
            m->n_cells = n_list;
        else if (m->n_cells != n_list)
            error_at(ld, ld->polarity_node,
                     "the polarity list has %ld entries but 'count' is %ld; expected one per cell",
                     n_list, m->n_cells);
    }
    if (!(m->spacing > 2 * P->L0)) {
        const cc_ynode *sp = cells ? cc_ynode_get(cells, "spacing", NULL) : NULL;
        error_at(ld, sp ? sp : at,
                 "cells of length 2 L0 = %g um overlap at spacing %g um; expected spacing > %g um",
                 2 * P->L0, m->spacing, 2 * P->L0);
    }
    if (P->N_back >= P->N_front) {
        const cc_ynode *params = cc_ynode_get(root, "params", NULL);
        const cc_ynode *n = params ? cc_ynode_get(params, "N_back", NULL) : NULL;
        warning_at(ld, n ? n : root,
                   "N_back = %d is not below N_front = %d: the back half holds %s the front, so "
                   "the cells lose the front-back asymmetry that makes them crawl "
                   "along their polarity, and CIL repolarises a cell as soon as one adhesion "
                   "relocates (the paper has N_back < N_front)",
                   P->N_back, P->N_front,
                   P->N_back == P->N_front ? "as many adhesions as" : "more adhesions than");
    }
    /* Memory estimate: per adhesion r, s (doubles), att (a byte), its
     * order slot and its change-list slot (4 bytes each); per cell about 32
     * doubles of state and scratch. Refuse before allocating anything. */
    double bytes = (double)m->n_cells * (25.0 * (P->N_back + P->N_front) + 8.0 * 32);
    if (bytes > 8e9)
        error_at(ld, at, "%ld cells would need about %.1f GB of state; expected at most ~8 GB",
                 m->n_cells, bytes / 1e9);
}

static int load(cc_model *m, const char *source, const char *text, size_t len,
                const char *const *sets, size_t n_sets, const cc_model_override *overrides,
                size_t n_overrides, cc_plugin_registry *reg, cc_diag *diag)
{
    memset(m, 0, sizeof *m);
    m->source = dup_text(source);
    m->text = malloc(len + 1);
    if (!m->source || !m->text) {
        cc_diag_error(diag, source, 0, 0, "out of memory");
        return -1;
    }
    memcpy(m->text, text, len);
    m->text[len] = '\0';
    m->observables = CC_OBS_ALL | CC_OBS_SUBSTRATE;
    m->probability = CC_PROBABILITY_LINEAR;
    m->integrator = CC_INTEGRATOR_HELD;
    m->param_unit = cc_param_unit;

    int errors_before = diag->errors;
    cc_ynode *root = NULL;
    int prc = cc_yaml_parse(text, len, m->source, 0, diag, &root);
    if (prc < 0) {
        cc_ynode_free(root);
        return -1;
    }

    /* Labels "--set KEY=VALUE" are the origins of override nodes. */
    char **labels = calloc(n_sets ? n_sets : 1, sizeof *labels);
    size_t sets_len = 1;
    for (size_t i = 0; i < n_sets; i++)
        sets_len += strlen(sets[i]) + 1;
    m->sets = calloc(1, sets_len);
    for (size_t i = 0; labels && m->sets && i < n_sets; i++) {
        size_t n = strlen(sets[i]) + 7;
        labels[i] = malloc(n);
        if (!labels[i]) break;
        snprintf(labels[i], n, "--set %s", sets[i]);
        if (i) strcat(m->sets, "\n");
        strcat(m->sets, sets[i]);
        cc_model_apply_set(&root, sets[i], labels[i], m->source, diag);
    }
    for (size_t i = 0; i < n_overrides; i++) {
        const cc_model_override *o = &overrides[i];
        cc_ynode *value = cc_ynode_clone(o->value);
        if (!value) {
            cc_diag_error(diag, m->source, 0, 0, "out of memory");
            break;
        }
        cc_model_set_node(&root, o->key, strlen(o->key), value, o->key_node->origin,
                          o->key_node->line, o->key_node->col, m->source, diag);
    }

    if (root && !cc_ynode_is_null(root) && root->type != CC_YNODE_MAP) {
        cc_diag_error(diag, root->origin, root->line, root->col,
                      "a model must be a mapping of blocks, got %s", cc_ynode_describe(root));
    } else {
        loader ld = {.m = m, .d = diag, .reg = reg};
        cc_ynode empty = {.type = CC_YNODE_MAP, .origin = m->source, .line = 1, .col = 1};
        const cc_ynode *top = root && root->type == CC_YNODE_MAP ? root : &empty;
        const cc_block *tb = cc_model_block("");
        const char *names[16];
        for (size_t i = 0; i < tb->n_fields; i++)
            names[i] = tb->fields[i].name;
        for (size_t i = 0; i < top->n; i++)
            if (!cc_block_field(tb, top->keys[i]->value))
                unknown_key(&ld, top->keys[i], "", names, tb->n_fields);

        const cc_ynode *name = cc_ynode_get(top, "name", NULL);
        const char *s;
        if (name && read_string(&ld, name, "name", &s) == 0 && check_name(&ld, name) == 0)
            m->name = dup_text(s);
        else
            m->name = strcmp(source, "<embedded>") == 0 ? dup_text("default") : base_name(source);
        ld.params_map = cc_ynode_get(top, "params", NULL);
        read_block(&ld, cc_model_block("params"), ld.params_map, (char *)&m->params);
        m->params.size = sizeof m->params;
        read_block(&ld, cc_model_block("cells"), cc_ynode_get(top, "cells", NULL), (char *)m);
        read_block(&ld, cc_model_block("run"), cc_ynode_get(top, "run", NULL), (char *)m);
        read_block(&ld, cc_model_block("output"), cc_ynode_get(top, "output", NULL), (char *)m);
        /* The combinations of keys depend on the keys' values only, so a
         * wrong plugin name does not hide them: every problem in one pass. */
        int key_errors = diag->errors - errors_before;
        read_mechanisms(&ld, cc_ynode_get(top, "mechanisms", NULL), top);
        if (key_errors == 0) check_consistency(&ld, top);
    }
    for (size_t i = 0; labels && i < n_sets; i++)
        free(labels[i]);
    free(labels);
    cc_ynode_free(root);
    return diag->errors == errors_before && prc == 0 ? 0 : -1;
}

int cc_model_load_text(cc_model *model, const char *source, const char *text,
                       const char *const *sets, size_t n_sets, cc_plugin_registry *reg,
                       cc_diag *diag)
{
    return cc_model_load_text_with(model, source, text, sets, n_sets, NULL, 0, reg, diag);
}

int cc_model_load_text_with(cc_model *model, const char *source, const char *text,
                            const char *const *sets, size_t n_sets,
                            const cc_model_override *overrides, size_t n_overrides,
                            cc_plugin_registry *reg, cc_diag *diag)
{
    int rc =
        load(model, source, text, strlen(text), sets, n_sets, overrides, n_overrides, reg, diag);
    if (rc != 0) cc_model_free(model);
    return rc;
}

/* The first NUL byte of text[0..len-1] as FILE:LINE:COL; 0 when none. */
static int report_nul(const char *path, const char *text, size_t len, cc_diag *diag)
{
    const char *nul = memchr(text, '\0', len);
    if (!nul) return 0;
    long line, col;
    cc_text_position(text, (size_t)(nul - text), &line, &col);
    cc_diag_error(diag, path, line, col, "a NUL byte (at offset %zu); expected YAML text",
                  (size_t)(nul - text));
    return -1;
}

char *cc_model_read_file(const char *path, cc_diag *diag)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        cc_diag_error(diag, path, 0, 0, "cannot open the model file: %s", strerror(errno));
        return NULL;
    }
    /* read at most one byte past the limit, to tell "at" from "above" */
    size_t cap = 4096, len = 0;
    char *buf = malloc(cap + 1);
    int read_errno = 0;
    while (buf) {
        len += fread(buf + len, 1, cap - len, f);
        if (len < cap) {
            read_errno = ferror(f) ? errno : 0;
            break;
        }
        if (len > CC_MODEL_MAX_BYTES) break;
        size_t bigger_cap = 2 * cap > CC_MODEL_MAX_BYTES + 1 ? CC_MODEL_MAX_BYTES + 1 : 2 * cap;
        char *bigger = realloc(buf, bigger_cap + 1);
        if (!bigger) {
            free(buf);
            buf = NULL;
            break;
        }
        buf = bigger;
        cap = bigger_cap;
    }
    int read_error = ferror(f);
    fclose(f);
    if (!buf || read_error) {
        cc_diag_error(diag, path, 0, 0, "cannot read the model file: %s",
                      buf ? strerror(read_errno ? read_errno : EIO) : "out of memory");
        free(buf);
        return NULL;
    }
    if (len > CC_MODEL_MAX_BYTES) {
        long line, col; /* the first byte past the limit */
        cc_text_position(buf, CC_MODEL_MAX_BYTES, &line, &col);
        cc_diag_error(diag, path, line, col,
                      "the model file is larger than %d bytes (64 MiB); expected a YAML model",
                      CC_MODEL_MAX_BYTES);
        free(buf);
        return NULL;
    }
    buf[len] = '\0';
    if (report_nul(path, buf, len, diag) != 0) {
        free(buf);
        return NULL;
    }
    return buf;
}

int cc_model_load_file(cc_model *model, const char *path, const char *const *sets, size_t n_sets,
                       cc_plugin_registry *reg, cc_diag *diag)
{
    memset(model, 0, sizeof *model);
    char *text = cc_model_read_file(path, diag);
    if (!text) return -1;
    int rc = load(model, path, text, strlen(text), sets, n_sets, NULL, 0, reg, diag);
    free(text);
    if (rc != 0) cc_model_free(model);
    return rc;
}

void cc_model_free(cc_model *model)
{
    if (!model) return;
    free(model->source);
    free(model->text);
    free(model->sets);
    free(model->name);
    free(model->polarity_list);
    free(model->output_path);
    for (int k = 0; k < CC_KIND_COUNT; k++) {
        cc_mechanism *mech = &model->mechanism[k];
        free(mech->config);
        free(mech->at.origin);
        for (size_t i = 0; mech->places && i < mech->descriptor->n_params; i++)
            free(mech->places[i].origin);
        free(mech->places);
    }
    memset(model, 0, sizeof *model);
}
