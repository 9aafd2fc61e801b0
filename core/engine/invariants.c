/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The --check-invariants debug mode: after every stage, force balance
 * (with the boundary's end forces, which must be the forces of the terms
 * the boundary adds to the equilibrium system), no overlap, ordering,
 * lengths within the cycle's bounds and finite values; on an elastic
 * substrate, the balance of its points too. A broken invariant
 * stops the run naming the step, stage and cell. */
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "sample.h"

#define BALANCE_TOLERANCE  1e-9 /* relative to the force scale */
#define GEOMETRY_TOLERANCE 1e-9 /* µm */
/* Forces are stiffness times differences of places, so their rounding grows
 * with k |x|: with k = 1e6 nN/um a cell at x = 25 um carries ~1e-8 nN of
 * rounding, which the relative tolerance alone would call a violation. */
#define ROUNDING_ALLOWANCE (64 * DBL_EPSILON)

/* Places are doubles: a length taken as the difference of two ends far from
 * the origin (a ring of 10^7 um) is only good to ~eps |x|, more than the
 * absolute GEOMETRY_TOLERANCE. */
static double geometry_tolerance(const cc_state *st, size_t j, double L0)
{
    return GEOMETRY_TOLERANCE + ROUNDING_ALLOWANCE * (fabs(st->x[j]) + L0);
}

/* The boundary's end forces are the forces of the terms it adds to the
 * equilibrium system, for the contact set it settled on: the force its
 * terms put on row j, rhs_j - (A x)_j, is its left end force on cell 0, its
 * right end force on cell N-1 and nothing on any other cell. Returns the
 * first row where they differ by more than rounding of the boundary's
 * stiffness allows, n when none, or n + 1 when out of memory. */
static size_t boundary_terms_mismatch(const cc_state *st, double scale, double *found,
                                      double *expected)
{
    const cc_boundary_slot *b = &st->boundary;
    size_t n = st->n;
    if (!b->ops || !b->ops->assemble || n == 0) return n;
    double *diag = calloc(3 * n, sizeof(double));
    if (!diag) return n + 1;
    double *off = diag + n, *rhs = off + n;
    cc_boundary_system sys = {.n = n, .diag = diag, .off = off, .rhs = rhs};
    cc_cells_view cells = cc_state_view(st, 0, 0.0, 0.0);
    b->ops->assemble(b->instance, b->state, &cells, &sys);
    if (n == 2) off[0] += sys.corner;
    double left, right;
    cc_boundary_end_forces(st, &left, &right);
    const double *x = st->x;
    size_t bad = n;
    for (size_t j = 0; j < n && bad == n; j++) {
        double f = rhs[j] - diag[j] * x[j];
        if (j > 0) f -= off[j - 1] * x[j - 1];
        if (j + 1 < n) f -= off[j] * x[j + 1];
        if (n >= 3 && j == 0) f -= sys.corner * x[n - 1];
        if (n >= 3 && j == n - 1) f -= sys.corner * x[0];
        double want = (j == 0 ? left : 0) + (j == n - 1 ? right : 0);
        double k = fabs(diag[j]) + 2 * fabs(sys.corner) + b->shape.stiffness;
        double tolerance =
            BALANCE_TOLERANCE * scale +
            ROUNDING_ALLOWANCE * k *
                (fabs(x[j]) + fabs(x[0]) + fabs(x[n - 1]) + fabs(rhs[j]) / (k + 1) + 1);
        if (fabs(f - want) > tolerance) {
            bad = j;
            *found = f;
            *expected = want;
        }
    }
    free(diag);
    return bad;
}

