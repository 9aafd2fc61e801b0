/* SPDX-License-Identifier: GPL-3.0-or-later */
/* none: no contact inhibition of locomotion. The head factor is 1 for every
 * cell (no head stopping, Eq 6 switched off) and there is no relocation stage
 * (Eq 7 switched off), so the host computes neither head factors nor
 * head-to-head pairs. Both operations are NULL, as kinds.h allows, and the
 * plugin keeps no state. */
#include <stddef.h>

#include "cellclutch/cellclutch.h"

static const cc_cil_ops none_ops = {
    .size = sizeof(cc_cil_ops),
    .head_factor = NULL,     /* g == 1 */
    .relocation_rate = NULL, /* no CIL stage */
};

static const cc_plugin_descriptor none_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_CIL,
    .name = "none",
    .summary = "No CIL: g == 1 and no adhesion relocation",
    .params = NULL,
    .n_params = 0,
    .config_size = 0,
    .create = NULL,
    .destroy = NULL,
    .ops = &none_ops,
};

CC_PLUGIN_EXPORT(&none_descriptor)
