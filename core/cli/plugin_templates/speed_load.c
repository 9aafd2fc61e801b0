/* SPDX-License-Identifier: GPL-3.0-or-later */
/* template_name: a speed_load plugin for cellclutch: the contraction speed
 * of a cell's half-length from its midpoint tension, f(T) (models/MODEL.md Eq 1-2).
 * Replace this paragraph with what your law models and cite its source.
 *
 * As written it is the paper's linear law (Eq 2) scaled by `scale`:
 * f(T) = scale v_f for T <= 0, scale v_f (1 - T/T_s) for 0 < T < T_s, 0 for
 * T >= T_s. Edit template_name_speed below.
 *
 *   build: cc -shared -fPIC $(pkg-config --cflags cellclutch) template_name.c -o template_name.so
 *   check: cellclutch plugin-check ./template_name.so
 *   use:   CELLCLUTCH_PLUGIN_PATH=$PWD cellclutch run \
 *              --set mechanisms.speed_load.plugin=template_name
 *          or, in a model file:
 *              mechanisms: {speed_load: {plugin: ./template_name.so}}
 *
 * The rules (cellclutch/plugin.h, kinds.h): no mutable static variables (two
 * instances and parallel samples share this code); no printf, exit or abort
 * (report failures from create through cc_error_set); the operation works on
 * a whole array, does not allocate, and writes a finite value for each of
 * the n elements it is asked for. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

/* The plugin's own parameters: the host reads them from the YAML block
 * `mechanisms: {speed_load: {plugin: template_name, scale: 0.8}}` (or
 * `--set mechanisms.speed_load.scale=0.8`), checks them against the schema
 * below, fills in the defaults and hands this struct to create. */
typedef struct template_name_config {
    double scale; /* dimensionless */
} template_name_config;

/* One entry per parameter: the schema is the single truth about it (YAML
 * validation, `cellclutch plugins`, plugins/README.md are made from it). */
static const cc_param_spec template_name_params[] = {
    {
        .name = "scale",
        .type = CC_PARAM_REAL,
        .offset = offsetof(template_name_config, scale),
        .default_value = 1.0,
        .min = 0.0,
        .max = 1.0,
        .flags = CC_PARAM_MIN_EXCLUSIVE, /* 0 < scale <= 1 */
        .unit = "",
        .help = "Factor on the free contraction speed v_f.",
    },
};

/* What the operation needs, copied at create time. */
typedef struct template_name_instance {
    double v_f;   /* free contraction speed, um/min (model parameter) */
    double T_s;   /* stall tension, nN (model parameter) */
    double scale; /* from the config */
} template_name_instance;

/* Called once per run sample, before the first step. Cross-field checks go
 * here: on failure return cc_error_set(err, ...) and leave *instance alone. */
static int template_name_create(const void *config, const cc_params *model, const cc_host *host,
                                void **instance, cc_error *err)
{
    const template_name_config *cfg = config;
    (void)host;
    if (!(isfinite(model->T_s) && model->T_s > 0))
        return cc_error_set(err, "params.T_s must be finite and > 0 (got %g)", model->T_s);
    template_name_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->v_f = model->v_f;
    self->T_s = model->T_s;
    self->scale = cfg->scale;
    *instance = self;
    return 0;
}

static void template_name_destroy(void *instance)
{
    free(instance);
}

/* speed[j] = f(tension[j]) >= 0, um/min, for j < n (once per step, over all
 * contracting cells). Keep it finite for any input, even +-1e300. */
static void template_name_speed(void *instance, size_t n, const double *tension, double *speed)
{
    const template_name_instance *self = instance;
    for (size_t j = 0; j < n; ++j) {
        double T = tension[j];
        double f;
        if (T <= 0)
            f = 1.0;
        else if (T < self->T_s)
            f = 1.0 - T / self->T_s;
        else
            f = 0.0;
        speed[j] = self->scale * self->v_f * f;
    }
}

static const cc_speed_load_ops template_name_ops = {
    .size = sizeof(cc_speed_load_ops),
    .speed = template_name_speed,
};

static const cc_plugin_descriptor template_name_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SPEED_LOAD,
    .name = "template_name", /* [a-z0-9_]+, the name used in YAML */
    .summary = "Linear speed-load law (Eq 2) scaled by `scale`",
    .params = template_name_params,
    .n_params = sizeof template_name_params / sizeof template_name_params[0],
    .config_size = sizeof(template_name_config),
    .create = template_name_create,
    .destroy = template_name_destroy,
    .ops = &template_name_ops,
};

/* The one exported symbol, cc_plugin_entry. */
CC_PLUGIN_EXPORT(&template_name_descriptor)
