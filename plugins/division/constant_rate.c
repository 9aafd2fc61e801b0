/* constant_rate: every cell divides at the same rate k_div, whatever its
 * tension. A control for the paper's tension-triggered division: it keeps the
 * mean growth rate but removes the coupling of division to mechanics. k_div
 * comes from the model parameters (T_div is ignored). */
#include "cellclutch/cellclutch.h"

/* rate_j = k_div for every cell. */
static void constant_rate_rate(void *instance, const cc_cells_view *cells, double *rate)
{
    const cc_params *model = instance;
    for (size_t j = 0; j < cells->n; ++j)
        rate[j] = model->k_div;
}

static const cc_division_ops constant_rate_ops = {
    .size = sizeof(cc_division_ops),
    .rate = constant_rate_rate,
};

static const cc_plugin_descriptor constant_rate_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_DIVISION,
    .name = "constant_rate",
    .summary = "Every cell divides at rate k_div, independent of tension (control)",
    .params = NULL,
    .n_params = 0,
    .config_size = 0,
    .create = cc_instance_is_model,
    .destroy = NULL,
    .ops = &constant_rate_ops,
};

CC_PLUGIN_EXPORT(&constant_rate_descriptor)
