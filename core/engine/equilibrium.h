/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Mechanical equilibrium (models/MODEL.md §3) and the derived forces (§4).
 *
 * With every L, p, r and anchor held, the energy is quadratic in the
 * midpoints, so equilibrium is one symmetric tridiagonal solve (cyclic on a
 * closed cluster), exact to rounding, O(N). The boundary plugin adds its
 * terms and settles its contact set (one-sided walls) through the protocol
 * of kinds.h; a cluster with no attached adhesion and no anchoring boundary
 * term keeps its mean position [choice]. An elastic substrate adds its
 * displacement under the adhesions to the unknowns (layer.h). */
#ifndef CC_EQUILIBRIUM_H
#define CC_EQUILIBRIUM_H

#include "cellclutch/error.h"
#include "cellclutch/params.h"
#include "layer.h"
#include "state.h"

typedef struct cc_eq_work {
    size_t cap;
    double *diag, *off, *rhs, *sol; /* the linear system */
    double *inv_pivot, *partial;    /* the solver's work (tridiag.h) */
    cc_layer_work layer;            /* an elastic substrate's (layer.h) */
    int layer_solved;               /* the last solve was the elastic one */
} cc_eq_work;

void cc_eq_work_free(cc_eq_work *w);

/* Both read the adhesions through the cell sums of state.h: after changing
 * att, r or s other than by cc_sums_change, call cc_sums_refresh. */

/* Move every midpoint to equilibrium, then update the derived quantities.
 * Returns 0, or -1 with a message when the system cannot be solved. */
int cc_equilibrate(cc_state *st, const cc_params *P, cc_eq_work *w, cc_error *err);
/* The same, but only the midpoints: T, F_h, traction and the springs are
 * left as they were, for a caller that moves forces again before reading
 * them. */
int cc_equilibrate_positions(cc_state *st, const cc_params *P, cc_eq_work *w, cc_error *err);

/* Recompute spring tensions, T, F_h, traction and attached counts from the
 * current positions (no solve). Used after changes that move no force. */
void cc_update_derived(cc_state *st, const cc_params *P);

/* The boundary's forces on cell 0's left end and cell N-1's right end
 * (signed, +x) at the current positions; 0 with no boundary plugin bound. */
void cc_boundary_end_forces(const cc_state *st, double *left, double *right);

/* Net force on cell j at the current positions (for invariant checks), and
 * the largest magnitude of any single force on it (its force scale). */
double cc_net_force(const cc_state *st, const cc_params *P, size_t j, double *scale);

#endif
