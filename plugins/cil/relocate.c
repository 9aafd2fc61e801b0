/* relocate: the paper's contact inhibition of locomotion (Deng et al. 2021).
 * A compressed front stalls the contraction through the head factor g(F_h)
 * of Eq 6, and in a head-to-head pair each eligible detached front-half
 * adhesion relocates to the back half at the rate of Eq 7, which grows
 * exponentially with the compression of the pair's spring; the host moves the
 * adhesions and flips a cell whose back half then holds the majority. F_hs
 * comes from the model parameters; K' and F_CIL are this plugin's. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

typedef struct relocate_config {
    double K_prime; /* relocation prefactor K', 1/min */
    double F_CIL;   /* relocation force scale, nN */
} relocate_config;

static const cc_param_spec relocate_params[] = {
    {
        .name = "K_prime",
        .type = CC_PARAM_REAL,
        .offset = offsetof(relocate_config, K_prime),
        .default_value = 1.0,
        .min = 0.0,
        .max = HUGE_VAL,
        .unit = "1/min",
        .help = "Relocation prefactor K' of Eq 7 [choice].",
    },
    {
        .name = "F_CIL",
        .type = CC_PARAM_REAL,
        .offset = offsetof(relocate_config, F_CIL),
        .default_value = 1.5,
        .min = 0.0,
        .max = HUGE_VAL,
        .flags = CC_PARAM_MIN_EXCLUSIVE,
        .unit = "nN",
        .help = "Relocation force scale F_CIL of Eq 7 [choice].",
    },
};

typedef struct relocate_instance {
    double F_hs, K_prime, F_CIL;
} relocate_instance;

/* Warn when the relocation at the head-stopping compression F_hs is not
 * resolved by the time step: K' exp(F_hs/F_CIL) dt > 1. */
static void relocate_warn(const relocate_instance *self, const cc_host *host)
{
    if (!CC_HOST_HAS(host, exact_probability) || !host->warn) return;
    double q = self->K_prime * exp(fmin(self->F_hs / self->F_CIL, CC_LAW_EXPONENT_MAX)) * host->dt;
    if (!(q > 1 + 1e-9)) return;
    char text[256];
    snprintf(text, sizeof text,
             "CIL relocation at the head-stopping compression F_hs = %.3g nN is not resolved: "
             "K' exp(F_hs/F_CIL) dt = %.3g (> 1)",
             self->F_hs, q);
    host->warn(host->context, "K_prime", text);
}

static int relocate_create(const void *config, const cc_params *model, const cc_host *host,
                           void **instance, cc_error *err)
{
    const relocate_config *cfg = config;
    if (!(cfg->F_CIL > 0)) return cc_error_set(err, "F_CIL must be > 0 (got %g)", cfg->F_CIL);
    relocate_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    *self = (relocate_instance){.F_hs = model->F_hs, .K_prime = cfg->K_prime, .F_CIL = cfg->F_CIL};
    relocate_warn(self, host);
    *instance = self;
    return 0;
}

static void relocate_destroy(void *instance)
{
    free(instance);
}

/* Eq 6 for every cell. */
static void relocate_head_factor(void *instance, size_t n, const double *head_force, double *g)
{
    const relocate_instance *self = instance;
    for (size_t j = 0; j < n; ++j)
        g[j] = cc_law_head_factor(head_force[j], self->F_hs);
}

/* Eq 7 for every head-to-head pair: the rate per eligible adhesion. */
static void relocate_relocation_rate(void *instance, size_t n_pairs, const double *compression,
                                     double *rate)
{
    const relocate_instance *self = instance;
    for (size_t q = 0; q < n_pairs; ++q)
        rate[q] = cc_law_cil_rate(compression[q], self->K_prime, self->F_CIL);
}

static const cc_cil_ops relocate_ops = {
    .size = sizeof(cc_cil_ops),
    .head_factor = relocate_head_factor,
    .relocation_rate = relocate_relocation_rate,
};

static const cc_plugin_descriptor relocate_descriptor = {
    .size = sizeof(cc_plugin_descriptor),
    .abi_major = CC_ABI_MAJOR,
    .kind = CC_KIND_CIL,
    .name = "relocate",
    .summary = "Head stopping (Eq 6) and relocation of front adhesions at K' exp(|t|/F_CIL) "
               "(Eq 7)",
    .params = relocate_params,
    .n_params = sizeof relocate_params / sizeof relocate_params[0],
    .config_size = sizeof(relocate_config),
    .create = relocate_create,
    .destroy = relocate_destroy,
    .ops = &relocate_ops,
};

CC_PLUGIN_EXPORT(&relocate_descriptor)
