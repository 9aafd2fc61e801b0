/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gradient_k: a stiffness gradient for durotaxis (models/MODEL.md §8; the paper's
 * Fig 6). The cell-substrate adhesion stiffness rises linearly along x,
 * k_j = max(k_min, k_0 + slope x_j), evaluated at each cell's midpoint at the
 * start of each step and uniform within the cell; the detachment force stays
 * the model's F_d and the inter-cellular springs keep k_cc. */
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

typedef struct gradient_k_config {
    double slope; /* nN/um^2 */
    double k_min; /* nN/um */
    double k_0;   /* nN/um */
} gradient_k_config;

static const cc_param_spec gradient_k_params[] = {
    {
        .name = "slope",
        .type = CC_PARAM_REAL,
        .offset = offsetof(gradient_k_config, slope),
        .default_value = 1.5e-3,
        .min = -HUGE_VAL,
        .max = HUGE_VAL,
        .flags = CC_PARAM_MIN_EXCLUSIVE | CC_PARAM_MAX_EXCLUSIVE,
        .unit = "nN/um^2",
        .help = "Gradient dk/dx of the adhesion stiffness, any finite value; the default "
                "1.5e-3 is the paper's Fig 6.",
    },
    {
        .name = "k_min",
        .type = CC_PARAM_REAL,
        .offset = offsetof(gradient_k_config, k_min),
        .default_value = 0.2,
        .min = 0,
        .max = HUGE_VAL,
        .flags = CC_PARAM_MIN_EXCLUSIVE | CC_PARAM_MAX_EXCLUSIVE,
        .unit = "nN/um",
        .help = "Floor of the adhesion stiffness, which keeps k > 0 far down the gradient "
                "(paper Fig 6: 0.2).",
    },
    {
        .name = "k_0",
        .type = CC_PARAM_REAL,
        .offset = offsetof(gradient_k_config, k_0),
        .default_value = 0.4,
        .min = 0,
        .max = HUGE_VAL,
        .flags = CC_PARAM_MIN_EXCLUSIVE | CC_PARAM_MAX_EXCLUSIVE,
        .unit = "nN/um",
        .help = "Adhesion stiffness at x = 0, where the cluster starts centred (paper Fig 6: "
                "0.4).",
    },
};

typedef struct gradient_k_instance {
    double slope, k_min, k_0;
    double F_d; /* detachment force, nN */
} gradient_k_instance;

static int gradient_k_create(const void *config, const cc_params *model, const cc_host *host,
                             void **instance, cc_error *err)
{
    const gradient_k_config *cfg = config;
    (void)host;
    if (!model) return cc_error_set(err, "no model parameters given");
    if (!(isfinite(model->F_d) && model->F_d > 0))
        return cc_error_set(err, "params.F_d must be finite and > 0 (got %g)", model->F_d);
    if (!isfinite(cfg->slope))
        return cc_error_set(err, "`slope` must be finite (got %g)", cfg->slope);
    if (!(isfinite(cfg->k_min) && cfg->k_min > 0))
        return cc_error_set(err, "`k_min` must be finite and > 0 (got %g)", cfg->k_min);
    if (!(isfinite(cfg->k_0) && cfg->k_0 > 0))
        return cc_error_set(err, "`k_0` must be finite and > 0 (got %g)", cfg->k_0);
    gradient_k_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->slope = cfg->slope;
    self->k_min = cfg->k_min;
    self->k_0 = cfg->k_0;
    self->F_d = model->F_d;
    *instance = self;
    return 0;
}

static void gradient_k_destroy(void *instance)
{
    free(instance);
}

/* k_j = max(k_min, k_0 + slope x_j), held finite (at most DBL_MAX) for any x. */
static void gradient_k_evaluate(void *instance, size_t n, const double *x, double *k, double *F_d)
{
    const gradient_k_instance *self = instance;
    for (size_t j = 0; j < n; ++j) {
        double v = self->k_0 + self->slope * x[j];
        k[j] = v > self->k_min ? fmin(v, DBL_MAX) : self->k_min;
        F_d[j] = self->F_d;
    }
}

static const cc_substrate_ops gradient_k_ops = {
    .size = sizeof(cc_substrate_ops),
    .flags = 0,
    .evaluate = gradient_k_evaluate,
};

static const cc_plugin_descriptor gradient_k_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SUBSTRATE,
    .name = "gradient_k",
    .summary = "Stiffness gradient k = max(k_min, k_0 + slope x); F_d uniform",
    .params = gradient_k_params,
    .n_params = sizeof gradient_k_params / sizeof gradient_k_params[0],
    .config_size = sizeof(gradient_k_config),
    .create = gradient_k_create,
    .destroy = gradient_k_destroy,
    .ops = &gradient_k_ops,
};

CC_PLUGIN_EXPORT(&gradient_k_descriptor)
