/* constant_rate: every cell divides at the same rate k_div, whatever its
 * tension. A control for the paper's tension-triggered division: it keeps the
 * mean growth rate but removes the coupling of division to mechanics. k_div
 * comes from the model parameters (T_div is ignored). */
#include <math.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

typedef struct constant_rate_instance {
    double k_div; /* division rate, 1/min */
} constant_rate_instance;

static int constant_rate_create(const void *config, const cc_params *model, const cc_host *host,
                                void **instance, cc_error *err)
{
    (void)config;
    (void)host;
    if (!model) return cc_error_set(err, "no model parameters given");
    if (!(isfinite(model->k_div) && model->k_div >= 0))
        return cc_error_set(err, "params.k_div must be finite and >= 0 (got %g)", model->k_div);
    constant_rate_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->k_div = model->k_div;
    *instance = self;
    return 0;
}

static void constant_rate_destroy(void *instance)
{
    free(instance);
}

/* rate_j = k_div for every cell. */
static void constant_rate_rate(void *instance, const cc_cells_view *cells, double *rate)
{
    const constant_rate_instance *self = instance;
    for (size_t j = 0; j < cells->n; ++j)
        rate[j] = self->k_div;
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
    .create = constant_rate_create,
    .destroy = constant_rate_destroy,
    .ops = &constant_rate_ops,
};

CC_PLUGIN_EXPORT(&constant_rate_descriptor)
