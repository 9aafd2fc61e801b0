/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Broken on purpose (the run must stop with its name): k = 1 nN/um left of
 * x = 20 um and k = 0 from there on, F_d = 1 nN everywhere. */
#include <stddef.h>

#include "cellclutch/cellclutch.h"

static void zero_stiffness_evaluate(void *instance, size_t n, const double *x, double *k,
                                    double *F_d)
{
    (void)instance;
    for (size_t j = 0; j < n; ++j) {
        k[j] = x[j] < 20.0 ? 1.0 : 0.0;
        F_d[j] = 1.0;
    }
}

static const cc_substrate_ops zero_stiffness_ops = {
    .size = sizeof(cc_substrate_ops), .flags = 0, .evaluate = zero_stiffness_evaluate};

static const cc_plugin_descriptor zero_stiffness_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SUBSTRATE,
    .name = "zero_stiffness",
    .summary = "Stiffness 0 right of x = 20 um",
    .ops = &zero_stiffness_ops,
};

CC_PLUGIN_EXPORT(&zero_stiffness_descriptor)
