/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The JSON Schema of model files (model_schema_json.h). Every key, type,
 * range, unit, default and help comes from the key table (model_schema.c)
 * and the plugins' schemas; only the shapes of the fields the loader reads
 * by hand (CC_FIELD_SPECIAL: strings, word lists, the sweep: block) are
 * described here, and a SPECIAL field this file does not know is an error,
 * so a new one cannot be left out silently. */
#include "model_schema_json.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cellclutch/cellclutch.h"
#include "model_load.h"
#include "model_schema.h"
#include "plugin_kinds.h"

/* ---- a small pretty-printing JSON writer -------------------------------------- */

#define MAX_DEPTH 32

typedef struct jw {
    FILE *out;
    int depth;
    int count[MAX_DEPTH];
    int after_key;
    int failed;
} jw;

static void put(jw *j, const char *s)
{
    if (fputs(s, j->out) == EOF) j->failed = 1;
}

static void newline(jw *j)
{
    put(j, "\n");
    for (int i = 0; i < j->depth; i++)
        put(j, "  ");
}

static void before(jw *j)
{
    if (j->after_key) {
        j->after_key = 0;
        return;
    }
    if (j->depth > 0) {
        if (j->count[j->depth - 1]++ > 0) put(j, ",");
        newline(j);
    }
}

static void open_(jw *j, const char *brace)
{
    before(j);
    put(j, brace);
    if (j->depth >= MAX_DEPTH) {
        j->failed = 1;
        return;
    }
    j->count[j->depth++] = 0;
}

static void close_(jw *j, const char *brace)
{
    if (j->depth <= 0) {
        j->failed = 1;
        return;
    }
    int had = j->count[--j->depth] > 0;
    if (had) newline(j);
    put(j, brace);
}

#define OBJ(j)  open_(j, "{")
#define END(j)  close_(j, "}")
#define ARR(j)  open_(j, "[")
#define ENDA(j) close_(j, "]")

/* A JSON string: quotes, backslashes and control characters escaped, an
 * ill-formed UTF-8 byte written as U+FFFD (plugin help is a plugin's). */
static void str_body(jw *j, const char *s)
{
    const unsigned char *p = (const unsigned char *)s;
    char buf[8];
    put(j, "\"");
    while (*p) {
        unsigned c = *p;
        size_t n = c < 0x80             ? 1
                   : (c & 0xE0) == 0xC0 ? 2
                   : (c & 0xF0) == 0xE0 ? 3
                   : (c & 0xF8) == 0xF0 ? 4
                                        : 0;
        int ok = n > 0 && !(n == 2 && c < 0xC2) && !(n == 4 && c > 0xF4);
        for (size_t i = 1; ok && i < n; i++)
            ok = (p[i] & 0xC0) == 0x80;
        if (ok && n == 3) ok = !(c == 0xE0 && p[1] < 0xA0) && !(c == 0xED && p[1] >= 0xA0);
        if (ok && n == 4) ok = !(c == 0xF0 && p[1] < 0x90) && !(c == 0xF4 && p[1] >= 0x90);
        if (!ok) {
            put(j, "\\ufffd");
            p++;
            continue;
        }
        if (n > 1) {
            memcpy(buf, p, n);
            buf[n] = '\0';
            put(j, buf);
        } else if (c == '"' || c == '\\') {
            snprintf(buf, sizeof buf, "\\%c", (char)c);
            put(j, buf);
        } else if (c < 0x20 || c == 0x7f) {
            snprintf(buf, sizeof buf, "\\u%04x", c);
            put(j, buf);
        } else {
            buf[0] = (char)c;
            buf[1] = '\0';
            put(j, buf);
        }
        p += n;
    }
    put(j, "\"");
}

static void key(jw *j, const char *k)
{
    before(j);
    str_body(j, k);
    put(j, ": ");
    j->after_key = 1;
}

static void str(jw *j, const char *s)
{
    before(j);
    str_body(j, s);
}

static void raw(jw *j, const char *text)
{
    before(j);
    put(j, text);
}

