/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Broken on purpose (plugin-check must catch it): an elastic layer whose
 * stiffness at a point depends on how many points it is given, not on its
 * neighbours alone (kinds.h's locality). */
#include <stddef.h>

#include "cellclutch/cellclutch.h"

static void layer_nonlocal_evaluate(void *instance, size_t n, const double *x, double *k,
                                    double *F_d)
{
    (void)instance;
    (void)x;
    for (size_t j = 0; j < n; ++j) {
        k[j] = 1.0;
        F_d[j] = 0.75;
    }
}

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

/* The displacement: u at the points, 0 elsewhere (never reached: the
 * stiffness is refused first). */
static void layer_nonlocal_displacement(void *instance, size_t m, const double *a, const double *u,
                                        size_t n, const double *x, double *out)
{
    (void)instance;
    for (size_t q = 0; q < n; ++q) {
        out[q] = 0;
        for (size_t v = 0; v < m; ++v)
            if (a[v] == x[q]) out[q] = u[v];
    }
}

static const cc_substrate_ops layer_nonlocal_ops = {
    .size = sizeof(cc_substrate_ops),
    .flags = CC_SUBSTRATE_UNIFORM,
    .evaluate = layer_nonlocal_evaluate,
    .layer_stiffness = layer_nonlocal_stiffness,
    .layer_displacement = layer_nonlocal_displacement,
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
