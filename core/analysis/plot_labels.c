/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What tells the inputs of a figure apart (plot.h): each source's facts
 * (its model's name, the sweep point's values, the `--set` overrides the
 * file records in its root attribute model_sets, the plugin of each
 * mechanism), the label of each curve from the facts not every source
 * shares, and a title from those they all share. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <hdf5.h>

#include "plot.h"

/* The longest model_sets attribute read (the --set lines). */
#define SETS_MAX_BYTES 65536

/* s with every control character (but newlines) and every byte that is not
 * UTF-8 text shown as '?', in place */
static void printable(char *s)
{
    size_t n = strlen(s);
    for (size_t i = 0; i < n;) {
        size_t len = cc_plot_utf8_char((const unsigned char *)s + i, n - i);
        if (len == 0 || (len == 1 && (unsigned char)s[i] < 0x20 && s[i] != '\n') || s[i] == 0x7f) {
            s[i++] = '?';
            continue;
        }
        i += len;
    }
}

/* The root attribute model_sets of the HDF5 file at path as a string
 * (malloc'd; "" when the file has none). A present attribute must be one
 * string of at most SETS_MAX_BYTES; NULL with err naming the file and the
 * attribute otherwise. */
static char *read_sets(const char *path, cc_error *err)
{
    hid_t file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file < 0) {
        cc_plot_bad(err, "%s: cannot open as HDF5", path);
        return NULL;
    }
    char *out = NULL;
    const char *problem = NULL;
    htri_t has = H5Aexists(file, "model_sets");
    if (has == 0) out = strdup("");
    if (has < 0) problem = "cannot be read";
    hid_t attr = has > 0 ? H5Aopen(file, "model_sets", H5P_DEFAULT) : H5I_INVALID_HID;
    hid_t type = attr >= 0 ? H5Aget_type(attr) : H5I_INVALID_HID;
    hid_t space = attr >= 0 ? H5Aget_space(attr) : H5I_INVALID_HID;
    if (has > 0 && (attr < 0 || type < 0 || space < 0)) problem = "cannot be read";
    if (has > 0 && !problem &&
        (H5Tget_class(type) != H5T_STRING || H5Sget_simple_extent_type(space) != H5S_SCALAR))
        problem = "is not one string";
    if (has > 0 && !problem) {
        htri_t var = H5Tis_variable_str(type);
        hid_t mem = H5Tcopy(H5T_C_S1);
        H5T_cset_t cset = H5Tget_cset(type);
        if (mem >= 0 && (cset < 0 || H5Tset_cset(mem, cset) < 0)) {
            H5Tclose(mem);
            mem = H5I_INVALID_HID;
        }
        if (var > 0) {
            char *v = NULL;
            if (mem < 0 || H5Tset_size(mem, H5T_VARIABLE) < 0 || H5Aread(attr, mem, &v) < 0)
                problem = "cannot be read";
            else if (!v)
                out = strdup("");
            else if (strlen(v) > SETS_MAX_BYTES)
                problem = "is longer than 65536 bytes";
            else
                out = strdup(v);
            if (v) H5free_memory(v);
        } else if (var == 0) {
            size_t size = H5Tget_size(type);
            if (size == 0 || size > SETS_MAX_BYTES)
                problem = "is empty or longer than 65536 bytes";
            else if (!(out = calloc(1, size + 1)))
                problem = "cannot be held in memory";
            else if (mem < 0 || H5Tset_size(mem, size) < 0 || H5Aread(attr, mem, out) < 0) {
                problem = "cannot be read";
                free(out);
                out = NULL;
            }
        } else {
            problem = "cannot be read";
        }
        if (mem >= 0) H5Tclose(mem);
    }
    if (space >= 0) H5Sclose(space);
    if (type >= 0) H5Tclose(type);
    if (attr >= 0) H5Aclose(attr);
    H5Fclose(file);
    if (problem) {
        free(out);
        cc_plot_bad(err, "%s:/: attribute 'model_sets' %s (the --set lines, one string)", path,
                    problem);
        return NULL;
    }
    if (!out) cc_error_set(err, "out of memory");
    if (out) printable(out);
    return out;
}

