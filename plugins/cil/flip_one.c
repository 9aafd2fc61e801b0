/* flip_one: contact inhibition of locomotion by the abstract scheme of the
 * paper's SI §2 (Deng et al. 2021): a compressed front stalls the contraction
 * through the head factor g(F_h) of Eq 6, and a head-to-head pair
 * repolarises one of its two cells, chosen at random, at the rate
 * K' exp(|t|/F_CIL) of Eq 7 per pair; no adhesion is relocated, so both
 * cells never flip in the same step. The host draws the event and the
 * partner (CC_CIL_FLIP_ONE, kinds.h). F_hs, K' and F_CIL come from the model
 * parameters, which are the instance. */
#include "cellclutch/cellclutch.h"

/* Eq 6 for every cell. */
static void flip_one_head_factor(void *instance, size_t n, const double *head_force, double *g)
{
    const cc_params *model = instance;
    for (size_t j = 0; j < n; ++j)
        g[j] = cc_law_head_factor(head_force[j], model->F_hs);
}

/* The pair's repolarisation rate, of the form of Eq 7. */
static void flip_one_rate(void *instance, size_t n_pairs, const double *compression, double *rate)
{
    const cc_params *model = instance;
    for (size_t q = 0; q < n_pairs; ++q)
        rate[q] = cc_law_cil_rate(compression[q], model->K_prime, model->F_CIL);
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
    .create = cc_instance_is_model,
    .destroy = NULL,
    .ops = &flip_one_ops,
};

CC_PLUGIN_EXPORT(&flip_one_descriptor)
