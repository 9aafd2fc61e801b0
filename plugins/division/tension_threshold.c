/* tension_threshold: the paper's division rule (Deng et al. 2021). A cell
 * whose midpoint tension has reached the threshold T_div divides at the rate
 * k_div; below it, never. The host draws the events with the run's
 * probability form (the paper's dt k_div) and places the daughters
 * (MODEL.md §6 stage 5). T_div and k_div come from the model parameters. */
#include <math.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

typedef struct tension_threshold_instance {
    double T_div; /* division threshold tension, nN */
    double k_div; /* division rate at or above the threshold, 1/min */
} tension_threshold_instance;

static int tension_threshold_create(const void *config, const cc_params *model, const cc_host *host,
                                    void **instance, cc_error *err)
{
    (void)config;
    (void)host;
    if (!model) return cc_error_set(err, "no model parameters given");
    if (!isfinite(model->T_div))
        return cc_error_set(err, "params.T_div must be finite (got %g)", model->T_div);
    if (!(isfinite(model->k_div) && model->k_div >= 0))
        return cc_error_set(err, "params.k_div must be finite and >= 0 (got %g)", model->k_div);
    tension_threshold_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->T_div = model->T_div;
    self->k_div = model->k_div;
    *instance = self;
    return 0;
}

static void tension_threshold_destroy(void *instance)
{
    free(instance);
}

/* rate_j = k_div if T_j >= T_div, else 0. */
static void tension_threshold_rate(void *instance, const cc_cells_view *cells, double *rate)
{
    const tension_threshold_instance *self = instance;
    for (size_t j = 0; j < cells->n; ++j)
        rate[j] = cells->tension[j] >= self->T_div ? self->k_div : 0.0;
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
    .create = tension_threshold_create,
    .destroy = tension_threshold_destroy,
    .ops = &tension_threshold_ops,
};

CC_PLUGIN_EXPORT(&tension_threshold_descriptor)
