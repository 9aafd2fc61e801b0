/* SPDX-License-Identifier: GPL-3.0-or-later */
/* linear_clutch: the paper's speed-load law (Deng et al. 2021, Eq 2). A cell
 * contracts its half-length at the free speed v_f while its midpoint tension
 * is not tensile, linearly slower as the tension rises, and stalls at the
 * stall tension T_s. Both constants come from the model parameters, which are
 * the instance, so the plugin has no options of its own. */
#include "cellclutch/cellclutch.h"

/* Eq 2 for every cell. */
static void linear_clutch_speed(void *instance, size_t n, const double *tension, double *speed)
{
    const cc_params *model = instance;
    for (size_t j = 0; j < n; ++j)
        speed[j] = cc_law_speed_load(tension[j], model->v_f, model->T_s);
}

static const cc_speed_load_ops linear_clutch_ops = {
    .size = sizeof(cc_speed_load_ops),
    .speed = linear_clutch_speed,
};

static const cc_plugin_descriptor linear_clutch_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SPEED_LOAD,
    .name = "linear_clutch",
    .summary = "Eq 2: speed v_f for T <= 0, falling linearly to 0 at the stall tension T_s",
    .params = NULL,
    .n_params = 0,
    .config_size = 0,
    .create = cc_instance_is_model,
    .destroy = NULL,
    .ops = &linear_clutch_ops,
};

CC_PLUGIN_EXPORT(&linear_clutch_descriptor)
