/* SPDX-License-Identifier: GPL-3.0-or-later */
/* hill: a nonlinear force-velocity law of Hill's type for the contraction of
 * the half-length (A. V. Hill, Proc R Soc B 126:136, 1938, in the normalised
 * form of muscle mechanics): f(T) = v_f (1 - T/T_s) / (1 + c T/T_s) for
 * 0 < T < T_s, v_f for T <= 0 and 0 at and beyond the stall tension T_s.
 * The curvature c = F0/a (Hill's constants) bends the paper's linear law
 * (Eq 2, c = 0) towards a speed that falls fast at low load, as in muscle
 * (a/F0 ~ 0.25, c ~ 4). v_f and T_s come from the model parameters. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

typedef struct hill_config {
    double c; /* dimensionless curvature */
} hill_config;

static const cc_param_spec hill_params[] = {
    {
        .name = "c",
        .type = CC_PARAM_REAL,
        .offset = offsetof(hill_config, c),
        .default_value = 4.0,
        .min = 0.0,
        .max = 1e3,
        .flags = 0,
        .unit = "",
        .help = "Curvature c = F0/a of the Hill law: 0 is the paper's linear Eq 2, about 4 is "
                "muscle-like (a/F0 = 0.25); larger values slow the cell sooner under load.",
    },
};

typedef struct hill_instance {
    double v_f; /* free contraction speed, um/min */
    double T_s; /* stall tension, nN */
    double c;
} hill_instance;

static int hill_create(const void *config, const cc_params *model, const cc_host *host,
                       void **instance, cc_error *err)
{
    const hill_config *cfg = config;
    (void)host;
    if (!model) return cc_error_set(err, "no model parameters given");
    if (!(isfinite(model->v_f) && model->v_f >= 0))
        return cc_error_set(err, "params.v_f must be finite and >= 0 (got %g)", model->v_f);
    if (!(isfinite(model->T_s) && model->T_s > 0))
        return cc_error_set(err, "params.T_s must be finite and > 0 (got %g)", model->T_s);
    if (!(isfinite(cfg->c) && cfg->c >= 0))
        return cc_error_set(err, "`c` must be finite and >= 0 (got %g)", cfg->c);
    hill_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->v_f = model->v_f;
    self->T_s = model->T_s;
    self->c = cfg->c;
    *instance = self;
    return 0;
}

static void hill_destroy(void *instance)
{
    free(instance);
}

/* With u = T/T_s in (0, 1) and c >= 0 the fraction lies in (0, 1), so the
 * speed stays in [0, v_f]; a NaN tension falls through to 0. */
static void hill_speed(void *instance, size_t n, const double *tension, double *speed)
{
    const hill_instance *self = instance;
    for (size_t j = 0; j < n; ++j) {
        double T = tension[j];
        if (T <= 0) {
            speed[j] = self->v_f;
        } else if (T < self->T_s) {
            double u = T / self->T_s;
            speed[j] = self->v_f * (1.0 - u) / (1.0 + self->c * u);
        } else {
            speed[j] = 0.0;
        }
    }
}

static const cc_speed_load_ops hill_ops = {
    .size = sizeof(cc_speed_load_ops),
    .speed = hill_speed,
};

static const cc_plugin_descriptor hill_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SPEED_LOAD,
    .name = "hill",
    .summary = "Hill-type law v_f (1 - T/T_s) / (1 + c T/T_s), stalling at T_s (c = 0 is Eq 2)",
    .params = hill_params,
    .n_params = sizeof hill_params / sizeof hill_params[0],
    .config_size = sizeof(hill_config),
    .create = hill_create,
    .destroy = hill_destroy,
    .ops = &hill_ops,
};

CC_PLUGIN_EXPORT(&hill_descriptor)
