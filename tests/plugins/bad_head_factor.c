/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Broken on purpose (plugin-check must catch it): a head factor of 2 when
 * the front is pulled forward, outside [0, 1]. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

static void bad_head_factor_g(void *instance, size_t n, const double *head_force, double *g)
{
    (void)instance;
    for (size_t j = 0; j < n; ++j)
        g[j] = head_force[j] > 0 ? 2.0 : 1.0;
}

static const cc_cil_ops bad_head_factor_ops = {
    .size = sizeof(cc_cil_ops), .head_factor = bad_head_factor_g, .relocation_rate = NULL};

static const cc_plugin_descriptor bad_head_factor_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_CIL,
    .name = "bad_head_factor",
    .summary = "Head factor above 1",
    .ops = &bad_head_factor_ops,
};

CC_PLUGIN_EXPORT(&bad_head_factor_descriptor)
