/* SPDX-License-Identifier: GPL-3.0-or-later */
/* template_name: a cil plugin for cellclutch: contact inhibition of
 * locomotion, the head factor g(F_h) that stops a pushed front (models/MODEL.md
 * Eq 6) and the relocation rate that repolarises a cell in a head-on
 * collision (Eq 7). Replace this paragraph with what your rule models and
 * cite its source.
 *
 * As written: g = 1 for F_h >= 0, falling linearly to `g_min` at
 * F_h = -F_hs and below; relocation rate K' c / (c + F_CIL) for a spring
 * compressed by c. Edit template_name_head_factor and
 * template_name_relocation_rate below (set either to NULL in the ops table
 * to switch that part off: no head stop, or no relocation).
 *
 *   build: cc -shared -fPIC $(pkg-config --cflags cellclutch) template_name.c -o template_name.so
 *   check: cellclutch plugin-check ./template_name.so
 *   use:   CELLCLUTCH_PLUGIN_PATH=$PWD cellclutch run \
 *              --set mechanisms.cil.plugin=template_name
 *          or, in a model file:
 *              mechanisms: {cil: {plugin: ./template_name.so}}
 *
 * The rules (cellclutch/plugin.h, kinds.h): no mutable static variables (two
 * instances and parallel samples share this code); no printf, exit or abort
 * (report failures from create through cc_error_set); operations work on
 * whole arrays, do not allocate, and write a finite value for each of the n
 * elements they are asked for. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

/* The plugin's own parameters: the host reads them from the YAML block
 * `mechanisms: {cil: {plugin: template_name, g_min: 0.1}}` (or
 * `--set mechanisms.cil.g_min=0.1`), checks them against the schema below,
 * fills in the defaults and hands this struct to create. */
typedef struct template_name_config {
    double g_min;   /* dimensionless */
    double K_prime; /* relocation prefactor, 1/min */
    double F_CIL;   /* relocation force scale, nN */
} template_name_config;

/* One entry per parameter: the schema is the single truth about it (YAML
 * validation, `cellclutch plugins`, plugins/README.md are made from it). */
static const cc_param_spec template_name_params[] = {
    {
        .name = "g_min",
        .type = CC_PARAM_REAL,
        .offset = offsetof(template_name_config, g_min),
        .default_value = 0.0,
        .min = 0.0,
        .max = 1.0,
        .flags = 0,
        .unit = "",
        .help = "Head factor of a front pushed back by F_hs or more (0: it stops, as in Eq 6).",
    },
    {
        .name = "K_prime",
        .type = CC_PARAM_REAL,
        .offset = offsetof(template_name_config, K_prime),
        .default_value = 1.0,
        .min = 0.0,
        .max = HUGE_VAL,
        .unit = "1/min",
        .help = "Relocation prefactor K' (the rate at a large compression).",
    },
    {
        .name = "F_CIL",
        .type = CC_PARAM_REAL,
        .offset = offsetof(template_name_config, F_CIL),
        .default_value = 1.5,
        .min = 0.0,
        .max = HUGE_VAL,
        .flags = CC_PARAM_MIN_EXCLUSIVE,
        .unit = "nN",
        .help = "Compression at which the relocation rate is K'/2.",
    },
};

/* What the operations need, copied at create time. */
typedef struct template_name_instance {
    double F_hs;    /* head-stopping force, nN (model parameter) */
    double K_prime; /* relocation prefactor, 1/min (from the config) */
    double F_CIL;   /* relocation force scale, nN (from the config) */
    double g_min;   /* from the config */
} template_name_instance;

/* Called once per run sample, before the first step (and once when the
 * model's warnings are collected). Cross-field checks go here: on failure
 * return cc_error_set(err, ...) and leave *instance alone. A valid but
 * unsound setting is a warning: host->warn(host->context, "KEY", text)
 * when CC_HOST_HAS(host, exact_probability) and host->warn is not NULL. */
static int template_name_create(const void *config, const cc_params *model, const cc_host *host,
                                void **instance, cc_error *err)
{
    const template_name_config *cfg = config;
    (void)host;
    if (!(isfinite(model->F_hs) && model->F_hs > 0))
        return cc_error_set(err, "params.F_hs must be finite and > 0 (got %g)", model->F_hs);
    template_name_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->F_hs = model->F_hs;
    self->K_prime = cfg->K_prime;
    self->F_CIL = cfg->F_CIL;
    self->g_min = cfg->g_min;
    *instance = self;
    return 0;
}

static void template_name_destroy(void *instance)
{
    free(instance);
}

/* g[j] in [0, 1] for the head force head_force[j] (nN, < 0 pushes the front
 * back), j < n. */
static void template_name_head_factor(void *instance, size_t n, const double *head_force, double *g)
{
    const template_name_instance *self = instance;
    for (size_t j = 0; j < n; ++j) {
        double F = head_force[j];
        if (F >= 0)
            g[j] = 1.0;
        else if (F > -self->F_hs)
            g[j] = 1.0 + (1.0 - self->g_min) * F / self->F_hs;
        else
            g[j] = self->g_min;
    }
}

/* rate[q] >= 0, 1/min, for the head-to-head pair q whose spring is
 * compressed by compression[q] > 0 nN. */
static void template_name_relocation_rate(void *instance, size_t n_pairs, const double *compression,
                                          double *rate)
{
    const template_name_instance *self = instance;
    for (size_t q = 0; q < n_pairs; ++q)
        rate[q] = self->K_prime * compression[q] / (compression[q] + self->F_CIL);
}

static const cc_cil_ops template_name_ops = {
    .size = sizeof(cc_cil_ops),
    .head_factor = template_name_head_factor,
    .relocation_rate = template_name_relocation_rate,
};

static const cc_plugin_descriptor template_name_descriptor = {
    .size = sizeof(cc_plugin_descriptor),
    .abi_major = CC_ABI_MAJOR,
    .kind = CC_KIND_CIL,
    .name = "template_name", /* [a-z0-9_]+, the name used in YAML */
    .summary = "Head stop down to `g_min`; relocation rate saturating in the compression",
    .params = template_name_params,
    .n_params = sizeof template_name_params / sizeof template_name_params[0],
    .config_size = sizeof(template_name_config),
    .create = template_name_create,
    .destroy = template_name_destroy,
    .ops = &template_name_ops,
};

/* The one exported symbol, cc_plugin_entry. */
CC_PLUGIN_EXPORT(&template_name_descriptor)
