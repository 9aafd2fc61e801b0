/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Finding, opening and vetting mechanism plugins (core/model/plugin_registry.h).
 *
 * A registry owns every shared object it opened and the path strings it hands
 * out; both live until cc_registry_free. A descriptor is handed out only
 * after its ABI version, size, kind and schema were checked, so the rest of
 * the host can trust it. */
#include "plugin_registry.h"

#include <dirent.h>
#include <dlfcn.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cellclutch/kinds.h"
#include "model_schema.h"
#include "library_dir.h"
#include "paths.h"
#include "plugin_guard.h"
#include "plugin_kinds.h"

#ifndef CELLCLUTCH_BUILD_PLUGIN_DIR
#define CELLCLUTCH_BUILD_PLUGIN_DIR ""
#endif
#ifndef CELLCLUTCH_INSTALL_PLUGIN_DIR
#define CELLCLUTCH_INSTALL_PLUGIN_DIR ""
#endif
#ifndef CELLCLUTCH_BUILD_DIR
#define CELLCLUTCH_BUILD_DIR ""
#endif
/* The installed plugin folder relative to the installed executable's folder
 * (CMake derives it from the same install destinations it installs to). */
#ifndef CELLCLUTCH_PLUGIN_DIR_FROM_BIN
#define CELLCLUTCH_PLUGIN_DIR_FROM_BIN "../lib/cellclutch/plugins"
#endif

/* A descriptor file may list at most this many descriptors (guards against
 * an entry point that never returns NULL). */
#define CC_REGISTRY_MAX_DESCRIPTORS 256

/* An opened file and what the guard says while its code runs: its
 * constructors (dlopen), its entry point, its destructors (dlclose). */
typedef struct cc_open_file {
    char *path;
    void *handle;
    char *who; /* "the speed_load plugin 'hill' (/path/hill.so)" */
    cc_plugin_phase loading, entry, unloading;
} cc_open_file;

struct cc_plugin_registry {
    const cc_static_plugin *table; /* NULL: search the file system */
    char **dirs;                   /* search folders, in order */
    size_t n_dirs;
    char *search_path; /* dirs joined for messages */
    cc_open_file *files;
    size_t n_files, cap_files;
    struct adopted *adopted; /* host-sized copies of the descriptors handed out */
};

/* A descriptor handed out: a copy of the plugin's, and of its operation
 * table, at the host's sizes, with what a shorter one lacked left zero
 * (NULL operations), so the rest of the host reads every member. */
typedef struct adopted {
    struct adopted *next;
    const cc_plugin_descriptor *original;
    cc_plugin_descriptor desc;
    _Alignas(max_align_t) unsigned char ops[];
} adopted;

/* The host-sized copy of validated descriptor d (made once per
 * descriptor); NULL when out of memory. */
static const cc_plugin_descriptor *adopt(cc_plugin_registry *reg, const cc_plugin_descriptor *d)
{
    for (adopted *a = reg->adopted; a; a = a->next)
        if (a->original == d) return &a->desc;
    const cc_kind_info *k = cc_kind_info_of(d->kind);
    adopted *a = calloc(1, sizeof *a + k->ops_size);
    if (!a) return NULL;
    memcpy(&a->desc, d, d->size < sizeof a->desc ? d->size : sizeof a->desc);
    a->desc.size = sizeof a->desc;
    size_t ops_size = *(const size_t *)d->ops;
    memcpy(a->ops, d->ops, ops_size < k->ops_size ? ops_size : k->ops_size);
    *(size_t *)a->ops = k->ops_size;
    a->desc.ops = a->ops;
    a->original = d;
    a->next = reg->adopted;
    reg->adopted = a;
    return &a->desc;
}

/* ---- small string helpers ------------------------------------------------ */

static char *str_dup(const char *s)
{
    size_t n = strlen(s) + 1;
    char *p = malloc(n);
    if (p) memcpy(p, s, n);
    return p;
}

