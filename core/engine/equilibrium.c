/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Exact equilibrium: assemble the symmetric (cyclic) tridiagonal system of
 * models/MODEL.md §3 and solve it: the open chain by two-ended elimination
 * (tridiag.h), a closed cluster with GSL's cyclic solver.
 *
 * Cell j feels k_j (S_j - n_j x_j - p_j L_j R_j) from its attached adhesions
 * (S = sum of anchors, R = sum of ratios), and each spring between a left
 * cell u and a right cell v pulls with k_cc (x_v - x_u - c), c = L_u + L_v +
 * l0. The boundary plugin adds its own terms (walls, a ring's closing
 * spring) and runs its contact set through the protocol of kinds.h. */
#include "equilibrium.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>

#include "plugin_guard.h"
#include "tridiag.h"

/* The boundary's equilibrium operations, in the order of its slot's calls. */
enum { BEGIN_SOLVE, ASSEMBLE, CHECK_SOLUTION, END_FORCES };

/* Tell the crash guard which boundary operation runs (cc_boundary_slot). */
static inline void enter(const cc_boundary_slot *b, int op)
{
    if (b->calls) cc_plugin_enter(&b->calls[op]);
}

void cc_eq_work_free(cc_eq_work *w)
{
    free(w->diag);
    free(w->off);
    free(w->rhs);
    free(w->sol);
    free(w->inv_pivot);
    free(w->partial);
    cc_layer_work_free(&w->layer);
    *w = (cc_eq_work){0};
}

static int work_reserve(cc_eq_work *w, size_t n)
{
    if (n <= w->cap) return 0;
    size_t cap = n * 2;
    double **arrays[] = {&w->diag, &w->off, &w->rhs, &w->sol, &w->inv_pivot, &w->partial};
    for (size_t i = 0; i < sizeof arrays / sizeof arrays[0]; i++) {
        double *q = realloc(*arrays[i], cap * sizeof(double));
        if (!q) return -1;
        *arrays[i] = q;
    }
    w->cap = cap;
    return 0;
}

/* The cells as the boundary's solve operations see them. */
static cc_cells_view solve_view(const cc_state *st)
{
    return cc_state_view(st, 0, 0.0, 0.0);
}

void cc_boundary_end_forces(const cc_state *st, double *left, double *right)
{
    *left = 0;
    *right = 0;
    const cc_boundary_slot *b = &st->boundary;
    if (st->n == 0 || !b->ops || !b->ops->end_forces) return;
    cc_cells_view cells = solve_view(st);
    enter(b, END_FORCES);
    b->ops->end_forces(b->instance, b->state, &cells, left, right);
    cc_plugin_leave();
}

/* Solve with cell 0 held where it is, then shift every cell so that the mean
 * position is kept: the equilibrium of a group that nothing anchors. */
static int solve_floating(cc_state *st, cc_eq_work *w, size_t n, int cyclic, double corner)
{
    double mean_before = 0, mean_after = 0;
    for (size_t j = 0; j < n; j++)
        mean_before += st->x[j];
    mean_before /= (double)n;
    double x0 = st->x[0];
    /* Row 0 becomes x_0 = x0; its couplings move to the right-hand sides. */
    w->rhs[1] -= w->off[0] * x0;
    if (cyclic) w->rhs[n - 1] -= corner * x0;
    w->sol[0] = x0;
    size_t m = n - 1;
    if (m == 1) {
        w->sol[1] = w->rhs[1] / w->diag[1];
    } else if (cc_tridiag_solve(m, w->diag + 1, w->off + 1, w->rhs + 1, w->sol + 1, w->inv_pivot,
                                w->partial) != 0) {
        return -1;
    }
    for (size_t j = 0; j < n; j++)
        mean_after += w->sol[j];
    mean_after /= (double)n;
    for (size_t j = 0; j < n; j++)
        w->sol[j] += mean_before - mean_after;
    return 0;
}

static int singular(cc_error *err, size_t n)
{
    return cc_error_set(err, "equilibrium: the linear system of %zu cells is singular", n);
}

/* Assemble the cells' rows, add the boundary's terms for its current
 * contact set, and solve once. */