/* A finite number: integers exactly, others in the shortest form that reads
 * back to the same double. */
static void num(jw *j, double v)
{
    char buf[48];
    if (v == floor(v) && fabs(v) < 9007199254740992.0)
        snprintf(buf, sizeof buf, "%.0f", v);
    else
        for (int digits = 15; digits <= 17; digits++) {
            snprintf(buf, sizeof buf, "%.*g", digits, v);
            if (strtod(buf, NULL) == v) break;
        }
    raw(j, buf);
}

static void kv_str(jw *j, const char *k, const char *v)
{
    key(j, k);
    str(j, v);
}

static void kv_raw(jw *j, const char *k, const char *v)
{
    key(j, k);
    raw(j, v);
}

/* ---- numbers of the key table and of plugin schemas --------------------------- */

typedef struct number_spec {
    int integer, boolean, u64;
    double def, min, max;
    int has_default, min_excl, max_excl;
    const char *unit, *help, *default_note;
} number_spec;

static void number_schema(jw *j, const number_spec *s)
{
    char range[128], text[2048], def[64] = "";
    OBJ(j);
    kv_str(j, "type", s->boolean ? "boolean" : s->integer ? "integer" : "number");
    if (s->boolean)
        snprintf(def, sizeof def, "%s", s->def != 0 ? "true" : "false");
    else
        snprintf(def, sizeof def, "%.15g", s->def);
    cc_range_text(range, sizeof range, s->min, s->max, s->min_excl, s->max_excl);
    size_t len = (size_t)snprintf(text, sizeof text, "%s", s->help ? s->help : "");
    if (s->unit && s->unit[0] && len < sizeof text)
        len += (size_t)snprintf(text + len, sizeof text - len, " Unit: %s.", s->unit);
    else if (!s->boolean && len < sizeof text)
        len += (size_t)snprintf(text + len, sizeof text - len, " Dimensionless.");
    if (!s->boolean && range[0] && len < sizeof text)
        len += (size_t)snprintf(text + len, sizeof text - len, " Range: %s.", range);
    if (s->has_default && len < sizeof text)
        len += (size_t)snprintf(text + len, sizeof text - len, " Default: %s.", def);
    else if (s->default_note && len < sizeof text)
        snprintf(text + len, sizeof text - len, " %s", s->default_note);
    kv_str(j, "description", text);
    if (s->has_default) {
        key(j, "default");
        if (s->boolean)
            raw(j, def);
        else
            num(j, s->def);
    }
    if (!s->boolean) {
        if (isfinite(s->min)) {
            key(j, s->min_excl ? "exclusiveMinimum" : "minimum");
            num(j, s->min);
        }
        if (s->u64) {
            kv_raw(j, "maximum", "18446744073709551615");
        } else if (isfinite(s->max)) {
            key(j, s->max_excl ? "exclusiveMaximum" : "maximum");
            num(j, s->max);
        }
    }
    END(j);
}

static void field_number(jw *j, const cc_field *f)
{
    number_spec s = {
        .integer = f->type != CC_FIELD_REAL,
        .u64 = f->type == CC_FIELD_U64,
        .def = f->default_value,
        .min = f->min,
        .max = f->max,
        .has_default = !(f->flags & CC_FIELD_COMPUTED) && isfinite(f->default_value),
        .min_excl = (f->flags & CC_FIELD_MIN_EXCLUSIVE) != 0,
        .max_excl = (f->flags & CC_FIELD_MAX_EXCLUSIVE) != 0,
        .unit = f->unit,
        .help = f->help,
    };
    number_schema(j, &s);
}

static void param_number(jw *j, const cc_param_spec *p)
{
    number_spec s = {
        .integer = p->type == CC_PARAM_INT,
        .boolean = p->type == CC_PARAM_BOOL,
        .def = p->default_value,
        .min = p->min,
        .max = p->max,
        .has_default = !(p->flags & CC_PARAM_OPTIONAL),
        .min_excl = (p->flags & CC_PARAM_MIN_EXCLUSIVE) != 0,
        .max_excl = (p->flags & CC_PARAM_MAX_EXCLUSIVE) != 0,
        .unit = p->unit,
        .help = p->help,
        .default_note = "Optional: when absent the plugin computes it (see the help).",
    };
    number_schema(j, &s);
}