static char *str_printf(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static char *str_printf(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (n < 0) return NULL;
    char *p = malloc((size_t)n + 1);
    if (!p) return NULL;
    va_start(ap, fmt);
    vsnprintf(p, (size_t)n + 1, fmt, ap);
    va_end(ap);
    return p;
}

static int is_file(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

static int is_dir(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

static int name_is_valid(const char *name)
{
    if (!name || !*name) return 0;
    for (const char *p = name; *p; p++)
        if (!((*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9') || *p == '_')) return 0;
    return 1;
}

/* Parameter keys follow the model's own symbols (F_min, k_0): letters of
 * either case, digits and '_', not starting with a digit. */
static int param_name_is_valid(const char *name)
{
    if (!name || !*name || (*name >= '0' && *name <= '9')) return 0;
    for (const char *p = name; *p; p++)
        if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') ||
              *p == '_'))
            return 0;
    return 1;
}

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    return n >= m && strcmp(s + n - m, suffix) == 0;
}

/* ---- construction ---------------------------------------------------------- */

static void add_dir(cc_plugin_registry *reg, const char *dir)
{
    if (!dir || !*dir) return;
    for (size_t i = 0; i < reg->n_dirs; i++)
        if (strcmp(reg->dirs[i], dir) == 0) return;
    char **dirs = realloc(reg->dirs, (reg->n_dirs + 1) * sizeof *dirs);
    if (!dirs) return;
    reg->dirs = dirs;
    char *copy = str_dup(dir);
    if (copy) reg->dirs[reg->n_dirs++] = copy;
}

/* 1 when dir is root or lies below it. */
static int in_tree(const char *dir, const char *root)
{
    size_t n = strlen(root);
    return n > 0 && strncmp(dir, root, n) == 0 && (dir[n] == '\0' || dir[n] == '/');
}

/* Each ':'-separated folder of path. */
static void add_dirs(cc_plugin_registry *reg, const char *path)
{
    char *copy = str_dup(path);
    char *save = NULL;
    for (char *tok = copy ? strtok_r(copy, ":", &save) : NULL; tok;
         tok = strtok_r(NULL, ":", &save))
        add_dir(reg, tok);
    free(copy);
}

/* The installed plugin folder relative to the library, when the library
 * does not lie beside the executable (a program that embeds it): added
 * when it exists and is not a folder searched already. */
static void add_library_dir(cc_plugin_registry *reg)
{
    char *lib = cc_library_dir();
    char *dir = lib ? str_printf("%s/%s", lib, CELLCLUTCH_PLUGIN_DIR_FROM_LIB) : NULL;
    char *real = dir && is_dir(dir) ? cc_resolved_path(dir) : NULL;
    for (size_t i = 0; real && i < reg->n_dirs; i++) {
        char *other = cc_resolved_path(reg->dirs[i]);
        int same = other && strcmp(other, real) == 0;
        free(other);
        if (same) {
            free(real);
            real = NULL;
        }
    }
    if (real) add_dir(reg, dir);
    free(real);
    free(dir);
    free(lib);
}

cc_plugin_registry *cc_registry_new(const cc_static_plugin *static_table)
{
    return cc_registry_new_searching(static_table, NULL);
}

cc_plugin_registry *cc_registry_new_searching(const cc_static_plugin *static_table,
                                              const char *first)
{
    cc_plugin_registry *reg = calloc(1, sizeof *reg);
    if (!reg) return NULL;
    reg->table = static_table;
    if (first) add_dirs(reg, first);
    /* The build's plugin folder serves only programs of that build: an
     * installed executable must not pick up a stale build tree. */
    char *exe = cc_exe_dir();
    if (exe && in_tree(exe, CELLCLUTCH_BUILD_DIR)) add_dir(reg, CELLCLUTCH_BUILD_PLUGIN_DIR);
    if (exe) {
        char *a = str_printf("%s/plugins", exe);
        char *b = str_printf("%s/%s", exe, CELLCLUTCH_PLUGIN_DIR_FROM_BIN);
        add_dir(reg, a);
        add_dir(reg, b);
        free(a);
        free(b);
        free(exe);
    }
    add_library_dir(reg);
    add_dir(reg, CELLCLUTCH_INSTALL_PLUGIN_DIR);
    const char *env = getenv("CELLCLUTCH_PLUGIN_PATH");
    if (env) {
        char *copy = str_dup(env);
        char *save = NULL;
        for (char *tok = copy ? strtok_r(copy, ":", &save) : NULL; tok;
             tok = strtok_r(NULL, ":", &save))
            add_dir(reg, tok);
        free(copy);
    }

    size_t len = 1;
    for (size_t i = 0; i < reg->n_dirs; i++)
        len += strlen(reg->dirs[i]) + 2;
    reg->search_path = malloc(len + 32);
    if (reg->search_path) {
        reg->search_path[0] = '\0';
        if (static_table) strcpy(reg->search_path, "(built-in plugins)");
        for (size_t i = 0; !static_table && i < reg->n_dirs; i++) {
            if (i) strcat(reg->search_path, ", ");
            strcat(reg->search_path, reg->dirs[i]);
        }
        cc_plugin_guard_set_search_path(reg->search_path);
    }
    return reg;
}

void cc_registry_free(cc_plugin_registry *reg)
{
    if (!reg) return;
    for (size_t i = 0; i < reg->n_files; i++) {
        if (reg->files[i].handle) {
            cc_plugin_enter(&reg->files[i].unloading);
            dlclose(reg->files[i].handle);
            cc_plugin_leave();
        }
        free(reg->files[i].path);
        free(reg->files[i].who);
    }
    free(reg->files);
    for (size_t i = 0; i < reg->n_dirs; i++)
        free(reg->dirs[i]);
    free(reg->dirs);
    free(reg->search_path);
    for (adopted *a = reg->adopted, *next; a; a = next) {
        next = a->next;
        free(a);
    }
    free(reg);
}

const char *cc_registry_search_path(cc_plugin_registry *reg)
{
    return reg && reg->search_path ? reg->search_path : "";
}

/* ---- descriptor validation ------------------------------------------------- */

static size_t kind_ops_min_size(cc_kind kind)
{
    const cc_kind_info *k = cc_kind_info_of(kind);
    return k ? k->min_ops_size : 0;
}

size_t cc_param_storage(cc_param_type type, size_t *align)
{
    size_t size = 0, a = 1;
    switch (type) {
    case CC_PARAM_REAL:
        size = sizeof(double), a = _Alignof(double);
        break;
    case CC_PARAM_INT:
        size = sizeof(long), a = _Alignof(long);
        break;
    case CC_PARAM_BOOL:
        size = sizeof(int), a = _Alignof(int);
        break;
    }
    if (align) *align = a;
    return size;
}

static int in_range(const cc_param_spec *p, double v)
{
    if (v < p->min || v > p->max) return 0;
    if ((p->flags & CC_PARAM_MIN_EXCLUSIVE) && v == p->min) return 0;
    if ((p->flags & CC_PARAM_MAX_EXCLUSIVE) && v == p->max) return 0;
    return 1;
}

int cc_descriptor_validate(const cc_plugin_descriptor *d, cc_error *err)
{
    if (!d) return cc_error_set(err, "no descriptor");
    const char *kn = cc_kind_name(d->kind);
    const char *nm = d->name ? d->name : "(unnamed)";
    if (!kn) return cc_error_set(err, "plugin '%s' has an unknown kind %d", nm, (int)d->kind);
    if (!name_is_valid(d->name))
        return cc_error_set(err, "%s plugin name '%s' is not valid: use [a-z0-9_]+", kn, nm);
    if (!d->summary) return cc_error_set(err, "%s plugin '%s' has no summary", kn, nm);
    if (d->n_params > 0 && !d->params)
        return cc_error_set(err, "%s plugin '%s' declares %zu parameters but no table", kn, nm,
                            d->n_params);
    for (size_t i = 0; i < d->n_params; i++) {
        const cc_param_spec *p = &d->params[i];
        const char *pn = p->name ? p->name : "(unnamed)";
        if (!param_name_is_valid(p->name))
            return cc_error_set(err,
                                "%s plugin '%s': parameter %zu name '%s' is not valid: use "
                                "[A-Za-z_][A-Za-z0-9_]*",
                                kn, nm, i, pn);
        if (strcmp(p->name, "plugin") == 0)
            return cc_error_set(
                err, "%s plugin '%s': 'plugin' is reserved and cannot be a parameter", kn, nm);
        for (size_t j = 0; j < i; j++)
            if (d->params[j].name && strcmp(d->params[j].name, p->name) == 0)
                return cc_error_set(err, "%s plugin '%s': parameter '%s' is declared twice", kn, nm,
                                    pn);
        size_t align;
        size_t size = cc_param_storage(p->type, &align);
        if (size == 0)
            return cc_error_set(err, "%s plugin '%s': parameter '%s' has an unknown type %d", kn,
                                nm, pn, (int)p->type);
        if (p->offset > d->config_size || size > d->config_size - p->offset)
            return cc_error_set(err,
                                "%s plugin '%s': parameter '%s' at offset %zu (+%zu bytes) lies "
                                "outside the %zu-byte config",
                                kn, nm, pn, p->offset, size, d->config_size);
        if (p->offset % align != 0)
            return cc_error_set(err, "%s plugin '%s': parameter '%s' offset %zu is misaligned", kn,
                                nm, pn, p->offset);
        if (p->flags & ~(CC_PARAM_OPTIONAL | CC_PARAM_MIN_EXCLUSIVE | CC_PARAM_MAX_EXCLUSIVE))
            return cc_error_set(err, "%s plugin '%s': parameter '%s' has unknown flags 0x%x", kn,
                                nm, pn, p->flags);
        if (isnan(p->min) || isnan(p->max) || p->min > p->max)
            return cc_error_set(err, "%s plugin '%s': parameter '%s' range [%g, %g] is empty", kn,
                                nm, pn, p->min, p->max);
        if (!(p->flags & CC_PARAM_OPTIONAL)) {
            double v = p->default_value;
            if (!isfinite(v) || !in_range(p, v))
                return cc_error_set(err,
                                    "%s plugin '%s': parameter '%s' default %g is outside its "
                                    "range [%g, %g]",
                                    kn, nm, pn, v, p->min, p->max);
            if (p->type != CC_PARAM_REAL && v != floor(v))
                return cc_error_set(err,
                                    "%s plugin '%s': parameter '%s' default %g is not an integer",
                                    kn, nm, pn, v);
            if (p->type == CC_PARAM_BOOL && v != 0 && v != 1)
                return cc_error_set(
                    err, "%s plugin '%s': boolean parameter '%s' default %g is not 0 or 1", kn, nm,
                    pn, v);
        }
    }
    if (!d->ops) return cc_error_set(err, "%s plugin '%s' has no operation table", kn, nm);
    size_t ops_size = *(const size_t *)d->ops;
    if (ops_size < kind_ops_min_size(d->kind))
        return cc_error_set(err,
                            "%s plugin '%s': operation table of %zu bytes is smaller than the %zu "
                            "a %s plugin needs",
                            kn, nm, ops_size, kind_ops_min_size(d->kind), kn);
    const cc_kind_info *info = cc_kind_info_of(d->kind);
    if (info->required_op) {
        void (*op)(void);
        memcpy(&op, (const unsigned char *)d->ops + info->required_op, sizeof op);
        if (!op)
            return cc_error_set(err, "%s plugin '%s' has no %s operation", kn, nm,
                                info->required_op_name);
    }
    return 0;
}

/* ---- opening files --------------------------------------------------------- */

/* The handle and the owned copy of `path`, opening it on first use. On a
 * dlopen failure returns NULL with the message in err. */
static cc_open_file *open_file(cc_plugin_registry *reg, const char *path, const char *what,
                               cc_error *err)
{
    for (size_t i = 0; i < reg->n_files; i++)
        if (strcmp(reg->files[i].path, path) == 0) return &reg->files[i];
    if (reg->n_files == reg->cap_files) {
        size_t cap = reg->cap_files ? 2 * reg->cap_files : 8;
        cc_open_file *files = realloc(reg->files, cap * sizeof *files);
        if (!files) {
            cc_error_set(err, "out of memory");
            return NULL;
        }
        reg->files = files;
        reg->cap_files = cap;
    }
    char *copy = str_dup(path);
    /* A plugin named by its path has the path in `what` already. */
    char *who =
        strstr(what, path) ? str_printf("the %s", what) : str_printf("the %s (%s)", what, path);
    if (!copy || !who) {
        free(copy);
        free(who);
        cc_error_set(err, "out of memory");
        return NULL;
    }
    cc_plugin_phase loading = {
        .who = who, .op = "loading (dlopen runs its constructors)", .sample = -1};
    cc_plugin_guard_prepare();
    dlerror();
    cc_plugin_enter(&loading);
    void *handle = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    cc_plugin_leave();
    if (!handle) {
        const char *msg = dlerror();
        cc_error_set(err, "%s: cannot open %s: %s", what, path, msg ? msg : "unknown dlopen error");
        free(copy);
        free(who);
        return NULL;
    }
    cc_open_file *f = &reg->files[reg->n_files++];
    f->path = copy;
    f->handle = handle;
    f->who = who;
    f->loading = loading;
    f->entry = (cc_plugin_phase){.who = who, .op = CC_PLUGIN_ENTRY_SYMBOL, .sample = -1};
    f->unloading = (cc_plugin_phase){
        .who = who, .op = "unloading (dlclose runs its destructors)", .sample = -1};
    return f;
}

/* The entry point of an opened file, or NULL with a message. */
static cc_plugin_entry_fn file_entry(cc_open_file *f, const char *what, cc_error *err)
{
    dlerror();
    void *sym = dlsym(f->handle, CC_PLUGIN_ENTRY_SYMBOL);
    if (!sym) {
        const char *msg = dlerror();
        cc_error_set(err, "%s: %s does not export the symbol %s (%s); is it a cellclutch plugin?",
                     what, f->path, CC_PLUGIN_ENTRY_SYMBOL, msg ? msg : "symbol is NULL");
        return NULL;
    }
    cc_plugin_entry_fn fn;
    memcpy(&fn, &sym, sizeof fn);
    return fn;
}

/* Check the fields every later check relies on: ABI version and size. */
static int descriptor_header_ok(const cc_plugin_descriptor *d, const char *what, const char *where,
                                cc_error *err)
{
    if (d->size < CC_PLUGIN_DESCRIPTOR_SIZE_V2_0) {
        /* ABI 1 began the descriptor with abi_major (an unsigned), not size. */
        unsigned first;
        memcpy(&first, d, sizeof first);
        if (first >= 1 && first < CC_ABI_MAJOR && d->size < 64)
            return cc_error_set(err, "%s: %s was built for ABI %u, this cellclutch has ABI %d",
                                what, where, first, CC_ABI_MAJOR);
        return cc_error_set(err,
                            "%s: %s has a descriptor of %zu bytes, smaller than the %zu of ABI "
                            "%d.0, the least this cellclutch accepts",
                            what, where, d->size, (size_t)CC_PLUGIN_DESCRIPTOR_SIZE_V2_0,
                            CC_ABI_MAJOR);
    }
    if (d->abi_major != CC_ABI_MAJOR)
        return cc_error_set(err, "%s: %s was built for ABI %u, this cellclutch has ABI %d", what,
                            where, d->abi_major, CC_ABI_MAJOR);
    return 0;
}

/* Choose the descriptor of `kind` (named `name` when not NULL) among the
 * ones `entry` returns. *other_kind, when set, names a descriptor of the
 * right name (or the first one) of another kind, for the message. Returns
 * NULL with a message in err; *hard is set when the file is broken (ABI,
 * size, schema), which stops a search. */
static const cc_plugin_descriptor *pick(cc_plugin_entry_fn entry, cc_kind kind, const char *name,
                                        const char *what, const char *where, int *hard,
                                        cc_error *err)
{
    const char *kn = cc_kind_name(kind);
    const cc_plugin_descriptor *other = NULL; /* another kind, preferably of that name */
    char names[512] = "";
    *hard = 0;
    for (unsigned i = 0; i < CC_REGISTRY_MAX_DESCRIPTORS; i++) {
        const cc_plugin_descriptor *d = entry(i);
        if (!d) break;
        if (descriptor_header_ok(d, what, where, err) != 0) {
            *hard = 1;
            return NULL;
        }
        int named = !name || (d->name && strcmp(d->name, name) == 0);
        if (d->kind == kind && named) {
            cc_error e;
            if (cc_descriptor_validate(d, &e) != 0) {
                *hard = 1;
                cc_error_set(err, "%s: %s has an invalid schema: %s", what, where, e.message);
                return NULL;
            }
            return d;
        }
        if (d->kind == kind) {
            if (d->name && strlen(names) + strlen(d->name) + 3 < sizeof names) {
                if (names[0]) strcat(names, ", ");
                strcat(names, d->name);
            }
        } else if (!other || (named && name)) {
            if (!other || !(name && other->name && strcmp(other->name, name) == 0)) other = d;
        }
    }
    if (names[0])
        cc_error_set(err, "%s: %s holds no %s plugin named '%s' (it holds: %s)", what, where, kn,
                     name ? name : "", names);
    else if (other && cc_kind_name(other->kind))
        cc_error_set(err, "%s: %s is a %s plugin ('%s'), not a %s plugin", what, where,
                     cc_kind_name(other->kind), other->name ? other->name : "?", kn);
    else if (other)
        cc_error_set(err, "%s: %s declares an unknown kind %d, not a %s plugin", what, where,
                     (int)other->kind, kn);
    else
        cc_error_set(err, "%s: %s holds no plugins", what, where);
    return NULL;
}

/* Open `path` and pick from it. */
static const cc_plugin_descriptor *find_in_file(cc_plugin_registry *reg, const char *path,
                                                cc_kind kind, const char *name, const char *what,
                                                const char **loaded_from, int *hard, cc_error *err)
{
    *hard = 1;
    cc_open_file *f = open_file(reg, path, what, err);
    if (!f) return NULL;
    cc_plugin_entry_fn entry = file_entry(f, what, err);
    if (!entry) return NULL;
    /* The entry point and the descriptors it returns are the plugin's. */
    cc_plugin_enter(&f->entry);
    const cc_plugin_descriptor *d = pick(entry, kind, name, what, f->path, hard, err);
    cc_plugin_leave();
    if (d && loaded_from) *loaded_from = f->path;
    return d;
}

/* "path.so:name" splits into path and name; otherwise name is NULL. */
static char *split_explicit(const char *spec, char **name)
{
    *name = NULL;
    const char *colon = strrchr(spec, ':');
    if (colon && !strchr(colon, '/') && colon > spec && name_is_valid(colon + 1)) {
        size_t n = (size_t)(colon - spec);
        if (n >= 3 && strncmp(colon - 3, ".so", 3) == 0) {
            char *path = malloc(n + 1);
            if (!path) return NULL;
            memcpy(path, spec, n);
            path[n] = '\0';
            *name = str_dup(colon + 1);
            return path;
        }
    }
    return str_dup(spec);
}

static int is_explicit(const char *s)
{
    return strchr(s, '/') || ends_with(s, ".so") || strstr(s, ".so:");
}

static const cc_plugin_descriptor *find_explicit(cc_plugin_registry *reg, cc_kind kind,
                                                 const char *spec, const char **loaded_from,
                                                 cc_error *err)
{
    const char *kn = cc_kind_name(kind);
    char *name = NULL;
    char *path = split_explicit(spec, &name);
    if (!path) {
        cc_error_set(err, "out of memory");
        return NULL;
    }
    /* dlopen would search the library path for a name without '/'. */
    if (!strchr(path, '/')) {
        char *local = str_printf("./%s", path);
        free(path);
        path = local;
        if (!path) {
            free(name);
            cc_error_set(err, "out of memory");
            return NULL;
        }
    }
    char what[256];
    snprintf(what, sizeof what, "%s plugin '%s'", kn, spec);
    const cc_plugin_descriptor *d = NULL;
    int hard;
    if (!is_file(path))
        cc_error_set(err, "%s: file %s not found", what, path);
    else
        d = find_in_file(reg, path, kind, name, what, loaded_from, &hard, err);
    free(path);
    free(name);
    return d;
}

static const cc_plugin_descriptor *find_static(cc_plugin_registry *reg, cc_kind kind,
                                               const char *name, const char **loaded_from,
                                               cc_error *err)
{
    const char *kn = cc_kind_name(kind);
    char what[256];
    snprintf(what, sizeof what, "%s plugin '%s'", kn, name);
    for (const cc_static_plugin *row = reg->table; row->entry; row++) {
        if (!row->kind || strcmp(row->kind, kn) != 0) continue;
        for (unsigned i = 0; i < CC_REGISTRY_MAX_DESCRIPTORS; i++) {
            const cc_plugin_descriptor *d = row->entry(i);
            if (!d) break;
            if (d->kind != kind || !d->name || strcmp(d->name, name) != 0) continue;
            if (descriptor_header_ok(d, what, "the built-in table", err) != 0) return NULL;
            cc_error e;
            if (cc_descriptor_validate(d, &e) != 0) {
                cc_error_set(err, "%s: invalid schema: %s", what, e.message);
                return NULL;
            }
            if (loaded_from) *loaded_from = "(built in)";
            return d;
        }
    }
    const cc_plugin_descriptor *list[64];
    size_t n = cc_registry_list(reg, kind, list, NULL, 64);
    char names[512] = "";
    for (size_t i = 0; i < n && i < 64; i++) {
        if (strlen(names) + strlen(list[i]->name) + 3 >= sizeof names) break;
        if (names[0]) strcat(names, ", ");
        strcat(names, list[i]->name);
    }
    cc_error_set(err, "unknown %s plugin '%s' (built-in %s plugins: %s)", kn, name, kn,
                 names[0] ? names : "none");
    return NULL;
}

/* Names of plugin files (NAME.so, NAME a valid plugin name), each once. */
typedef struct file_names {
    char **names;
    size_t n, cap;
} file_names;

static int so_filter(const struct dirent *e);

/* Add the NAME of each regular file DIR/NAME.so, from the folder's listing
 * and stat alone: no file is opened. */
static void add_file_names(file_names *l, const char *dir)
{
    if (!is_dir(dir)) return;
    struct dirent **entries = NULL;
    int n = scandir(dir, &entries, so_filter, alphasort);
    for (int i = 0; i < n; i++) {
        const char *file = entries[i]->d_name;
        size_t len = strlen(file) - 3;
        char *name = malloc(len + 1);
        char *path = str_printf("%s/%s", dir, file);
        int keep = name && path && is_file(path);
        if (keep) {
            memcpy(name, file, len);
            name[len] = '\0';
            keep = name_is_valid(name);
        }
        for (size_t j = 0; keep && j < l->n; j++)
            if (strcmp(l->names[j], name) == 0) keep = 0;
        if (keep && l->n == l->cap) {
            size_t cap = l->cap ? 2 * l->cap : 16;
            char **grown = realloc(l->names, cap * sizeof *grown);
            if (grown) {
                l->names = grown;
                l->cap = cap;
            } else {
                keep = 0;
            }
        }
        if (keep)
            l->names[l->n++] = name;
        else
            free(name);
        free(path);
        free(entries[i]);
    }
    free(entries);
}

static const cc_plugin_descriptor *find_named(cc_plugin_registry *reg, cc_kind kind,
                                              const char *name, const char **loaded_from,
                                              cc_error *err)
{
    const char *kn = cc_kind_name(kind);
    char what[256];
    snprintf(what, sizeof what, "%s plugin '%s'", kn, name);
    if (!name_is_valid(name)) {
        cc_error_set(err,
                     "%s: not a valid plugin name (names are [a-z0-9_]+; a path needs a '/' or "
                     "the suffix .so)",
                     what);
        return NULL;
    }
    cc_error soft;
    int have_soft = 0;
    for (size_t i = 0; i < reg->n_dirs; i++) {
        for (int flat = 0; flat < 2; flat++) {
            char *path = flat ? str_printf("%s/%s.so", reg->dirs[i], name)
                              : str_printf("%s/%s/%s.so", reg->dirs[i], kn, name);
            if (!path) {
                cc_error_set(err, "out of memory");
                return NULL;
            }
            if (!is_file(path)) {
                free(path);
                continue;
            }
            int hard;
            const cc_plugin_descriptor *d =
                find_in_file(reg, path, kind, name, what, loaded_from, &hard, err);
            free(path);
            if (d || hard) return d;
            /* A file of this name holds only other kinds: keep looking, but
             * say so if nothing else turns up. */
            if (!have_soft) {
                soft = *err;
                have_soft = 1;
            }
        }
    }
    if (have_soft) {
        *err = soft;
        return NULL;
    }
    /* Nothing of that name: suggest from the file names alone. Opening the
     * other files to read their descriptors would run the constructors of
     * whatever libraries lie on the search path. */
    file_names found = {0};
    for (size_t i = 0; i < reg->n_dirs; i++) {
        char *sub = str_printf("%s/%s", reg->dirs[i], kn);
        if (sub) add_file_names(&found, sub);
        free(sub);
        add_file_names(&found, reg->dirs[i]);
    }
    const char *near = cc_suggest(name, (const char *const *)found.names, found.n);
    char names[512] = "";
    for (size_t i = 0; i < found.n; i++) {
        if (strlen(names) + strlen(found.names[i]) + 3 >= sizeof names) break;
        if (names[0]) strcat(names, ", ");
        strcat(names, found.names[i]);
    }
    char hint[128] = "";
    if (near) snprintf(hint, sizeof hint, " (did you mean '%s'?)", near);
    /* The suggestion first: a long search path may fill the message. */
    cc_error_set(err,
                 "unknown %s plugin '%s'%s: no %s/%s.so or %s.so in any of the folders searched "
                 "(%s; add folders with CELLCLUTCH_PLUGIN_PATH); %s plugin files there: %s",
                 kn, name, hint, kn, name, name, reg->n_dirs ? reg->search_path : "none", kn,
                 names[0] ? names : "none");
    for (size_t i = 0; i < found.n; i++)
        free(found.names[i]);
    free(found.names);
    return NULL;
}

const cc_plugin_descriptor *cc_registry_find(cc_plugin_registry *reg, cc_kind kind,
                                             const char *name_or_path, const char **loaded_from,
                                             cc_error *err)
{
    if (!reg || !name_or_path || !cc_kind_name(kind)) {
        cc_error_set(err, "cc_registry_find: bad arguments");
        return NULL;
    }
    const cc_plugin_descriptor *d;
    if (is_explicit(name_or_path))
        d = find_explicit(reg, kind, name_or_path, loaded_from, err);
    else if (reg->table)
        d = find_static(reg, kind, name_or_path, loaded_from, err);
    else
        d = find_named(reg, kind, name_or_path, loaded_from, err);
    if (!d) return NULL;
    const cc_plugin_descriptor *a = adopt(reg, d);
    if (!a) cc_error_set(err, "out of memory for the %s plugin '%s'", cc_kind_name(kind), d->name);
    return a;
}

/* ---- listing ---------------------------------------------------------------- */

typedef struct list_state {
    cc_plugin_registry *reg;
    const cc_plugin_descriptor **out;
    const char **paths;
    size_t max, count;
    const char **seen; /* names seen so far */
    size_t n_seen, cap_seen;
} list_state;

static void list_add(list_state *s, const cc_plugin_descriptor *d, const char *path)
{
    for (size_t i = 0; i < s->n_seen; i++)
        if (strcmp(s->seen[i], d->name) == 0) return;
    if (s->n_seen == s->cap_seen) {
        size_t cap = s->cap_seen ? 2 * s->cap_seen : 16;
        const char **seen = realloc(s->seen, cap * sizeof *seen);
        if (!seen) return;
        s->seen = seen;
        s->cap_seen = cap;
    }
    s->seen[s->n_seen++] = d->name;
    if (s->count < s->max) {
        if (s->out) s->out[s->count] = d;
        if (s->paths) s->paths[s->count] = path;
    }
    s->count++;
}

static void list_entry(list_state *s, cc_plugin_entry_fn entry, cc_kind kind, const char *path)
{
    for (unsigned i = 0; i < CC_REGISTRY_MAX_DESCRIPTORS; i++) {
        const cc_plugin_descriptor *d = entry(i);
        if (!d) break;
        if (d->size < CC_PLUGIN_DESCRIPTOR_SIZE_V2_0 || d->abi_major != CC_ABI_MAJOR) return;
        if (d->kind == kind && cc_descriptor_validate(d, NULL) == 0) {
            const cc_plugin_descriptor *a = adopt(s->reg, d);
            if (a) list_add(s, a, path);
        }
    }
}

static int so_filter(const struct dirent *e)
{
    return ends_with(e->d_name, ".so");
}

static void list_dir(cc_plugin_registry *reg, list_state *s, cc_kind kind, const char *dir)
{
    if (!is_dir(dir)) return;
    char what[64];
    snprintf(what, sizeof what, "file opened to list the %s plugins", cc_kind_name(kind));
    struct dirent **names = NULL;
    int n = scandir(dir, &names, so_filter, alphasort);
    for (int i = 0; i < n; i++) {
        char *path = str_printf("%s/%s", dir, names[i]->d_name);
        if (path && is_file(path)) {
            cc_open_file *f = open_file(reg, path, what, NULL);
            cc_plugin_entry_fn entry = f ? file_entry(f, what, NULL) : NULL;
            if (entry) {
                cc_plugin_enter(&f->entry);
                list_entry(s, entry, kind, f->path);
                cc_plugin_leave();
            }
        }
        free(path);
        free(names[i]);
    }
    free(names);
}

size_t cc_registry_list(cc_plugin_registry *reg, cc_kind kind, const cc_plugin_descriptor **out,
                        const char **paths, size_t max)
{
    if (!reg || !cc_kind_name(kind)) return 0;
    list_state s = {.reg = reg, .out = out, .paths = paths, .max = max};
    if (reg->table) {
        for (const cc_static_plugin *row = reg->table; row->entry; row++)
            if (row->kind && strcmp(row->kind, cc_kind_name(kind)) == 0)
                list_entry(&s, row->entry, kind, "(built in)");
    } else {
        for (size_t i = 0; i < reg->n_dirs; i++) {
            char *sub = str_printf("%s/%s", reg->dirs[i], cc_kind_name(kind));
            if (sub) list_dir(reg, &s, kind, sub);
            free(sub);
            list_dir(reg, &s, kind, reg->dirs[i]);
        }
    }
    free(s.seen);
    return s.count;
}
