/* SPDX-License-Identifier: GPL-3.0-or-later */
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

#include "cellclutch/cellclutch.h"
#include "eq7_law.h"

static const cc_param_spec flip_one_params[] =
    EQ7_PARAMS("Prefactor K' of the pair's repolarisation rate K' exp(|t|/F_CIL) [choice].",
               "Force scale F_CIL of the pair's repolarisation rate [choice].");

static int flip_one_create(const void *config, const cc_params *model, const cc_host *host,
                           void **instance, cc_error *err)
{
    (void)host;
    eq7_instance *self = eq7_create(config, model, err);
    if (!self) return -1;
    *instance = self;
    return 0;
}

static const cc_cil_ops flip_one_ops = {
    .size = sizeof(cc_cil_ops),
    .head_factor = eq7_head_factor,
    .flip_rate = eq7_pair_rate,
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
    .config_size = sizeof(eq7_config),
    .create = flip_one_create,
    .destroy = eq7_destroy,
    .ops = &flip_one_ops,
};

CC_PLUGIN_EXPORT(&flip_one_descriptor)
