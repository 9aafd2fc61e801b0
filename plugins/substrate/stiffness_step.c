/* SPDX-License-Identifier: GPL-3.0-or-later */
/* stiffness_step: a substrate whose adhesion stiffness jumps at x_step, soft
 * on the left and stiff on the right by default (models/MODEL.md §8, the sharp-edge
 * counterpart of gradient_k): k_j = k_left for x_j < x_step, k_right
 * otherwise, read at each cell's midpoint at the start of each step and
 * uniform within the cell; the detachment force stays the model's F_d. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

typedef struct stiffness_step_config {
    double x_step;  /* um */
    double k_left;  /* nN/um */
    double k_right; /* nN/um */
} stiffness_step_config;

static const cc_param_spec stiffness_step_params[] = {
    {
        .name = "x_step",
        .type = CC_PARAM_REAL,
        .offset = offsetof(stiffness_step_config, x_step),
        .default_value = 0.0,
        .min = -1e6,
        .max = 1e6,
        .flags = 0,
        .unit = "um",
        .help = "Position of the step; a cell whose midpoint is at x_step or beyond feels "
                "k_right (the cluster starts centred on x = 0).",
    },
    {
        .name = "k_left",
        .type = CC_PARAM_REAL,
        .offset = offsetof(stiffness_step_config, k_left),
        .default_value = 0.5,
        .min = 0.0,
        .max = 1e3,
        .flags = CC_PARAM_MIN_EXCLUSIVE,
        .unit = "nN/um",
        .help = "Adhesion stiffness left of the step (x < x_step).",
    },
    {
        .name = "k_right",
        .type = CC_PARAM_REAL,
        .offset = offsetof(stiffness_step_config, k_right),
        .default_value = 2.0,
        .min = 0.0,
        .max = 1e3,
        .flags = CC_PARAM_MIN_EXCLUSIVE,
        .unit = "nN/um",
        .help = "Adhesion stiffness at and right of the step (x >= x_step).",
    },
};

typedef struct stiffness_step_instance {
    double x_step, k_left, k_right;
    double F_d; /* detachment force, nN */
} stiffness_step_instance;

static int stiffness_step_create(const void *config, const cc_params *model, const cc_host *host,
                                 void **instance, cc_error *err)
{
    const stiffness_step_config *cfg = config;
    (void)host;
    if (!model) return cc_error_set(err, "no model parameters given");
    if (!(isfinite(model->F_d) && model->F_d > 0))
        return cc_error_set(err, "params.F_d must be finite and > 0 (got %g)", model->F_d);
    if (!isfinite(cfg->x_step))
        return cc_error_set(err, "`x_step` must be finite (got %g)", cfg->x_step);
    if (!(isfinite(cfg->k_left) && cfg->k_left > 0))
        return cc_error_set(err, "`k_left` must be finite and > 0 (got %g)", cfg->k_left);
    if (!(isfinite(cfg->k_right) && cfg->k_right > 0))
        return cc_error_set(err, "`k_right` must be finite and > 0 (got %g)", cfg->k_right);
    stiffness_step_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->x_step = cfg->x_step;
    self->k_left = cfg->k_left;
    self->k_right = cfg->k_right;
    self->F_d = model->F_d;
    *instance = self;
    return 0;
}

static void stiffness_step_destroy(void *instance)
{
    free(instance);
}

static void stiffness_step_evaluate(void *instance, size_t n, const double *x, double *k,
                                    double *F_d)
{
    const stiffness_step_instance *self = instance;
    for (size_t j = 0; j < n; ++j) {
        k[j] = x[j] < self->x_step ? self->k_left : self->k_right;
        F_d[j] = self->F_d;
    }
}

static const cc_substrate_ops stiffness_step_ops = {
    .size = sizeof(cc_substrate_ops),
    .flags = 0,
    .evaluate = stiffness_step_evaluate,
};

static const cc_plugin_descriptor stiffness_step_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SUBSTRATE,
    .name = "stiffness_step",
    .summary = "Stiffness step: k = k_left for x < x_step, k_right beyond; F_d uniform",
    .params = stiffness_step_params,
    .n_params = sizeof stiffness_step_params / sizeof stiffness_step_params[0],
    .config_size = sizeof(stiffness_step_config),
    .create = stiffness_step_create,
    .destroy = stiffness_step_destroy,
    .ops = &stiffness_step_ops,
};

CC_PLUGIN_EXPORT(&stiffness_step_descriptor)