/* ---- the fields read by hand ---------------------------------------------------- */

static void enum_of(jw *j, const char *const *words, size_t n)
{
    key(j, "enum");
    ARR(j);
    for (size_t i = 0; i < n; i++)
        str(j, words[i]);
    ENDA(j);
}

/* A SPECIAL field of a block's table (not a block itself); -1 when unknown. */
static int special_schema(jw *j, const char *block, const cc_field *f)
{
    size_t n;
    const char *const *words = cc_field_choices(block, f->name, &n);
    OBJ(j);
    kv_str(j, "description", f->help);
    if (!strcmp(block, "") && !strcmp(f->name, "name")) {
        /* model.c's name_problem: a plain file name */
        kv_str(j, "type", "string");
        kv_raw(j, "minLength", "1");
        key(j, "maxLength");
        num(j, CC_MODEL_MAX_NAME);
        kv_str(j, "pattern", "^[^/\\u0000-\\u001f\\u007f]+$");
        key(j, "not");
        OBJ(j);
        const char *const dots[] = {".", ".."};
        enum_of(j, dots, 2);
        END(j);
    } else if (!strcmp(block, "cells") && !strcmp(f->name, "polarity") && words) {
        key(j, "anyOf");
        ARR(j);
        OBJ(j);
        kv_str(j, "type", "string");
        enum_of(j, words, n);
        END(j);
        OBJ(j);
        kv_str(j, "description", "One entry per cell, left to right: 1 (front right) or -1.");
        kv_str(j, "type", "array");
        kv_raw(j, "minItems", "1");
        key(j, "items");
        OBJ(j);
        kv_raw(j, "enum", "[1, -1]");
        END(j);
        END(j);
        ENDA(j);
    } else if (!strcmp(block, "output") &&
               (!strcmp(f->name, "observables") || !strcmp(f->name, "substrate")) && words) {
        key(j, "anyOf");
        ARR(j);
        OBJ(j);
        kv_raw(j, "enum", "[\"all\", \"none\"]");
        END(j);
        OBJ(j);
        kv_str(j, "type", "array");
        key(j, "items");
        OBJ(j);
        enum_of(j, words, n);
        END(j);
        END(j);
        ENDA(j);
    } else if (!strcmp(block, "output") && !strcmp(f->name, "compression") && words) {
        key(j, "anyOf");
        ARR(j);
        OBJ(j);
        kv_str(j, "type", "string");
        enum_of(j, words, n);
        END(j);
        OBJ(j);
        kv_str(j, "type", "integer");
        kv_raw(j, "minimum", "1");
        key(j, "maximum");
        num(j, CC_COMPRESSION_LEVEL_MAX);
        END(j);
        ENDA(j);
    } else if (!strcmp(block, "output") && !strcmp(f->name, "path")) {
        key(j, "anyOf");
        ARR(j);
        OBJ(j);
        kv_str(j, "type", "string");
        kv_raw(j, "minLength", "1");
        END(j);
        OBJ(j);
        kv_str(j, "type", "null");
        END(j);
        ENDA(j);
    } else if (words) { /* a word of a fixed list: detach_probability, integrator */
        kv_str(j, "type", "string");
        enum_of(j, words, n);
    } else {
        END(j);
        return -1;
    }
    END(j);
    return 0;
}

