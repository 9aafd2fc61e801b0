/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Broken on purpose (plugin-check must catch it): an elastic layer whose
 * stiffness at a point depends on how many points it is given, not on its
 * neighbours alone (kinds.h's locality). */
#include <stddef.h>

#include "broken_layer.h"
#include "cellclutch/cellclutch.h"

/* A chain of unit springs to the base, stiffer the more points there are. */
static void layer_nonlocal_stiffness(void *instance, size_t m, const double *a, double *diag,
                                     double *off)
{
    (void)instance;
    (void)a;
    for (size_t v = 0; v < m; ++v)
        diag[v] = 3.0 + 0.01 * (double)m;
    for (size_t v = 0; v + 1 < m; ++v)
        off[v] = -1.0;
}

static const cc_substrate_ops layer_nonlocal_ops = {
    .size = sizeof(cc_substrate_ops),
    .flags = CC_SUBSTRATE_UNIFORM,
    .evaluate = broken_layer_evaluate,
    .layer_stiffness = layer_nonlocal_stiffness,
    .layer_displacement = broken_layer_displacement,
};

static const cc_plugin_descriptor layer_nonlocal_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SUBSTRATE,
    .name = "layer_nonlocal",
    .summary = "An elastic layer whose stiffness is not local",
    .ops = &layer_nonlocal_ops,
};

CC_PLUGIN_EXPORT(&layer_nonlocal_descriptor)
