/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The plugin ABI: what a mechanism plugin exports and what the host promises.
 *
 * A plugin is one shared object exporting one symbol, `cc_plugin_entry`,
 * which returns its descriptors by index and NULL past the last one (so one
 * file may hold several variants). A descriptor names the plugin, declares
 * its parameter schema, and points to the operation table of its kind
 * (kinds.h). The host validates the YAML block of the plugin against the
 * schema, fills a config struct of `config_size` bytes (defaults included)
 * and hands it to `create`. A plugin declares every parameter it uses in
 * its schema, except the shared ones of cc_params; a default that depends
 * on a shared parameter (T_div = 0.99 T_s) is declared CC_PARAM_OPTIONAL
 * and computed in create, and the help says so.
 *
 * Rules every plugin MUST follow: no mutable statics (two instances and
 * parallel samples share the code); no exit, abort, printf or longjmp;
 * report failure through the returned status and the cc_error; never seed
 * or own a random generator; never include a host (core/) header. */
#ifndef CELLCLUTCH_PLUGIN_H
#define CELLCLUTCH_PLUGIN_H

#include <stddef.h>
#include <stdint.h>

#include "error.h"
#include "host.h"
#include "params.h"

/* A host refuses a descriptor whose abi_major differs from its own.
 *
 * ABI 2 (from ABI 1):
 * - every struct that crosses the boundary starts with its size: the
 *   descriptor (size now comes before abi_major), cc_params, cc_cells_view,
 *   cc_host and the operation tables; each has a CC_*_SIZE_V2_0, the size of
 *   its first ABI-2 version. The host accepts a descriptor or table at least
 *   that large and fills what a shorter one lacks with NULL (members are
 *   only ever appended); a smaller one is refused.
 * - cc_params lost T_div, k_div (now parameters of the division plugins)
 *   and K_prime, F_CIL (of the cil plugins): a plugin declares every
 *   parameter it uses in its own schema.
 * - cc_cil_ops: flip_rate replaces the CC_CIL_FLIP_ONE flag.
 * - cc_host: appended warn, dt and exact_probability, so that a plugin's
 *   create reports its own cross-field warnings. */
#define CC_ABI_MAJOR 2

typedef enum cc_kind {
    CC_KIND_SPEED_LOAD = 0,
    CC_KIND_CIL = 1,
    CC_KIND_DIVISION = 2,
    CC_KIND_BOUNDARY = 3,
    CC_KIND_SUBSTRATE = 4,
    CC_KIND_COUNT = 5
} cc_kind;

typedef enum cc_param_type {
    CC_PARAM_REAL = 1, /* stored as double */
    CC_PARAM_INT = 2,  /* stored as long */
    CC_PARAM_BOOL = 3  /* stored as int, 0 or 1 */
} cc_param_type;

/* Parameter flags. */
#define CC_PARAM_OPTIONAL      0x1u /* no default: unset reals are NAN, ints CC_PARAM_UNSET_INT */
#define CC_PARAM_MIN_EXCLUSIVE 0x2u /* value must be > min rather than >= min */
#define CC_PARAM_MAX_EXCLUSIVE 0x4u /* value must be < max rather than <= max */

#define CC_PARAM_UNSET_INT (-2147483647L - 1L)

typedef struct cc_param_spec {
    const char *name;     /* the YAML key */
    cc_param_type type;   /* how the value is stored */
    size_t offset;        /* offsetof(config struct, field) */
    double default_value; /* used when the key is absent (unless OPTIONAL) */
    double min, max;      /* allowed range (inclusive unless flagged); +-HUGE_VAL for none */
    unsigned flags;       /* CC_PARAM_* */
    const char *unit;     /* e.g. "nN/um", "" when dimensionless */
    const char *help;     /* one sentence; says [choice] where models/MODEL.md does */
} cc_param_spec;

typedef struct cc_plugin_descriptor {
    size_t size;        /* sizeof(cc_plugin_descriptor) as the plugin was built */
    unsigned abi_major; /* CC_ABI_MAJOR as the plugin was built */
    cc_kind kind;
    const char *name;    /* unique within its kind: [a-z0-9_]+ */
    const char *summary; /* one line */
    const cc_param_spec *params;
    size_t n_params;
    size_t config_size; /* bytes of the config struct the schema fills */
    /* Make an instance from a filled config. `model` and `host` stay valid for
     * the instance's life, and every field of `model` is inside its
     * documented range (the host validated it), so a plugin need not check
     * or copy it: cc_instance_is_model makes `model` itself the instance.
     * Cross-field checks belong here: on failure return non-zero with a
     * message in err and leave *instance untouched. MAY be NULL when the
     * plugin keeps no state (the instance is then the config). */
    int (*create)(const void *config, const cc_params *model, const cc_host *host, void **instance,
                  cc_error *err);
    /* Free what create made. MAY be NULL. */
    void (*destroy)(void *instance);
    /* The kind's operation table (kinds.h), which starts with its own size. */
    const void *ops;
} cc_plugin_descriptor;

/* The size of the first ABI-2 descriptor: the smallest the host accepts. */
#define CC_PLUGIN_DESCRIPTOR_SIZE_V2_0 (offsetof(cc_plugin_descriptor, ops) + sizeof(const void *))

typedef const cc_plugin_descriptor *(*cc_plugin_entry_fn)(unsigned index);

/* A create for a plugin whose operations read only the model's parameters:
 * the instance is `model` itself (operations cast it back to
 * const cc_params *), and no destroy is needed. */
static inline int cc_instance_is_model(const void *config, const cc_params *model,
                                       const cc_host *host, void **instance, cc_error *err)
{
    (void)config;
    (void)host;
    (void)err;
    *instance = (void *)(uintptr_t)model;
    return 0;
}

#define CC_PLUGIN_ENTRY_SYMBOL "cc_plugin_entry"

/* CC_PLUGIN_EXPORT(&descriptor_a, &descriptor_b, ...) defines the entry
 * point. Built as a shared object it is the exported `cc_plugin_entry`; built
 * into the host's static table (CC_PLUGIN_STATIC_ENTRY defined to a unique
 * name) it is an ordinary hidden function of that name. */
#define CC_PLUGIN_CAT_(a, b) a##b
#define CC_PLUGIN_CAT(a, b)  CC_PLUGIN_CAT_(a, b)
#ifdef CC_PLUGIN_STATIC_ENTRY
#define CC_PLUGIN_ENTRY_DECL const cc_plugin_descriptor *CC_PLUGIN_STATIC_ENTRY(unsigned index)
#else
#define CC_PLUGIN_ENTRY_DECL                                                                       \
    __attribute__((visibility("default"))) const cc_plugin_descriptor *cc_plugin_entry(            \
        unsigned index)
#endif
#define CC_PLUGIN_EXPORT(...)                                                                      \
    CC_PLUGIN_ENTRY_DECL;                                                                          \
    CC_PLUGIN_ENTRY_DECL                                                                           \
    {                                                                                              \
        static const cc_plugin_descriptor *const cc_plugin_list_[] = {__VA_ARGS__};                \
        return index < sizeof cc_plugin_list_ / sizeof cc_plugin_list_[0] ? cc_plugin_list_[index] \
                                                                          : NULL;                  \
    }

#endif
