/* relocate: the paper's contact inhibition of locomotion (Deng et al. 2021).
 * A compressed front stalls the contraction through the head factor g(F_h)
 * of Eq 6, and in a head-to-head pair each eligible detached front-half
 * adhesion relocates to the back half at the rate of Eq 7, which grows
 * exponentially with the compression of the pair's spring; the host moves the
 * adhesions and flips a cell whose back half then holds the majority. F_hs,
 * K' and F_CIL come from the model parameters, which are the instance. */
#include "cellclutch/cellclutch.h"

/* Eq 6 for every cell. */
static void relocate_head_factor(void *instance, size_t n, const double *head_force, double *g)
{
    const cc_params *model = instance;
    for (size_t j = 0; j < n; ++j)
        g[j] = cc_law_head_factor(head_force[j], model->F_hs);
}

/* Eq 7 for every head-to-head pair: the rate per eligible adhesion. */
static void relocate_relocation_rate(void *instance, size_t n_pairs, const double *compression,
                                     double *rate)
{
    const cc_params *model = instance;
    for (size_t q = 0; q < n_pairs; ++q)
        rate[q] = cc_law_cil_rate(compression[q], model->K_prime, model->F_CIL);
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
    .create = cc_instance_is_model,
    .destroy = NULL,
    .ops = &relocate_ops,
};

CC_PLUGIN_EXPORT(&relocate_descriptor)
