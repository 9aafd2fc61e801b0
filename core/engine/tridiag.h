/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The symmetric tridiagonal solve of the open chain's equilibrium.
 *
 * Two-ended ("twisted") elimination: rows are eliminated from the top and
 * from the bottom at once and meet in the middle row, then back-substituted
 * outwards. The two eliminations are independent, so the serial chain of
 * divisions that bounds a one-ended solve is half as long, and the work
 * arrays are the caller's, so nothing is allocated per solve. For the
 * symmetric positive definite systems of models/MODEL.md §3 it is an LDLᵀ
 * factorisation taken from both ends, as stable as GSL's one-ended
 * gsl_linalg_solve_symm_tridiag (tests/check_equilibrium.c compares them). */
#ifndef CC_TRIDIAG_H
#define CC_TRIDIAG_H

#include <stddef.h>

/* Solve A x = rhs for the n x n symmetric tridiagonal A with diagonal
 * diag[0..n-1] and off-diagonal off[0..n-2]. inv_pivot and partial are work
 * arrays of n entries. Returns 0, or -1 when a pivot is zero (A is
 * singular), as GSL's solver does; a system too ill-conditioned to solve
 * shows as non-finite x. */
int cc_tridiag_solve(size_t n, const double *diag, const double *off, const double *rhs, double *x,
                     double *inv_pivot, double *partial);

#endif