/* A block with fixed keys: params, cells, run, output (or null). */
static int block_schema(jw *j, const cc_block *b, const char *help)
{
    int rc = 0;
    OBJ(j);
    kv_str(j, "description", help);
    kv_raw(j, "type", "[\"object\", \"null\"]");
    kv_raw(j, "additionalProperties", "false");
    key(j, "properties");
    OBJ(j);
    for (size_t i = 0; i < b->n_fields; i++) {
        const cc_field *f = &b->fields[i];
        key(j, f->name);
        if (f->type == CC_FIELD_SPECIAL) {
            if (special_schema(j, b->name, f) != 0) rc = -1;
        } else {
            field_number(j, f);
        }
    }
    if (!strcmp(b->name, "params")) {
        /* keys that moved into a plugin's schema: still read, with a warning */
        const cc_moved_key *m;
        for (size_t i = 0; (m = cc_moved_key_at(i)) != NULL; i++) {
            if (cc_block_field(b, m->key)) continue;
            char text[256];
            snprintf(text, sizeof text,
                     "Deprecated: a parameter of the %s plugin now; write mechanisms.%s.%s.",
                     cc_kind_name(m->kind), cc_kind_name(m->kind), m->key);
            key(j, m->key);
            OBJ(j);
            kv_str(j, "description", text);
            kv_str(j, "type", "number");
            kv_raw(j, "deprecated", "true");
            END(j);
        }
    }
    END(j);
    END(j);
    return rc;
}

/* ---- mechanisms ------------------------------------------------------------------ */

#define MAX_PLUGINS 256

static void plugin_name_schema(jw *j, const cc_plugin_descriptor *const *list, size_t n)
{
    OBJ(j);
    kv_str(j, "type", "string");
    kv_raw(j, "minLength", "1");
    if (list) {
        kv_str(j, "description",
               "A plugin found on the search path when the schema was written, or a path to a "
               "plugin file (anything with a '/' or ending in .so).");
        key(j, "anyOf");
        ARR(j);
        OBJ(j);
        key(j, "enum");
        ARR(j);
        for (size_t i = 0; i < n; i++)
            str(j, list[i]->name);
        ENDA(j);
        END(j);
        OBJ(j);
        kv_str(j, "pattern", "/|\\.so$");
        END(j);
        ENDA(j);
    } else {
        kv_str(j, "description",
               "A plugin's name, or a path to a plugin file (anything with a '/' or ending in "
               ".so); `cellclutch plugins` lists them.");
    }
    END(j);
}

/* One kind's block: `KIND: NAME` or `KIND: {plugin: NAME, PARAM: VALUE...}`. */
static void kind_schema(jw *j, cc_kind kind, cc_plugin_registry *reg)
{
    const cc_kind_info *info = cc_kind_info_of(kind);
    const cc_plugin_descriptor *list[MAX_PLUGINS];
    size_t n = reg ? cc_registry_list(reg, kind, list, NULL, MAX_PLUGINS) : 0;
    if (n > MAX_PLUGINS) n = MAX_PLUGINS;
    char text[512];
    size_t len = strlen(info->decides);
    snprintf(text, sizeof text,
             "%s%s Default plugin: %s. `%s: NAME` is short for `%s: {plugin: NAME}`.",
             info->decides, len && info->decides[len - 1] == '.' ? "" : ".", info->default_plugin,
             info->name, info->name);
    OBJ(j);
    kv_str(j, "description", text);
    key(j, "anyOf");
    ARR(j);
    plugin_name_schema(j, reg ? list : NULL, n);
    OBJ(j);
    kv_str(j, "type", "object");
    kv_raw(j, "required", "[\"plugin\"]");
    key(j, "properties");
    OBJ(j);
    key(j, "plugin");
    plugin_name_schema(j, reg ? list : NULL, n);
    END(j);
    if (reg) {
        /* each plugin's block takes exactly its parameters; a plugin file
         * named by path is not known here, so its block stays open */
        key(j, "allOf");
        ARR(j);
        for (size_t i = 0; i < n; i++) {
            const cc_plugin_descriptor *d = list[i];
            OBJ(j);
            key(j, "if");
            OBJ(j);
            kv_raw(j, "required", "[\"plugin\"]");
            key(j, "properties");
            OBJ(j);
            key(j, "plugin");
            OBJ(j);
            kv_str(j, "const", d->name);
            END(j);
            END(j);
            END(j);
            key(j, "then");
            OBJ(j);
            key(j, "properties");
            OBJ(j);
            key(j, "plugin");
            OBJ(j);
            kv_str(j, "description", d->summary ? d->summary : "");
            END(j);
            for (size_t p = 0; p < d->n_params; p++) {
                key(j, d->params[p].name);
                param_number(j, &d->params[p]);
            }
            END(j);
            kv_raw(j, "additionalProperties", "false");
            END(j);
            END(j);
        }
        ENDA(j);
    }
    END(j);
    ENDA(j);
    END(j);
}

