/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gradient_fd: a gradient of the critical detachment force (models/MODEL.md §8; the
 * paper's Fig 6 alternative to a stiffness gradient). The force scale of
 * Eq 4 rises linearly along x, F_d,j = max(F_min, F_0 + slope x_j),
 * evaluated at each cell's midpoint at the start of each step and uniform
 * within the cell; the adhesion stiffness stays the model's k. */
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

typedef struct gradient_fd_config {
    double slope; /* nN/um */
    double F_min; /* nN */
    double F_0;   /* nN */
} gradient_fd_config;

static const cc_param_spec gradient_fd_params[] = {
    {
        .name = "slope",
        .type = CC_PARAM_REAL,
        .offset = offsetof(gradient_fd_config, slope),
        .default_value = 1.5e-3,
        .min = -HUGE_VAL,
        .max = HUGE_VAL,
        .flags = CC_PARAM_MIN_EXCLUSIVE | CC_PARAM_MAX_EXCLUSIVE,
        .unit = "nN/um",
        .help = "Gradient dF_d/dx of the detachment force, any finite value; the default "
                "1.5e-3 matches the paper's Fig 6 stiffness gradient.",
    },
    {
        .name = "F_min",
        .type = CC_PARAM_REAL,
        .offset = offsetof(gradient_fd_config, F_min),
        .default_value = 0.2,
        .min = 0,
        .max = HUGE_VAL,
        .flags = CC_PARAM_MIN_EXCLUSIVE | CC_PARAM_MAX_EXCLUSIVE,
        .unit = "nN",
        .help = "Floor of the detachment force, which keeps F_d > 0 far down the gradient.",
    },
    {
        .name = "F_0",
        .type = CC_PARAM_REAL,
        .offset = offsetof(gradient_fd_config, F_0),
        .default_value = 0.4,
        .min = 0,
        .max = HUGE_VAL,
        .flags = CC_PARAM_MIN_EXCLUSIVE | CC_PARAM_MAX_EXCLUSIVE,
        .unit = "nN",
        .help = "Detachment force at x = 0, where the cluster starts centred.",
    },
};

typedef struct gradient_fd_instance {
    double slope, F_min, F_0;
    double k; /* cell-substrate stiffness, nN/um */
} gradient_fd_instance;

static int gradient_fd_create(const void *config, const cc_params *model, const cc_host *host,
                              void **instance, cc_error *err)
{
    const gradient_fd_config *cfg = config;
    (void)host;
    if (!model) return cc_error_set(err, "no model parameters given");
    if (!(isfinite(model->k) && model->k > 0))
        return cc_error_set(err, "params.k must be finite and > 0 (got %g)", model->k);
    if (!isfinite(cfg->slope))
        return cc_error_set(err, "`slope` must be finite (got %g)", cfg->slope);
    if (!(isfinite(cfg->F_min) && cfg->F_min > 0))
        return cc_error_set(err, "`F_min` must be finite and > 0 (got %g)", cfg->F_min);
    if (!(isfinite(cfg->F_0) && cfg->F_0 > 0))
        return cc_error_set(err, "`F_0` must be finite and > 0 (got %g)", cfg->F_0);
    gradient_fd_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->slope = cfg->slope;
    self->F_min = cfg->F_min;
    self->F_0 = cfg->F_0;
    self->k = model->k;
    *instance = self;
    return 0;
}

static void gradient_fd_destroy(void *instance)
{
    free(instance);
}

/* F_d,j = max(F_min, F_0 + slope x_j), held finite (at most DBL_MAX) for any x. */
static void gradient_fd_evaluate(void *instance, size_t n, const double *x, double *k, double *F_d)
{
    const gradient_fd_instance *self = instance;
    for (size_t j = 0; j < n; ++j) {
        double v = self->F_0 + self->slope * x[j];
        F_d[j] = v > self->F_min ? fmin(v, DBL_MAX) : self->F_min;
        k[j] = self->k;
    }
}

static const cc_substrate_ops gradient_fd_ops = {
    .size = sizeof(cc_substrate_ops),
    .flags = 0,
    .evaluate = gradient_fd_evaluate,
};

static const cc_plugin_descriptor gradient_fd_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SUBSTRATE,
    .name = "gradient_fd",
    .summary = "Detachment-force gradient F_d = max(F_min, F_0 + slope x); k uniform",
    .params = gradient_fd_params,
    .n_params = sizeof gradient_fd_params / sizeof gradient_fd_params[0],
    .config_size = sizeof(gradient_fd_config),
    .create = gradient_fd_create,
    .destroy = gradient_fd_destroy,
    .ops = &gradient_fd_ops,
};

CC_PLUGIN_EXPORT(&gradient_fd_descriptor)
