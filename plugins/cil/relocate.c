/* relocate: the paper's contact inhibition of locomotion (Deng et al. 2021).
 * A compressed front stalls the contraction through the head factor g(F_h)
 * of Eq 6, and in a head-to-head pair each eligible detached front-half
 * adhesion relocates to the back half at the rate of Eq 7, which grows
 * exponentially with the compression of the pair's spring; the host moves the
 * adhesions and flips a cell whose back half then holds the majority. F_hs,
 * K' and F_CIL come from the model parameters. */
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

/* The exponent of Eq 7 is capped here so that the rate stays finite for any
 * compression: exp(700) ~ 1e304 < DBL_MAX. A rate this large already makes
 * every relocation certain within any step, so the cap changes no outcome. */
#define RELOCATE_EXPONENT_MAX 700.0

typedef struct relocate_instance {
    double F_hs;    /* head-stopping force, nN */
    double K_prime; /* relocation prefactor K', 1/min */
    double F_CIL;   /* relocation force scale, nN */
} relocate_instance;

static int relocate_create(const void *config, const cc_params *model, const cc_host *host,
                           void **instance, cc_error *err)
{
    (void)config;
    (void)host;
    if (!model) return cc_error_set(err, "no model parameters given");
    if (!(isfinite(model->F_hs) && model->F_hs > 0))
        return cc_error_set(err, "params.F_hs must be finite and > 0 (got %g)", model->F_hs);
    if (!(isfinite(model->K_prime) && model->K_prime >= 0))
        return cc_error_set(err, "params.K_prime must be finite and >= 0 (got %g)", model->K_prime);
    if (!(isfinite(model->F_CIL) && model->F_CIL > 0))
        return cc_error_set(err, "params.F_CIL must be finite and > 0 (got %g)", model->F_CIL);
    relocate_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->F_hs = model->F_hs;
    self->K_prime = model->K_prime;
    self->F_CIL = model->F_CIL;
    *instance = self;
    return 0;
}

static void relocate_destroy(void *instance)
{
    free(instance);
}

/* Eq 6: g = 1 for F_h >= 0, 1 + F_h/F_hs for -F_hs < F_h < 0, 0 for
 * F_h <= -F_hs. A NaN force falls through to 0. */
static void relocate_head_factor(void *instance, size_t n, const double *head_force, double *g)
{
    const relocate_instance *self = instance;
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

/* Eq 7: k_r = K' exp(|t| / F_CIL), the exponent capped at
 * RELOCATE_EXPONENT_MAX and the product at DBL_MAX (a huge K'). */
static void relocate_relocation_rate(void *instance, size_t n_pairs, const double *compression,
                                     double *rate)
{
    const relocate_instance *self = instance;
    for (size_t q = 0; q < n_pairs; ++q) {
        double a = fmin(fabs(compression[q]) / self->F_CIL, RELOCATE_EXPONENT_MAX);
        rate[q] = fmin(self->K_prime * exp(a), DBL_MAX);
    }
}

static const cc_cil_ops relocate_ops = {
    .size = sizeof(cc_cil_ops),
    .head_factor = relocate_head_factor,
    .relocation_rate = relocate_relocation_rate,
};

static const cc_plugin_descriptor relocate_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_CIL,
    .name = "relocate",
    .summary = "Head stopping (Eq 6) and relocation of front adhesions at K' exp(|t|/F_CIL) "
               "(Eq 7)",
    .params = NULL,
    .n_params = 0,
    .config_size = 0,
    .create = relocate_create,
    .destroy = relocate_destroy,
    .ops = &relocate_ops,
};

CC_PLUGIN_EXPORT(&relocate_descriptor)