int cc_check_invariants(const cc_sim *sim, const char *stage, cc_error *err)
{
    const cc_state *st = &sim->st;
    const cc_params *P = sim->P;
    size_t n = st->n, A = st->A;
    double floor_L = (1.0 - P->r_contr) * P->L0;
    /* Force scale: the stall tension, or the largest single force present. */
    double scale = P->T_s;
    for (size_t j = 0; j < n; j++) {
        double s;
        cc_net_force(st, P, j, &s);
        if (s > scale) scale = s;
    }
#define FAIL(j, ...)                                                                               \
    do {                                                                                           \
        char what_[512];                                                                           \
        snprintf(what_, sizeof what_, __VA_ARGS__);                                                \
        return cc_error_set(                                                                       \
            err, "invariant broken at step %ld after stage '%s', cell %zu (id %ld): %s",           \
            sim->step, stage, (size_t)(j), st->id[j], what_);                                      \
    } while (0)
    for (size_t j = 0; j < n; j++) {
        if (!isfinite(st->x[j]) || !isfinite(st->L[j]) || !isfinite(st->tension[j]) ||
            !isfinite(st->head_force[j]) || !isfinite(st->traction[j]))
            FAIL(j, "a value is not finite (x = %g, L = %g, T = %g, F_h = %g)", st->x[j], st->L[j],
                 st->tension[j], st->head_force[j]);
        if (st->p[j] != 1 && st->p[j] != -1) FAIL(j, "polarity %d is not +1 or -1", st->p[j]);
        double geo = geometry_tolerance(st, j, P->L0);
        if (st->L[j] < floor_L - geo || st->L[j] > P->L0 + geo)
            FAIL(j, "half-length %.17g outside [%g, %g]", st->L[j], floor_L, P->L0);
        double k_sum = (double)A * st->k[j] + 2 * P->k_cc + st->boundary.shape.stiffness;
        double tolerance = BALANCE_TOLERANCE * scale +
                           ROUNDING_ALLOWANCE * k_sum * (fabs(st->x[j]) + P->L0 + P->l0);
        /* The maintained adhesion sums against a recount (state.h). */
        int attached = 0;
        double traction = 0;
        for (size_t i = 0; i < A; i++) {
            size_t a = j * A + i;
            if (st->att[a]) {
                attached++;
                traction += st->k[j] * (st->s[a] - (st->x[j] + st->p[j] * st->L[j] * st->r[a]));
            }
        }
        if (attached != st->attached[j])
            FAIL(j, "attached count %d, but %d adhesions are attached", st->attached[j], attached);
        for (size_t k = 0; k < A; k++) {
            unsigned i = st->order[j * A + k];
            if (i >= A || st->att[j * A + i] != (k < (size_t)attached))
                FAIL(j,
                     "adhesion order slot %zu holds %u, which is not on its side of the %d "
                     "attached",
                     k, i, attached);
        }
        if (fabs(traction - st->traction[j]) > tolerance)
            FAIL(j, "traction %.17g nN from the adhesion sums, %.17g nN adhesion by adhesion",
                 st->traction[j], traction);
        for (size_t i = 0; i < A; i++) {
            double r = st->r[j * A + i];
            if (!(r >= -1.0 && r <= 1.0))
                FAIL(j, "adhesion %zu has ratio %g outside [-1, 1]", i, r);
            if (st->att[j * A + i] && !isfinite(st->s[j * A + i]))
                FAIL(j, "adhesion %zu has a non-finite anchor", i);
        }
        double net = cc_net_force(st, P, j, NULL);
        if (fabs(net) > tolerance)
            FAIL(j, "net force %.3g nN exceeds %.1g x force scale %.3g nN + rounding", net,
                 BALANCE_TOLERANCE, scale);
        if (j + 1 < n) {
            if (!(st->x[j] < st->x[j + 1]))
                FAIL(j, "midpoint %.17g not left of the next cell's %.17g", st->x[j], st->x[j + 1]);
            if (cc_right_end(st, j) > cc_left_end(st, j + 1) + geo)
                FAIL(j, "overlaps the next cell by %.3g um",
                     cc_right_end(st, j) - cc_left_end(st, j + 1));
        }
    }
    if (cc_ring_closed(st) && n >= 1 &&
        cc_right_end(st, n - 1) >
            cc_left_end(st, 0) + st->boundary.shape.period + geometry_tolerance(st, n - 1, P->L0))
        FAIL(n - 1, "overlaps cell 0 across the ring's closing spring");
    double found = 0, expected = 0;
    size_t row = boundary_terms_mismatch(st, scale, &found, &expected);
    if (row == n + 1) return cc_error_set(err, "invariant check: out of memory");
    if (row < n)
        FAIL(row,
             "the boundary's terms put %.17g nN on it, its end forces %.17g nN (they must be the "
             "forces of its terms)",
             found, expected);
#undef FAIL
    if (st->layer.ops) { /* the elastic substrate's points (layer.h) */
        double worst, point_scale;
        if (cc_layer_balance(st, &worst, &point_scale) != 0)
            return cc_error_set(err, "invariant check: out of memory");
        if (worst >
            BALANCE_TOLERANCE * fmax(scale, point_scale) +
                ROUNDING_ALLOWANCE * point_scale * (1 + fabs(st->x[0]) + fabs(st->x[n - 1])))
            return cc_error_set(err,
                                "invariant broken at step %ld after stage '%s': a substrate "
                                "point is out of balance by %.3g nN (force scale %.3g nN)",
                                sim->step, stage, worst, point_scale);
    }
    return 0;
}
