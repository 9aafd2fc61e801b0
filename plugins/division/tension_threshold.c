/* tension_threshold: the paper's division rule (Deng et al. 2021). A cell
 * whose midpoint tension has reached the threshold T_div divides at the rate
 * k_div; below it, never. The host draws the events with the run's
 * probability form (the paper's dt k_div) and places the daughters
 * (MODEL.md §6 stage 5). T_div and k_div come from the model parameters. */
#include "cellclutch/cellclutch.h"

/* rate_j = k_div if T_j >= T_div, else 0. */
static void tension_threshold_rate(void *instance, const cc_cells_view *cells, double *rate)
{
    const cc_params *model = instance;
    for (size_t j = 0; j < cells->n; ++j)
        rate[j] = cells->tension[j] >= model->T_div ? model->k_div : 0.0;
}

static const cc_division_ops tension_threshold_ops = {
    .size = sizeof(cc_division_ops),
    .rate = tension_threshold_rate,
};

static const cc_plugin_descriptor tension_threshold_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_DIVISION,
    .name = "tension_threshold",
    .summary = "A cell divides at rate k_div once its tension T >= T_div",
    .params = NULL,
    .n_params = 0,
    .config_size = 0,
    .create = cc_instance_is_model,
    .destroy = NULL,
    .ops = &tension_threshold_ops,
};

CC_PLUGIN_EXPORT(&tension_threshold_descriptor)