static int add_fact(cc_plot_facts *f, const char *key, const char *value)
{
    if (f->n >= CC_PLOT_MAX_FACTS) return 0; /* the rest is not shown */
    snprintf(f->key[f->n], sizeof f->key[0], "%s", key);
    snprintf(f->value[f->n], sizeof f->value[0], "%s", value);
    f->n++;
    return 0;
}

static int has_key(const cc_plot_facts *f, const char *key)
{
    for (int i = 0; i < f->n; i++)
        if (!strcmp(f->key[i], key)) return 1;
    return 0;
}

/* The plugin name a mechanism's value names alone ("none", "{plugin:
 * none}") into name; 0 when it sets more than its plugin. */
static int plugin_only(const char *value, char *name, size_t size)
{
    const char *v = value;
    size_t len = strlen(v);
    if (len > 2 && v[0] == '{' && v[len - 1] == '}') {
        char inner[256];
        snprintf(inner, sizeof inner, "%.*s", (int)(len - 2), v + 1);
        char *k = inner;
        while (*k == ' ')
            k++;
        if (strncmp(k, "plugin:", 7) != 0) return 0;
        k += 7;
        while (*k == ' ')
            k++;
        size_t n = strlen(k);
        while (n > 0 && k[n - 1] == ' ')
            k[--n] = 0;
        v = k;
        len = n;
        if (strpbrk(v, ",:{}[]")) return 0;
        snprintf(name, size, "%s", v);
        return len > 0;
    }
    if (len == 0 || strpbrk(v, ",:{}[] ")) return 0;
    snprintf(name, size, "%s", v);
    return 1;
}

/* A sweep point's values ("KEY=VALUE, KEY=VALUE", a value's own ", " inside
 * braces, brackets or quotes) as facts of their own. A value that only
 * chooses a mechanism's plugin is kept as a `raw` fact, since the plugin
 * loaded (a fact of its own) says the same in one spelling; its key goes
 * to plugins[] (at most 8). The count of those keys. */
static int add_swept(cc_plot_facts *f, char *sweep, char plugins[8][64])
{
    int n_plugins = 0;
    char *item = sweep;
    while (item && *item) {
        int depth = 0, quote = 0;
        char *c = item, *next = NULL;
        for (; *c; c++) {
            if (quote) {
                quote = *c != quote;
                continue;
            }
            if (*c == '"' || *c == '\'') quote = *c;
            if (*c == '{' || *c == '[') depth++;
            if ((*c == '}' || *c == ']') && depth > 0) depth--;
            if (depth == 0 && c[0] == ',' && c[1] == ' ') {
                *c = 0;
                next = c + 2;
                break;
            }
        }
        char *eq = strchr(item, '=');
        if (eq && eq != item) {
            *eq = 0;
            const char *key = item, *value = eq + 1;
            char kind[64], plugin[64];
            size_t klen = strlen(key);
            int mech = !strncmp(key, "mechanisms.", 11) && !strchr(key + 11, '.');
            int mech_plugin = !strncmp(key, "mechanisms.", 11) && klen > 7 &&
                              !strcmp(key + klen - 7, ".plugin") &&
                              strchr(key + 11, '.') == key + klen - 7;
            if ((mech || mech_plugin) && plugin_only(value, plugin, sizeof plugin)) {
                snprintf(kind, sizeof kind, "%.*s.plugin", (int)(mech_plugin ? klen - 7 : klen),
                         key);
                if (n_plugins < 8) snprintf(plugins[n_plugins++], 64, "%s", kind);
                if (f->n < CC_PLOT_MAX_FACTS) f->raw[f->n] = 1;
            }
            add_fact(f, key, value);
        }
        item = next;
    }
    return n_plugins;
}

