/* uniform: a homogeneous substrate (MODEL.md §8), the default. Every cell has
 * the adhesion stiffness k and the detachment force F_d of the model
 * parameters (Eq 4), wherever it is; the plugin flags itself
 * CC_SUBSTRATE_UNIFORM so that the host evaluates it once. */
#include <math.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

typedef struct uniform_instance {
    double k;   /* cell-substrate stiffness, nN/um */
    double F_d; /* detachment force, nN */
} uniform_instance;

static int uniform_create(const void *config, const cc_params *model, const cc_host *host,
                          void **instance, cc_error *err)
{
    (void)config;
    (void)host;
    if (!model) return cc_error_set(err, "no model parameters given");
    if (!(isfinite(model->k) && model->k > 0))
        return cc_error_set(err, "params.k must be finite and > 0 (got %g)", model->k);
    if (!(isfinite(model->F_d) && model->F_d > 0))
        return cc_error_set(err, "params.F_d must be finite and > 0 (got %g)", model->F_d);
    uniform_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->k = model->k;
    self->F_d = model->F_d;
    *instance = self;
    return 0;
}

static void uniform_destroy(void *instance)
{
    free(instance);
}

static void uniform_evaluate(void *instance, size_t n, const double *x, double *k, double *F_d)
{
    const uniform_instance *self = instance;
    (void)x;
    for (size_t j = 0; j < n; ++j) {
        k[j] = self->k;
        F_d[j] = self->F_d;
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
    .create = uniform_create,
    .destroy = uniform_destroy,
    .ops = &uniform_ops,
};

CC_PLUGIN_EXPORT(&uniform_descriptor)