static void mechanisms_schema(jw *j, const cc_field *f, cc_plugin_registry *reg)
{
    OBJ(j);
    kv_str(j, "description", f->help);
    kv_raw(j, "type", "[\"object\", \"null\"]");
    kv_raw(j, "additionalProperties", "false");
    key(j, "properties");
    OBJ(j);
    for (int k = 0; k < CC_KIND_COUNT; k++) {
        key(j, cc_kind_name((cc_kind)k));
        kind_schema(j, (cc_kind)k, reg);
    }
    END(j);
    END(j);
}

/* sweep.c: product: {KEY: [values]}, zip: {KEY: [values]} or a list of them. */
static void sweep_schema(jw *j, const cc_field *f)
{
    static const char lists[] =
        "{\"type\": \"object\", \"propertyNames\": {\"pattern\": \"^[^.]+\\\\..+$\"}, "
        "\"additionalProperties\": {\"type\": \"array\", \"minItems\": 1}}";
    OBJ(j);
    kv_str(j, "description", f->help);
    kv_raw(j, "type", "[\"object\", \"null\"]");
    kv_raw(j, "additionalProperties", "false");
    key(j, "properties");
    OBJ(j);
    kv_raw(j, "product", lists);
    key(j, "zip");
    OBJ(j);
    key(j, "anyOf");
    ARR(j);
    raw(j, lists);
    OBJ(j);
    kv_str(j, "type", "array");
    kv_raw(j, "minItems", "1");
    kv_raw(j, "items", lists);
    END(j);
    ENDA(j);
    END(j);
    END(j);
    END(j);
}

int cc_model_schema_json(FILE *out, cc_plugin_registry *reg, cc_error *err)
{
    jw j = {.out = out};
    int rc = 0;
    const cc_block *top = cc_model_block("");
    char text[1024];
    snprintf(text, sizeof text,
             "A cellclutch model file (README: Model files), written by cellclutch %s "
             "(`cellclutch schema%s`) from its key table%s. `cellclutch check MODEL` also "
             "checks what a schema cannot: keys against each other, cells that overlap, a "
             "polarity list against count.",
             CELLCLUTCH_VERSION, reg ? " --plugins" : "",
             reg ? " and the schema of every plugin on its search path" : "");
    OBJ(&j);
    kv_str(&j, "$schema", "https://json-schema.org/draft/2020-12/schema");
    kv_str(&j, "title", "cellclutch model");
    kv_str(&j, "description", text);
    kv_raw(&j, "type", "[\"object\", \"null\"]");
    kv_raw(&j, "additionalProperties", "false");
    key(&j, "properties");
    OBJ(&j);
    for (size_t i = 0; i < top->n_fields; i++) {
        const cc_field *f = &top->fields[i];
        const cc_block *b = cc_model_block(f->name);
        key(&j, f->name);
        if (b)
            rc |= block_schema(&j, b, f->help);
        else if (!strcmp(f->name, "mechanisms"))
            mechanisms_schema(&j, f, reg);
        else if (!strcmp(f->name, "sweep"))
            sweep_schema(&j, f);
        else if (f->type == CC_FIELD_SPECIAL)
            rc |= special_schema(&j, "", f);
        else
            field_number(&j, f);
    }
    END(&j);
    END(&j);
    put(&j, "\n");
    if (rc != 0) return cc_error_set(err, "schema: a key of the table has no JSON Schema shape");
    if (j.failed || j.depth != 0 || fflush(out) != 0 || ferror(out))
        return cc_error_set(err, "schema: cannot write the schema");
    return 0;
}
