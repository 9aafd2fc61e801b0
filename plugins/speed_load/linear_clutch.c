/* linear_clutch: the paper's speed-load law (Deng et al. 2021, Eq 2). A cell
 * contracts its half-length at the free speed v_f while its midpoint tension
 * is not tensile, linearly slower as the tension rises, and stalls at the
 * stall tension T_s. Both constants come from the model parameters, so the
 * plugin has no options of its own. */
#include <math.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

typedef struct linear_clutch_instance {
    double v_f; /* free contraction speed, um/min */
    double T_s; /* stall tension, nN */
} linear_clutch_instance;

static int linear_clutch_create(const void *config, const cc_params *model, const cc_host *host,
                                void **instance, cc_error *err)
{
    (void)config;
    (void)host;
    if (!model) return cc_error_set(err, "no model parameters given");
    if (!(isfinite(model->v_f) && model->v_f >= 0))
        return cc_error_set(err, "params.v_f must be finite and >= 0 (got %g)", model->v_f);
    if (!(isfinite(model->T_s) && model->T_s > 0))
        return cc_error_set(err, "params.T_s must be finite and > 0 (got %g)", model->T_s);
    linear_clutch_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->v_f = model->v_f;
    self->T_s = model->T_s;
    *instance = self;
    return 0;
}

static void linear_clutch_destroy(void *instance)
{
    free(instance);
}

/* Eq 2: f(T) = v_f for T <= 0, v_f (1 - T/T_s) for 0 < T < T_s, 0 for
 * T >= T_s. A NaN tension falls through to 0, so the output stays finite. */
static void linear_clutch_speed(void *instance, size_t n, const double *tension, double *speed)
{
    const linear_clutch_instance *self = instance;
    for (size_t j = 0; j < n; ++j) {
        double T = tension[j];
        if (T <= 0)
            speed[j] = self->v_f;
        else if (T < self->T_s)
            speed[j] = self->v_f * (1.0 - T / self->T_s);
        else
            speed[j] = 0.0;
    }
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
    .create = linear_clutch_create,
    .destroy = linear_clutch_destroy,
    .ops = &linear_clutch_ops,
};

CC_PLUGIN_EXPORT(&linear_clutch_descriptor)
