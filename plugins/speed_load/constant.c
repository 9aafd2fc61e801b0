/* SPDX-License-Identifier: GPL-3.0-or-later */
/* constant: a load-independent contraction speed, f(T) = v_f for every
 * tension. It is the T_s -> infinity limit of Eq 2 (Deng et al. 2021), the
 * behaviour of the older clutch models without a stall tension, and serves
 * to ablate the speed-load coupling. v_f comes from the model parameters. */
#include "cellclutch/cellclutch.h"

/* Eq 2 with T_s -> infinity: f(T) = v_f. */
static void constant_speed(void *instance, size_t n, const double *tension, double *speed)
{
    const cc_params *model = instance;
    (void)tension;
    for (size_t j = 0; j < n; ++j)
        speed[j] = model->v_f;
}

static const cc_speed_load_ops constant_ops = {
    .size = sizeof(cc_speed_load_ops),
    .speed = constant_speed,
};

static const cc_plugin_descriptor constant_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SPEED_LOAD,
    .name = "constant",
    .summary = "Load-independent speed f = v_f (the T_s -> infinity limit of Eq 2)",
    .params = NULL,
    .n_params = 0,
    .config_size = 0,
    .create = cc_instance_is_model,
    .destroy = NULL,
    .ops = &constant_ops,
};

CC_PLUGIN_EXPORT(&constant_descriptor)
