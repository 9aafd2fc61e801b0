/* SPDX-License-Identifier: GPL-3.0-or-later */
/* template_name: a substrate plugin for cellclutch: the adhesion stiffness k
 * and detachment force F_d each cell feels, from its midpoint (models/MODEL.md §8).
 * Replace this paragraph with what your substrate models and cite its
 * source.
 *
 * As written: the model's k and F_d scaled by `factor` everywhere (a
 * uniform substrate). For a substrate that varies along x, compute k and F_d
 * from x[j] and drop CC_SUBSTRATE_UNIFORM from the flags. Edit
 * template_name_evaluate below. For a substrate that the adhesions deform,
 * give also the two layer operations of kinds.h (layer_stiffness,
 * layer_displacement; plugins/substrate/elastic_layer.c is one): the host
 * then solves for its displacement in every equilibrium.
 *
 *   build: cc -shared -fPIC $(pkg-config --cflags cellclutch) template_name.c -o template_name.so
 *   check: cellclutch plugin-check ./template_name.so
 *   use:   CELLCLUTCH_PLUGIN_PATH=$PWD cellclutch run \
 *              --set mechanisms.substrate.plugin=template_name
 *          or, in a model file:
 *              mechanisms: {substrate: {plugin: ./template_name.so}}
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
 * `mechanisms: {substrate: {plugin: template_name, factor: 2}}` (or
 * `--set mechanisms.substrate.factor=2`), checks them against the schema
 * below, fills in the defaults and hands this struct to create. */
typedef struct template_name_config {
    double factor; /* dimensionless */
} template_name_config;

/* One entry per parameter: the schema is the single truth about it (YAML
 * validation, `cellclutch plugins`, plugins/README.md are made from it). */
static const cc_param_spec template_name_params[] = {
    {
        .name = "factor",
        .type = CC_PARAM_REAL,
        .offset = offsetof(template_name_config, factor),
        .default_value = 1.0,
        .min = 1e-3,
        .max = 1e3,
        .flags = 0,
        .unit = "",
        .help = "Factor on the model's adhesion stiffness k and detachment force F_d.",
    },
};

/* What the operation needs, copied at create time. */
typedef struct template_name_instance {
    double k;   /* adhesion stiffness, nN/um */
    double F_d; /* detachment force, nN */
} template_name_instance;

/* Called once per run sample, before the first step. Cross-field checks go
 * here: on failure return cc_error_set(err, ...) and leave *instance alone. */
static int template_name_create(const void *config, const cc_params *model, const cc_host *host,
                                void **instance, cc_error *err)
{
    const template_name_config *cfg = config;
    (void)host;
    if (!(isfinite(model->k) && model->k > 0))
        return cc_error_set(err, "params.k must be finite and > 0 (got %g)", model->k);
    if (!(isfinite(model->F_d) && model->F_d > 0))
        return cc_error_set(err, "params.F_d must be finite and > 0 (got %g)", model->F_d);
    template_name_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->k = cfg->factor * model->k;
    self->F_d = cfg->factor * model->F_d;
    *instance = self;
    return 0;
}

static void template_name_destroy(void *instance)
{
    free(instance);
}

/* k[j] > 0 (nN/um) and F_d[j] > 0 (nN) at the midpoints x[j], j < n; called
 * at the start of every step (once only, with CC_SUBSTRATE_UNIFORM). */
static void template_name_evaluate(void *instance, size_t n, const double *x, double *k,
                                   double *F_d)
{
    const template_name_instance *self = instance;
    (void)x;
    for (size_t j = 0; j < n; ++j) {
        k[j] = self->k;
        F_d[j] = self->F_d;
    }
}

static const cc_substrate_ops template_name_ops = {
    .size = sizeof(cc_substrate_ops),
    .flags = CC_SUBSTRATE_UNIFORM, /* 0 when k or F_d depend on x */
    .evaluate = template_name_evaluate,
};

static const cc_plugin_descriptor template_name_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SUBSTRATE,
    .name = "template_name", /* [a-z0-9_]+, the name used in YAML */
    .summary = "Uniform substrate: the model's k and F_d times `factor`",
    .params = template_name_params,
    .n_params = sizeof template_name_params / sizeof template_name_params[0],
    .config_size = sizeof(template_name_config),
    .create = template_name_create,
    .destroy = template_name_destroy,
    .ops = &template_name_ops,
};

/* The one exported symbol, cc_plugin_entry. */
CC_PLUGIN_EXPORT(&template_name_descriptor)
