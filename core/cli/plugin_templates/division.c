/* SPDX-License-Identifier: GPL-3.0-or-later */
/* template_name: a division plugin for cellclutch: the rate at which each
 * cell divides (models/MODEL.md §6 stage 5; the host draws the events and places
 * the daughters). Replace this paragraph with what your rule models and cite
 * its source.
 *
 * As written: a cell whose midpoint tension is at least T_div divides at
 * `rate` per minute; others do not divide. Edit template_name_rate below.
 *
 *   build: cc -shared -fPIC $(pkg-config --cflags cellclutch) template_name.c -o template_name.so
 *   check: cellclutch plugin-check ./template_name.so
 *   use:   CELLCLUTCH_PLUGIN_PATH=$PWD cellclutch run \
 *              --set mechanisms.division.plugin=template_name
 *          or, in a model file:
 *              mechanisms: {division: {plugin: ./template_name.so}}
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
 * `mechanisms: {division: {plugin: template_name, rate: 0.5}}` (or
 * `--set mechanisms.division.rate=0.5`), checks them against the schema
 * below, fills in the defaults and hands this struct to create. */
typedef struct template_name_config {
    double rate;  /* 1/min */
    double T_div; /* nN; NAN (not given): 0.99 T_s, computed in create */
} template_name_config;

/* One entry per parameter: the schema is the single truth about it (YAML
 * validation, `cellclutch plugins`, plugins/README.md are made from it). */
static const cc_param_spec template_name_params[] = {
    {
        .name = "rate",
        .type = CC_PARAM_REAL,
        .offset = offsetof(template_name_config, rate),
        .default_value = 1.0,
        .min = 0.0,
        .max = 1e3,
        .flags = 0,
        .unit = "1/min",
        .help = "Division rate of a cell whose tension is at least T_div.",
    },
    {
        .name = "T_div",
        .type = CC_PARAM_REAL,
        .offset = offsetof(template_name_config, T_div),
        .min = 0.0,
        .max = HUGE_VAL,
        .flags = CC_PARAM_OPTIONAL, /* a default that depends on T_s: computed in create */
        .unit = "nN",
        .help = "Division threshold tension; default 0.99 T_s.",
    },
};

/* What the operation needs, copied at create time. */
typedef struct template_name_instance {
    double T_div; /* division threshold, nN (from the config) */
    double rate;  /* from the config */
} template_name_instance;

/* Called once per run sample, before the first step. Cross-field checks go
 * here: on failure return cc_error_set(err, ...) and leave *instance alone. */
static int template_name_create(const void *config, const cc_params *model, const cc_host *host,
                                void **instance, cc_error *err)
{
    const template_name_config *cfg = config;
    (void)host;
    double T_div = isnan(cfg->T_div) ? 0.99 * model->T_s : cfg->T_div;
    if (!isfinite(T_div)) return cc_error_set(err, "T_div must be finite (got %g)", T_div);
    template_name_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->T_div = T_div;
    self->rate = cfg->rate;
    *instance = self;
    return 0;
}

static void template_name_destroy(void *instance)
{
    free(instance);
}

/* rate[j] >= 0, 1/min, for every cell j < cells->n of the view (positions,
 * tensions, polarities, ...: see cellclutch/view.h). */
static void template_name_rate(void *instance, const cc_cells_view *cells, double *rate)
{
    const template_name_instance *self = instance;
    for (size_t j = 0; j < cells->n; ++j)
        rate[j] = cells->tension[j] >= self->T_div ? self->rate : 0.0;
}

static const cc_division_ops template_name_ops = {
    .size = sizeof(cc_division_ops),
    .rate = template_name_rate,
};

static const cc_plugin_descriptor template_name_descriptor = {
    .size = sizeof(cc_plugin_descriptor),
    .abi_major = CC_ABI_MAJOR,
    .kind = CC_KIND_DIVISION,
    .name = "template_name", /* [a-z0-9_]+, the name used in YAML */
    .summary = "Divide at `rate` once the tension reaches T_div",
    .params = template_name_params,
    .n_params = sizeof template_name_params / sizeof template_name_params[0],
    .config_size = sizeof(template_name_config),
    .create = template_name_create,
    .destroy = template_name_destroy,
    .ops = &template_name_ops,
};

/* The one exported symbol, cc_plugin_entry. */
CC_PLUGIN_EXPORT(&template_name_descriptor)
