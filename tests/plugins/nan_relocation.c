/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Broken on purpose (the run must stop with its name): the paper's head
 * stop, but a relocation rate of NaN for every head-to-head pair. */
#include <math.h>
#include <stddef.h>

#include "cellclutch/cellclutch.h"

static void nan_relocation_g(void *instance, size_t n, const double *head_force, double *g)
{
    (void)instance;
    (void)head_force;
    for (size_t j = 0; j < n; ++j)
        g[j] = 1.0;
}

static void nan_relocation_rate(void *instance, size_t n_pairs, const double *compression,
                                double *rate)
{
    (void)instance;
    (void)compression;
    for (size_t q = 0; q < n_pairs; ++q)
        rate[q] = NAN;
}

static const cc_cil_ops nan_relocation_ops = {.size = sizeof(cc_cil_ops),
                                              .head_factor = nan_relocation_g,
                                              .relocation_rate = nan_relocation_rate};

static const cc_plugin_descriptor nan_relocation_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_CIL,
    .name = "nan_relocation",
    .summary = "NaN relocation rate",
    .ops = &nan_relocation_ops,
};

CC_PLUGIN_EXPORT(&nan_relocation_descriptor)