static int solve_once(cc_state *st, const cc_params *P, cc_eq_work *w, const cc_cells_view *cells,
                      size_t total_attached, cc_error *err)
{
    size_t n = st->n;
    double kcc = P->k_cc, l0 = P->l0;
    const double *L = st->L, *k = st->k, *sum_ref = st->sum_ref, *sum_s = st->sum_s,
                 *sum_r = st->sum_r;
    const int *attached = st->attached, *p = st->p;
    double *diag = w->diag, *off = w->off, *rhs = w->rhs;
    /* Row j: the adhesions, then the spring on its left (rest offset
     * c_left, from the previous row), then the spring on its right. */
    double c_left = 0;
    for (size_t j = 0; j < n; j++) {
        double S = attached[j] * sum_ref[j] + sum_s[j]; /* sum of anchors */
        double d = attached[j] * k[j];
        double b = k[j] * (S - p[j] * L[j] * sum_r[j]);
        if (j > 0) {
            d += kcc;
            b += kcc * c_left;
        }
        if (j + 1 < n) {
            c_left = L[j] + L[j + 1] + l0;
            d += kcc;
            b -= kcc * c_left;
        }
        diag[j] = d;
        rhs[j] = b;
        off[j] = j + 1 < n ? -kcc : 0;
    }
    /* The boundary's terms; its corner couples rows n-1 and 0 of a closed
     * cluster (on two cells, the same entry as off[0]). */
    cc_boundary_system sys = {.n = n, .diag = diag, .off = off, .rhs = rhs};
    const cc_boundary_slot *bs = &st->boundary;
    if (bs->ops && bs->ops->assemble) {
        enter(bs, ASSEMBLE);
        bs->ops->assemble(bs->instance, bs->state, cells, &sys);
        cc_plugin_leave();
    }
    int cyclic = bs->shape.closed && n >= 3;
    double corner = sys.corner;
    w->layer_solved = 0;
    if (st->layer.ops && total_attached > 0) { /* an elastic substrate (layer.h) */
        if (bs->shape.closed)
            return cc_error_set(err, "equilibrium: an elastic substrate under a closed ring is "
                                     "not supported");
        w->layer_solved = 1;
        return cc_layer_solve(st, &w->layer, diag, off, rhs, w->sol, err);
    }
    if (n == 2) off[0] += corner;

    if (total_attached == 0 && !sys.anchored) {
        if (n == 1) {
            w->sol[0] = st->x[0];
            return 0;
        }
        return solve_floating(st, w, n, cyclic, corner) == 0 ? 0 : singular(err, n);
    }
    if (n == 1) {
        w->sol[0] = w->rhs[0] / w->diag[0];
        return 0;
    }
    if (!cyclic)
        return cc_tridiag_solve(n, w->diag, w->off, w->rhs, w->sol, w->inv_pivot, w->partial) == 0
                   ? 0
                   : singular(err, n);
    /* The closed ring: GSL's cyclic solve. */
    gsl_vector_view d = gsl_vector_view_array(w->diag, n);
    gsl_vector_view b = gsl_vector_view_array(w->rhs, n);
    gsl_vector_view xs = gsl_vector_view_array(w->sol, n);
    w->off[n - 1] = corner;
    gsl_vector_view e = gsl_vector_view_array(w->off, n);
    return gsl_linalg_solve_symm_cyc_tridiag(&d.vector, &e.vector, &b.vector, &xs.vector) == 0
               ? 0
               : singular(err, n);
}

static int accept(cc_state *st, cc_eq_work *w)
{
    for (size_t j = 0; j < st->n; j++)
        st->x[j] = w->sol[j];
    if (w->layer_solved) {
        cc_layer_accept(st, &w->layer);
    } else if (st->layer.ops) { /* nothing attached */
        cc_layer_at_rest(&w->layer);
    }
    return 0;
}

int cc_equilibrate(cc_state *st, const cc_params *P, cc_eq_work *w, cc_error *err)
{
    if (cc_equilibrate_positions(st, P, w, err) != 0) return -1;
    cc_update_derived(st, P);
    return 0;
}

int cc_equilibrate_positions(cc_state *st, const cc_params *P, cc_eq_work *w, cc_error *err)
{
    size_t n = st->n;
    if (n == 0) return 0;
    if (work_reserve(w, n) != 0)
        return cc_error_set(err, "equilibrium: out of memory for %zu cells", n);
    size_t total_attached = 0;
    for (size_t j = 0; j < n; j++)
        total_attached += (size_t)st->attached[j];

    /* The boundary's contact set (kinds.h): solve, ask the plugin whether
     * its set is consistent with the solution, solve again with the set it
     * changed to, a bounded number of times. */
    cc_boundary_slot *bs = &st->boundary;
    const cc_boundary_ops *ops = bs->ops;
    cc_cells_view cells = solve_view(st);
    void *state = bs->state;
    if (ops && ops->begin_solve) {
        enter(bs, BEGIN_SOLVE);
        ops->begin_solve(bs->instance, state, &cells);
        cc_plugin_leave();
    }
    int final = !ops || !ops->check_solution;
    for (int solves = 1;; solves++) {
        if (solve_once(st, P, w, &cells, total_attached, err) != 0) return -1;
        if (final) return accept(st, w);
        enter(bs, CHECK_SOLUTION);
        cc_boundary_contacts said = ops->check_solution(bs->instance, state, &cells, w->sol);
        cc_plugin_leave();
        if (said == CC_BOUNDARY_CONSISTENT) return accept(st, w);
        if (said != CC_BOUNDARY_RETRY && said != CC_BOUNDARY_FINAL)
            return cc_error_set(err, "equilibrium: the boundary's check_solution returned %d",
                                (int)said);
        if (solves == CC_BOUNDARY_MAX_SOLVES)
            return cc_error_set(err,
                                "equilibrium: the boundary's contact set did not settle in %d "
                                "solves",
                                CC_BOUNDARY_MAX_SOLVES);
        final = said == CC_BOUNDARY_FINAL;
    }
}

