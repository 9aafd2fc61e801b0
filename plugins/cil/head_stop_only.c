/* head_stop_only: contact inhibition reduced to head stopping (Deng et al.
 * 2021, Eq 6). A compressed front slows and stalls the contraction through
 * g(F_h), but adhesions never relocate, so cells never repolarise: an
 * ablation of the relocation of Eq 7. F_hs comes from the model parameters. */
#include <math.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

typedef struct head_stop_only_instance {
    double F_hs; /* head-stopping force, nN */
} head_stop_only_instance;

static int head_stop_only_create(const void *config, const cc_params *model, const cc_host *host,
                                 void **instance, cc_error *err)
{
    (void)config;
    (void)host;
    if (!model) return cc_error_set(err, "no model parameters given");
    if (!(isfinite(model->F_hs) && model->F_hs > 0))
        return cc_error_set(err, "params.F_hs must be finite and > 0 (got %g)", model->F_hs);
    head_stop_only_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->F_hs = model->F_hs;
    *instance = self;
    return 0;
}

static void head_stop_only_destroy(void *instance)
{
    free(instance);
}

/* Eq 6: g = 1 for F_h >= 0, 1 + F_h/F_hs for -F_hs < F_h < 0, 0 for
 * F_h <= -F_hs. A NaN force falls through to 0. */
static void head_stop_only_head_factor(void *instance, size_t n, const double *head_force,
                                       double *g)
{
    const head_stop_only_instance *self = instance;
    for (size_t j = 0; j < n; ++j) {
        double F = head_force[j];
        if (F >= 0)
            g[j] = 1.0;
        else if (F > -self->F_hs)
            g[j] = 1.0 + F / self->F_hs;
        else
            g[j] = 0.0;
    }
}

static const cc_cil_ops head_stop_only_ops = {
    .size = sizeof(cc_cil_ops),
    .head_factor = head_stop_only_head_factor,
    .relocation_rate = NULL, /* no relocation: the host runs no CIL stage */
};

static const cc_plugin_descriptor head_stop_only_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_CIL,
    .name = "head_stop_only",
    .summary = "Head stopping g(F_h) (Eq 6) without adhesion relocation: cells never repolarise",
    .params = NULL,
    .n_params = 0,
    .config_size = 0,
    .create = head_stop_only_create,
    .destroy = head_stop_only_destroy,
    .ops = &head_stop_only_ops,
};

CC_PLUGIN_EXPORT(&head_stop_only_descriptor)
