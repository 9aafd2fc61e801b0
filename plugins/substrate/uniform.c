/* SPDX-License-Identifier: GPL-3.0-or-later */
/* uniform: a homogeneous substrate (models/MODEL.md §8), the default. Every cell has
 * the adhesion stiffness k and the detachment force F_d of the model
 * parameters (Eq 4), wherever it is; the plugin flags itself
 * CC_SUBSTRATE_UNIFORM so that the host evaluates it once. */
#include "cellclutch/cellclutch.h"

static void uniform_evaluate(void *instance, size_t n, const double *x, double *k, double *F_d)
{
    const cc_params *model = instance;
    (void)x;
    for (size_t j = 0; j < n; ++j) {
        k[j] = model->k;
        F_d[j] = model->F_d;
    }
}

static const cc_substrate_ops uniform_ops = {
    .size = sizeof(cc_substrate_ops),
    .flags = CC_SUBSTRATE_UNIFORM,
    .evaluate = uniform_evaluate,
};

static const cc_plugin_descriptor uniform_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SUBSTRATE,
    .name = "uniform",
    .summary = "Homogeneous substrate: k and F_d from the model parameters everywhere",
    .params = NULL,
    .n_params = 0,
    .config_size = 0,
    .create = cc_instance_is_model,
    .destroy = NULL,
    .ops = &uniform_ops,
};

CC_PLUGIN_EXPORT(&uniform_descriptor)
