/* flip_one: contact inhibition of locomotion by the abstract scheme of the
 * paper's SI §2 (Deng et al. 2021): a compressed front stalls the contraction
 * through the head factor g(F_h) of Eq 6, and a head-to-head pair
 * repolarises one of its two cells, chosen at random, at the rate
 * K' exp(|t|/F_CIL) of Eq 7 per pair; no adhesion is relocated, so both
 * cells never flip in the same step. The host draws the event and the
 * partner (CC_CIL_FLIP_ONE, kinds.h). F_hs, K' and F_CIL come from the model
 * parameters. */
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

/* The exponent is capped as in relocate: exp(700) ~ 1e304 < DBL_MAX, and a
 * rate this large already makes the event certain within any step. */
#define FLIP_ONE_EXPONENT_MAX 700.0

typedef struct flip_one_instance {
    double F_hs;    /* head-stopping force, nN */
    double K_prime; /* repolarisation prefactor K', 1/min */
    double F_CIL;   /* repolarisation force scale, nN */
} flip_one_instance;

static int flip_one_create(const void *config, const cc_params *model, const cc_host *host,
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
    flip_one_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->F_hs = model->F_hs;
    self->K_prime = model->K_prime;
    self->F_CIL = model->F_CIL;
    *instance = self;
    return 0;
}

static void flip_one_destroy(void *instance)
{
    free(instance);
}

/* Eq 6: g = 1 for F_h >= 0, 1 + F_h/F_hs for -F_hs < F_h < 0, 0 for
 * F_h <= -F_hs. A NaN force falls through to 0. */
static void flip_one_head_factor(void *instance, size_t n, const double *head_force, double *g)
{
    const flip_one_instance *self = instance;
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

/* The pair's repolarisation rate K' exp(|t| / F_CIL) (the form of Eq 7),
 * the exponent capped at FLIP_ONE_EXPONENT_MAX and the product at DBL_MAX. */
static void flip_one_rate(void *instance, size_t n_pairs, const double *compression, double *rate)
{
    const flip_one_instance *self = instance;
    for (size_t q = 0; q < n_pairs; ++q) {
        double a = fmin(fabs(compression[q]) / self->F_CIL, FLIP_ONE_EXPONENT_MAX);
        rate[q] = fmin(self->K_prime * exp(a), DBL_MAX);
    }
}

static const cc_cil_ops flip_one_ops = {
    .size = sizeof(cc_cil_ops),
    .head_factor = flip_one_head_factor,
    .relocation_rate = flip_one_rate,
    .flags = CC_CIL_FLIP_ONE,
};

static const cc_plugin_descriptor flip_one_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_CIL,
    .name = "flip_one",
    .summary = "Head stopping (Eq 6); a head-to-head pair flips one partner chosen at random at "
               "K' exp(|t|/F_CIL) (SI §2)",
    .params = NULL,
    .n_params = 0,
    .config_size = 0,
    .create = flip_one_create,
    .destroy = flip_one_destroy,
    .ops = &flip_one_ops,
};

CC_PLUGIN_EXPORT(&flip_one_descriptor)
