/* flip_one: contact inhibition of locomotion by the abstract scheme of the
 * paper's SI §2 (Deng et al. 2021): a compressed front stalls the contraction
 * through the head factor g(F_h) of Eq 6, and a head-to-head pair
 * repolarises one of its two cells, chosen at random, at the rate
 * K' exp(|t|/F_CIL) of Eq 7 per pair; no adhesion is relocated, so both
 * cells never flip in the same step. The host draws the event and the
 * partner (flip_rate, kinds.h). F_hs comes from the model parameters; K' and
 * F_CIL are this plugin's. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

typedef struct flip_one_config {
    double K_prime; /* event prefactor K', 1/min */
    double F_CIL;   /* event force scale, nN */
} flip_one_config;

static const cc_param_spec flip_one_params[] = {
    {
        .name = "K_prime",
        .type = CC_PARAM_REAL,
        .offset = offsetof(flip_one_config, K_prime),
        .default_value = 1.0,
        .min = 0.0,
        .max = HUGE_VAL,
        .unit = "1/min",
        .help = "Prefactor K' of the pair's repolarisation rate K' exp(|t|/F_CIL) [choice].",
    },
    {
        .name = "F_CIL",
        .type = CC_PARAM_REAL,
        .offset = offsetof(flip_one_config, F_CIL),
        .default_value = 1.5,
        .min = 0.0,
        .max = HUGE_VAL,
        .flags = CC_PARAM_MIN_EXCLUSIVE,
        .unit = "nN",
        .help = "Force scale F_CIL of the pair's repolarisation rate [choice].",
    },
};

typedef struct flip_one_instance {
    double F_hs, K_prime, F_CIL;
} flip_one_instance;

static int flip_one_create(const void *config, const cc_params *model, const cc_host *host,
                           void **instance, cc_error *err)
{
    const flip_one_config *cfg = config;
    (void)host;
    if (!(cfg->F_CIL > 0)) return cc_error_set(err, "F_CIL must be > 0 (got %g)", cfg->F_CIL);
    flip_one_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    *self = (flip_one_instance){.F_hs = model->F_hs, .K_prime = cfg->K_prime, .F_CIL = cfg->F_CIL};
    *instance = self;
    return 0;
}

static void flip_one_destroy(void *instance)
{
    free(instance);
}

/* Eq 6 for every cell. */
static void flip_one_head_factor(void *instance, size_t n, const double *head_force, double *g)
{
    const flip_one_instance *self = instance;
    for (size_t j = 0; j < n; ++j)
        g[j] = cc_law_head_factor(head_force[j], self->F_hs);
}

/* The pair's repolarisation rate, of the form of Eq 7. */
static void flip_one_rate(void *instance, size_t n_pairs, const double *compression, double *rate)
{
    const flip_one_instance *self = instance;
    for (size_t q = 0; q < n_pairs; ++q)
        rate[q] = cc_law_cil_rate(compression[q], self->K_prime, self->F_CIL);
}

static const cc_cil_ops flip_one_ops = {
    .size = sizeof(cc_cil_ops),
    .head_factor = flip_one_head_factor,
    .flip_rate = flip_one_rate,
};

static const cc_plugin_descriptor flip_one_descriptor = {
    .size = sizeof(cc_plugin_descriptor),
    .abi_major = CC_ABI_MAJOR,
    .kind = CC_KIND_CIL,
    .name = "flip_one",
    .summary = "Head stopping (Eq 6); a head-to-head pair flips one partner chosen at random at "
               "K' exp(|t|/F_CIL) (SI §2)",
    .params = flip_one_params,
    .n_params = sizeof flip_one_params / sizeof flip_one_params[0],
    .config_size = sizeof(flip_one_config),
    .create = flip_one_create,
    .destroy = flip_one_destroy,
    .ops = &flip_one_ops,
};

CC_PLUGIN_EXPORT(&flip_one_descriptor)
