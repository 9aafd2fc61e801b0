/* constant: a load-independent contraction speed, f(T) = v_f for every
 * tension. It is the T_s -> infinity limit of Eq 2 (Deng et al. 2021), the
 * behaviour of the older clutch models without a stall tension, and serves
 * to ablate the speed-load coupling. v_f comes from the model parameters. */
#include <math.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

typedef struct constant_instance {
    double v_f; /* free contraction speed, um/min */
} constant_instance;

static int constant_create(const void *config, const cc_params *model, const cc_host *host,
                           void **instance, cc_error *err)
{
    (void)config;
    (void)host;
    if (!model) return cc_error_set(err, "no model parameters given");
    if (!(isfinite(model->v_f) && model->v_f >= 0))
        return cc_error_set(err, "params.v_f must be finite and >= 0 (got %g)", model->v_f);
    constant_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->v_f = model->v_f;
    *instance = self;
    return 0;
}

static void constant_destroy(void *instance)
{
    free(instance);
}

/* Eq 2 with T_s -> infinity: f(T) = v_f. */
static void constant_speed(void *instance, size_t n, const double *tension, double *speed)
{
    const constant_instance *self = instance;
    (void)tension;
    for (size_t j = 0; j < n; ++j)
        speed[j] = self->v_f;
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
    .create = constant_create,
    .destroy = constant_destroy,
    .ops = &constant_ops,
};

CC_PLUGIN_EXPORT(&constant_descriptor)
