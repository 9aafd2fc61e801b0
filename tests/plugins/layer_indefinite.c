/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Broken on purpose (plugin-check must catch it): an elastic layer whose
 * neighbouring points pull apart: a positive off-diagonal. */
#include <stddef.h>

#include "broken_layer.h"
#include "cellclutch/cellclutch.h"

/* A chain of unit springs to the base and, wrongly signed, between points. */
static void layer_indefinite_stiffness(void *instance, size_t m, const double *a, double *diag,
                                       double *off)
{
    (void)instance;
    (void)a;
    for (size_t v = 0; v < m; ++v)
        diag[v] = 3.0;
    for (size_t v = 0; v + 1 < m; ++v)
        off[v] = 1.0; /* should be <= 0 */
}

static const cc_substrate_ops layer_indefinite_ops = {.size = sizeof(cc_substrate_ops),
                                                      .flags = CC_SUBSTRATE_UNIFORM,
                                                      .evaluate = broken_layer_evaluate,
                                                      .layer_stiffness = layer_indefinite_stiffness,
                                                      .layer_displacement =
                                                          broken_layer_displacement};

static const cc_plugin_descriptor layer_indefinite_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SUBSTRATE,
    .name = "layer_indefinite",
    .summary = "An elastic layer that breaks the layer contract",
    .ops = &layer_indefinite_ops,
};

CC_PLUGIN_EXPORT(&layer_indefinite_descriptor)
