/* SPDX-License-Identifier: GPL-3.0-or-later */
/* relocate: the paper's contact inhibition of locomotion (Deng et al. 2021).
 * A compressed front stalls the contraction through the head factor g(F_h)
 * of Eq 6, and in a head-to-head pair each eligible detached front-half
 * adhesion relocates to the back half at the rate of Eq 7, which grows
 * exponentially with the compression of the pair's spring; the host moves the
 * adhesions and flips a cell whose back half then holds the majority. F_hs
 * comes from the model parameters; K' and F_CIL are this plugin's. */
#include <math.h>
#include <stdio.h>
#include <stddef.h>

#include "cellclutch/cellclutch.h"
#include "eq7_law.h"

static const cc_param_spec relocate_params[] = EQ7_PARAMS(
    "Relocation prefactor K' of Eq 7 [choice].", "Relocation force scale F_CIL of Eq 7 [choice].");

/* Warn when the relocation at the head-stopping compression F_hs is not
 * resolved by the time step: K' exp(F_hs/F_CIL) dt > 1. */
static void relocate_warn(const eq7_instance *self, const cc_host *host)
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
    eq7_instance *self = eq7_create(config, model, err);
    if (!self) return -1;
    relocate_warn(self, host);
    *instance = self;
    return 0;
}

static const cc_cil_ops relocate_ops = {
    .size = sizeof(cc_cil_ops),
    .head_factor = eq7_head_factor,
    .relocation_rate = eq7_pair_rate,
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
    .config_size = sizeof(eq7_config),
    .create = relocate_create,
    .destroy = eq7_destroy,
    .ops = &relocate_ops,
};

CC_PLUGIN_EXPORT(&relocate_descriptor)
