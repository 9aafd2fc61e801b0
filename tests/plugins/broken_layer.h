/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the broken elastic layers of these tests share (each is broken in
 * its own stiffness or in what it lacks): a uniform substrate's k = 1 and
 * F_d = 0.75, and a displacement of u at the points, 0 elsewhere. */
#ifndef BROKEN_LAYER_H
#define BROKEN_LAYER_H

#include <stddef.h>

static inline void broken_layer_evaluate(void *instance, size_t n, const double *x, double *k,
                                         double *F_d)
{
    (void)instance;
    (void)x;
    for (size_t j = 0; j < n; ++j) {
        k[j] = 1.0;
        F_d[j] = 0.75;
    }
}

/* Never reached in the tests: plugin-check refuses each layer first. */
static inline void broken_layer_displacement(void *instance, size_t m, const double *a,
                                             const double *u, size_t n, const double *x,
                                             double *out)
{
    (void)instance;
    for (size_t q = 0; q < n; ++q) {
        out[q] = 0;
        for (size_t v = 0; v < m; ++v)
            if (x[q] == a[v]) out[q] = u[v];
    }
}

#endif
