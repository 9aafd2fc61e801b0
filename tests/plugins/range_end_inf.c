/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Broken on purpose (plugin-check must catch it): fine at its default, but
 * k = 1/softness is infinite at the lower end of the range its schema
 * allows. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

typedef struct range_end_inf_config {
    double softness;
} range_end_inf_config;

static const cc_param_spec range_end_inf_params[] = {
    {.name = "softness",
     .type = CC_PARAM_REAL,
     .offset = offsetof(range_end_inf_config, softness),
     .default_value = 1,
     .min = 0,
     .max = 10,
     .unit = "um/nN",
     .help = "Inverse stiffness; the bug: 0 is allowed."},
};

static void range_end_inf_evaluate(void *instance, size_t n, const double *x, double *k,
                                   double *F_d)
{
    const range_end_inf_config *cfg = instance;
    (void)x;
    for (size_t j = 0; j < n; ++j) {
        k[j] = 1.0 / cfg->softness;
        F_d[j] = 0.75;
    }
}

static const cc_substrate_ops range_end_inf_ops = {.size = sizeof(cc_substrate_ops),
                                                   .flags = CC_SUBSTRATE_UNIFORM,
                                                   .evaluate = range_end_inf_evaluate};

static const cc_plugin_descriptor range_end_inf_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SUBSTRATE,
    .name = "range_end_inf",
    .summary = "Infinite stiffness at an allowed parameter value",
    .params = range_end_inf_params,
    .n_params = 1,
    .config_size = sizeof(range_end_inf_config),
    .ops = &range_end_inf_ops,
};

CC_PLUGIN_EXPORT(&range_end_inf_descriptor)
