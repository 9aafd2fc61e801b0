/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Two-ended elimination of a symmetric tridiagonal system (tridiag.h). */
#include "tridiag.h"

int cc_tridiag_solve(size_t n, const double *diag, const double *off, const double *rhs, double *x,
                     double *inv_pivot, double *partial)
{
    if (n == 0) return 0;
    size_t m = n / 2; /* the row where the two eliminations meet */
    int pivots_ok = 1;

    /* From the top, rows 0 .. m-1: pivot a_i = d_i - e_{i-1}^2 / a_{i-1},
     * right-hand side z_i = b_i - (e_{i-1} / a_{i-1}) z_{i-1}. The running
     * pivot and right-hand side stay in registers. */
    double a = diag[0], z = rhs[0];
    for (size_t i = 0; i < m; i++) {
        if (i > 0) {
            double l = off[i - 1] / a;
            a = diag[i] - l * off[i - 1];
            z = rhs[i] - l * z;
        }
        pivots_ok &= a != 0;
        inv_pivot[i] = 1.0 / a;
        partial[i] = z;
    }
    /* From the bottom, rows n-1 .. m+1, the same with e_i and row i+1. */
    double c = diag[n - 1], y = rhs[n - 1];
    for (size_t i = n - 1; i > m; i--) {
        if (i < n - 1) {
            double u = off[i] / c;
            c = diag[i] - u * off[i];
            y = rhs[i] - u * y;
        }
        pivots_ok &= c != 0;
        inv_pivot[i] = 1.0 / c;
        partial[i] = y;
    }
    /* The middle row takes both. */
    double g = diag[m], w = rhs[m];
    if (m > 0) {
        double l = off[m - 1] * inv_pivot[m - 1];
        g -= l * off[m - 1];
        w -= l * partial[m - 1];
    }
    if (m + 1 < n) {
        double u = off[m] * inv_pivot[m + 1];
        g -= u * off[m];
        w -= u * partial[m + 1];
    }
    if (!pivots_ok || g == 0) return -1;
    x[m] = w / g;
    /* Back-substitution outwards from the middle. */
    for (size_t i = m; i-- > 0;)
        x[i] = (partial[i] - off[i] * x[i + 1]) * inv_pivot[i];
    for (size_t i = m + 1; i < n; i++)
        x[i] = (partial[i] - off[i - 1] * x[i - 1]) * inv_pivot[i];
    return 0;
}