/* T, F_h and traction of cell j from the forces on its two ends. */
static inline void cell_forces(cc_state *st, size_t j, double left_end, double right_end)
{
    /* Adhesion forces k (s - x - p L r), summed through the cell's sums. */
    int p = st->p[j];
    double dx = st->x[j] - st->sum_ref[j], pL = p * st->L[j], kj = st->k[j];
    double traction = kj * (st->sum_s[j] - st->attached[j] * dx - pL * st->sum_r[j]);
    double front = kj * (st->front_s[j] - st->front_n[j] * dx - pL * st->front_r[j]);
    double ends[2] = {left_end, right_end}; /* chosen by p without a branch */
    double front_end = ends[p > 0];
    st->traction[j] = traction;
    st->head_force[j] = p * front_end;        /* Eq 6 */
    st->tension[j] = p * (front + front_end); /* Eq 5 */
}

/* Forces on the two ends of an end cell (0 or N-1): its springs and the
 * boundary's end forces (a wall, a ring's closing spring). */
static void end_cell_forces(cc_state *st, size_t j, double boundary_left, double boundary_right)
{
    size_t n = st->n;
    double right_end = 0, left_end = 0;
    if (j + 1 < n) right_end += st->spring[j];
    if (j > 0) left_end -= st->spring[j - 1];
    if (j == 0) left_end += boundary_left;
    if (j == n - 1) right_end += boundary_right;
    cell_forces(st, j, left_end, right_end);
}

void cc_update_derived(cc_state *st, const cc_params *P)
{
    size_t n = st->n;
    if (n == 0) return;
    double kcc = P->k_cc, l0 = P->l0;
    const double *x = st->x, *L = st->L;
    double *spring = st->spring;
    for (size_t j = 0; j + 1 < n; j++)
        spring[j] = kcc * ((x[j + 1] - L[j + 1]) - (x[j] + L[j]) - l0);
    /* A closed cluster's closing spring is the boundary's: its tension is
     * the end force on cell N-1's right end. */
    double boundary_left, boundary_right;
    cc_boundary_end_forces(st, &boundary_left, &boundary_right);
    if (cc_ring_closed(st)) spring[n - 1] = boundary_right;
    end_cell_forces(st, 0, boundary_left, boundary_right);
    /* Interior cells: a spring on each side (0 + f keeps the sign of zero
     * the end cells give). */
    for (size_t j = 1; j + 1 < n; j++)
        cell_forces(st, j, 0.0 - spring[j - 1], 0.0 + spring[j]);
    if (n > 1) end_cell_forces(st, n - 1, boundary_left, boundary_right);
}

double cc_net_force(const cc_state *st, const cc_params *P, size_t j, double *scale)
{
    (void)P;
    size_t n = st->n, A = st->A;
    double net = 0, biggest = 0;
#define ADD(force)                                                                                 \
    do {                                                                                           \
        double f_ = (force);                                                                       \
        net += f_;                                                                                 \
        if (fabs(f_) > biggest) biggest = fabs(f_);                                                \
    } while (0)
    if (j + 1 < n) ADD(st->spring[j]);
    if (j > 0) ADD(-st->spring[j - 1]);
    if (j == 0 || j == n - 1) { /* the boundary's forces (walls, a closing spring) */
        double boundary_left, boundary_right;
        cc_boundary_end_forces(st, &boundary_left, &boundary_right);
        if (j == 0) ADD(boundary_left);
        if (j == n - 1) ADD(boundary_right);
    }
    const unsigned char *att = st->att + j * A;
    for (size_t i = 0; i < A; i++)
        if (att[i]) ADD(cc_adhesion_force(st, j, j * A + i));
#undef ADD
    if (scale) *scale = biggest;
    return net;
}