int cc_plot_facts_read(cc_plot_facts *f, const char *path, const cc_h5r *r, cc_error *err)
{
    memset(f, 0, sizeof *f);
    const cc_h5r_info *in = cc_h5r_get_info(r);
    char name[sizeof in->model_name];
    snprintf(name, sizeof name, "%s", in->model_name);
    printable(name);
    snprintf(f->model, sizeof f->model, "%s", name);
    f->point = in->point;
    add_fact(f, "model", name);
    char swept_plugin[8][64];
    int n_swept_plugin = 0;
    if (in->point >= 0) {
        char sweep[sizeof in->sweep];
        snprintf(sweep, sizeof sweep, "%s", in->sweep);
        printable(sweep);
        n_swept_plugin = add_swept(f, sweep, swept_plugin);
    }
    char *sets = path ? read_sets(path, err) : strdup("");
    if (!sets) return path ? CC_PLOT_BAD_DATA : cc_error_set(err, "out of memory");
    /* each line KEY=VALUE; a mechanism's plugin comes from what was loaded */
    char set_plugin[8][64];
    int n_set_plugin = 0;
    for (char *line = sets, *next; line && *line; line = next) {
        next = strchr(line, '\n');
        if (next) *next++ = 0;
        char *eq = strchr(line, '=');
        if (!eq || eq == line) continue;
        *eq = 0;
        const char *key = line, *value = eq + 1;
        size_t klen = strlen(key);
        if (!strcmp(key, "sweep") || !strncmp(key, "sweep.", 6)) continue; /* not a point's */
        if (strncmp(key, "mechanisms.", 11) == 0 && klen > 7 &&
            !strcmp(key + klen - 7, ".plugin")) {
            if (n_set_plugin < 8) snprintf(set_plugin[n_set_plugin++], 64, "%s", key);
            continue;
        }
        if (!has_key(f, key)) add_fact(f, key, value);
    }
    free(sets);
    const struct {
        const char *key, *value;
    } mech[] = {{"mechanisms.speed_load.plugin", in->speed_load},
                {"mechanisms.cil.plugin", in->cil},
                {"mechanisms.division.plugin", in->division},
                {"mechanisms.boundary.plugin", in->boundary},
                {"mechanisms.substrate.plugin", in->substrate}};
    f->first_mechanism = f->n;
    for (size_t k = 0; k < sizeof mech / sizeof mech[0]; k++) {
        char v[64];
        snprintf(v, sizeof v, "%s", mech[k].value);
        printable(v);
        if (!v[0] || f->n >= CC_PLOT_MAX_FACTS) continue;
        for (int j = 0; j < n_set_plugin; j++)
            if (!strcmp(set_plugin[j], mech[k].key)) f->set_mechanism[f->n] = 1;
        for (int j = 0; j < n_swept_plugin; j++)
            if (!strcmp(swept_plugin[j], mech[k].key)) f->set_mechanism[f->n] = 1;
        add_fact(f, mech[k].key, v);
    }
    return 0;
}

/* Whether every one of the n facts lists holds key = value. */
static int shared(const cc_plot_facts *all, int n, const char *key, const char *value)
{
    for (int s = 0; s < n; s++) {
        int found = 0;
        for (int i = 0; i < all[s].n && !found; i++)
            found = !strcmp(all[s].key[i], key) && !strcmp(all[s].value[i], value);
        if (!found) return 0;
    }
    return 1;
}

/* append "text" to buf (size bytes) after sep when buf is not empty */
static void append(char *buf, size_t size, const char *sep, const char *text)
{
    size_t len = strlen(buf);
    /* cut at the end of buf (possibly inside a character: drawn as '?') */
    for (const char *part[2] = {len ? sep : "", text}, **q = part; q < part + 2; q++)
        for (const char *c = *q; *c && len + 1 < size; c++)
            buf[len++] = *c;
    buf[len] = 0;
}

/* The facts of f not shared by all n, as "KEY=VALUE, ..." (the model's
 * name as it is) into buf: the raw ones (raw = 1) or the others. */
static void differing(const cc_plot_facts *all, int n, const cc_plot_facts *f, int raw, char *buf,
                      size_t size)
{
    buf[0] = 0;
    for (int i = 0; i < f->n; i++) {
        if (f->raw[i] != raw || shared(all, n, f->key[i], f->value[i])) continue;
        char item[700];
        if (!strcmp(f->key[i], "model"))
            snprintf(item, sizeof item, "%s", f->value[i]);
        else
            snprintf(item, sizeof item, "%s=%s", f->key[i], f->value[i]);
        append(buf, size, ", ", item);
    }
}

