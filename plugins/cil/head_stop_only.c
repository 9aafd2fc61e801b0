/* SPDX-License-Identifier: GPL-3.0-or-later */
/* head_stop_only: contact inhibition reduced to head stopping (Deng et al.
 * 2021, Eq 6). A compressed front slows and stalls the contraction through
 * g(F_h), but adhesions never relocate, so cells never repolarise: an
 * ablation of the relocation of Eq 7. F_hs comes from the model parameters,
 * which are the instance. */
#include "cellclutch/cellclutch.h"

/* Eq 6 for every cell. */
static void head_stop_only_head_factor(void *instance, size_t n, const double *head_force,
                                       double *g)
{
    const cc_params *model = instance;
    for (size_t j = 0; j < n; ++j)
        g[j] = cc_law_head_factor(head_force[j], model->F_hs);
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
    .create = cc_instance_is_model,
    .destroy = NULL,
    .ops = &head_stop_only_ops,
};

CC_PLUGIN_EXPORT(&head_stop_only_descriptor)