/* source i's file name (and point) into buf */
static void file_label(const cc_plot_facts *f, const char *file, char *buf, size_t size)
{
    const char *base = file ? strrchr(file, '/') : NULL;
    char tmp[512];
    snprintf(tmp, sizeof tmp, "%s", base ? base + 1 : file ? file : "(file)");
    printable(tmp);
    buf[0] = 0;
    append(buf, size, "", tmp);
    if (f->point >= 0) {
        char point[32];
        snprintf(point, sizeof point, " point %ld", f->point);
        append(buf, size, "", point);
    }
}

static int duplicate(char (*labels)[CC_PLOT_LABEL_SIZE], int n, int i)
{
    for (int j = 0; j < n; j++)
        if (j != i && !strcmp(labels[i], labels[j])) return 1;
    return 0;
}

void cc_plot_labels(const cc_plot_facts *all, int n, const char *const *files,
                    char (*labels)[CC_PLOT_LABEL_SIZE])
{
    for (int i = 0; i < n; i++)
        differing(all, n, &all[i], 0, labels[i], CC_PLOT_LABEL_SIZE);
    /* the same label twice: the swept values as they were spelt, then the file */
    int dup[CC_PLOT_MAX_CURVES] = {0};
    for (int i = 0; i < n && i < CC_PLOT_MAX_CURVES; i++)
        dup[i] = !labels[i][0] || duplicate(labels, n, i);
    char(*raw)[CC_PLOT_LABEL_SIZE] = calloc((size_t)n, sizeof *raw);
    cc_plot_facts *group = malloc((size_t)n * sizeof *group);
    for (int i = 0; raw && group && i < n && i < CC_PLOT_MAX_CURVES; i++) {
        if (!dup[i]) continue;
        /* what tells it apart from those of the same label */
        int m = 0, self = 0;
        for (int j = 0; j < n; j++)
            if (!strcmp(labels[j], labels[i])) {
                if (j == i) self = m;
                group[m++] = all[j];
            }
        differing(group, m, &group[self], 1, raw[i], sizeof raw[i]);
    }
    for (int i = 0; raw && i < n && i < CC_PLOT_MAX_CURVES; i++)
        if (dup[i] && raw[i][0]) append(labels[i], CC_PLOT_LABEL_SIZE, ", ", raw[i]);
    free(raw);
    free(group);
    for (int i = 0; i < n && i < CC_PLOT_MAX_CURVES; i++)
        dup[i] = !labels[i][0] || duplicate(labels, n, i);
    for (int i = 0; i < n && i < CC_PLOT_MAX_CURVES; i++) {
        if (!dup[i]) continue;
        char name[CC_PLOT_LABEL_SIZE];
        file_label(&all[i], files ? files[i] : NULL, name, sizeof name);
        if (labels[i][0]) {
            char tmp[CC_PLOT_LABEL_SIZE + 8];
            snprintf(tmp, sizeof tmp, " (%s)", name);
            append(labels[i], CC_PLOT_LABEL_SIZE, "", tmp);
        } else {
            snprintf(labels[i], CC_PLOT_LABEL_SIZE, "%s", name);
        }
    }
}

void cc_plot_title_name(const cc_plot_facts *all, int n, char *buf, size_t size)
{
    buf[0] = 0;
    const cc_plot_facts *f = &all[0];
    if (shared(all, n, "model", f->model)) append(buf, size, "", f->model);
    char sets[1024] = "";
    for (int i = 0; i < f->n; i++) {
        if (!strcmp(f->key[i], "model") || f->raw[i]) continue;
        /* a mechanism's plugin when --set or the sweep chose it */
        if (i >= f->first_mechanism && !f->set_mechanism[i]) continue;
        if (!shared(all, n, f->key[i], f->value[i])) continue;
        char item[700];
        snprintf(item, sizeof item, "%s=%s", f->key[i], f->value[i]);
        append(sets, sizeof sets, ", ", item);
    }
    if (sets[0]) {
        char tmp[1100];
        snprintf(tmp, sizeof tmp, " [%s]", sets);
        append(buf, size, "", tmp);
    }
}
