/* Exact equilibrium: assemble the symmetric (cyclic) tridiagonal system of
 * MODEL.md §3 and solve it: the open chain by two-ended elimination
 * (tridiag.h), the closed ring with GSL's cyclic solver.
 *
 * Cell j feels k_j (S_j - n_j x_j - p_j L_j R_j) from its attached adhesions
 * (S = sum of anchors, R = sum of ratios), and each spring between a left
 * cell u and a right cell v pulls with k_cc (x_v - x_u - c), c = L_u + L_v +
 * l0 (minus C for the ring's closing spring). */
#include "equilibrium.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>

#include "tridiag.h"

/* Relative rounding allowance of the wall contact test (see cc_equilibrate). */
#define CONTACT_SLACK (64 * DBL_EPSILON)

void cc_eq_work_free(cc_eq_work *w)
{
    free(w->diag);
    free(w->off);
    free(w->rhs);
    free(w->sol);
    free(w->inv_pivot);
    free(w->partial);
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

double cc_wall_force_left(const cc_state *st)
{
    if (!st->boundary.wall_left || st->n == 0) return 0.0;
    double depth = st->boundary.wall_left_x - cc_left_end(st, 0);
    return depth > 0 ? st->boundary.wall_stiffness * depth : 0.0;
}

double cc_wall_force_right(const cc_state *st)
{
    if (!st->boundary.wall_right || st->n == 0) return 0.0;
    double depth = cc_right_end(st, st->n - 1) - st->boundary.wall_right_x;
    return depth > 0 ? -st->boundary.wall_stiffness * depth : 0.0;
}

/* Rest offset of the closing spring: e = x_0 - x_{N-1} - c. */
static double closing_offset(const cc_state *st, const cc_params *P)
{
    size_t u = st->n - 1;
    return st->L[u] + st->L[0] + P->l0 - st->boundary.circumference;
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

/* Assemble and solve once for a given wall contact set. */
static int solve_once(cc_state *st, const cc_params *P, cc_eq_work *w, int contact_left,
                      int contact_right, size_t total_attached)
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
    int cyclic = 0;
    double corner = 0;
    if (cc_ring_closed(st) && n >= 2) {
        /* Closing spring: left cell u = N-1, right cell v = 0. */
        double c = closing_offset(st, P);
        w->diag[n - 1] += kcc;
        w->diag[0] += kcc;
        w->rhs[n - 1] -= kcc * c;
        w->rhs[0] += kcc * c;
        if (n == 2) {
            w->off[0] -= kcc;
        } else {
            cyclic = 1;
            corner = -kcc;
        }
    }
    if (contact_left) {
        w->diag[0] += st->boundary.wall_stiffness;
        w->rhs[0] += st->boundary.wall_stiffness * (st->boundary.wall_left_x + st->L[0]);
    }
    if (contact_right) {
        w->diag[n - 1] += st->boundary.wall_stiffness;
        w->rhs[n - 1] += st->boundary.wall_stiffness * (st->boundary.wall_right_x - st->L[n - 1]);
    }

    if (total_attached == 0 && !contact_left && !contact_right) {
        if (n == 1) {
            w->sol[0] = st->x[0];
            return 0;
        }
        return solve_floating(st, w, n, cyclic, corner);
    }
    if (n == 1) {
        w->sol[0] = w->rhs[0] / w->diag[0];
        return 0;
    }
    if (!cyclic)
        return cc_tridiag_solve(n, w->diag, w->off, w->rhs, w->sol, w->inv_pivot, w->partial);
    /* The closed ring: GSL's cyclic solve. */
    gsl_vector_view d = gsl_vector_view_array(w->diag, n);
    gsl_vector_view b = gsl_vector_view_array(w->rhs, n);
    gsl_vector_view xs = gsl_vector_view_array(w->sol, n);
    w->off[n - 1] = corner;
    gsl_vector_view e = gsl_vector_view_array(w->off, n);
    return gsl_linalg_solve_symm_cyc_tridiag(&d.vector, &e.vector, &b.vector, &xs.vector) == 0 ? 0
                                                                                               : -1;
}

/* How far (µm) a wall's solved contact state is from consistent: a wall in
 * the set must push (depth >= 0), a wall out of it must not be entered
 * (depth <= 0); within rounding of the positions either way is consistent
 * (a contact carrying no force is both). 0 when consistent. */
static double contact_violation(int in_contact, double depth, double wall_x, double L)
{
    double slack = CONTACT_SLACK * (fabs(wall_x) + L);
    double v = in_contact ? -depth - slack : depth - slack;
    return v > 0 ? v : 0;
}

static int accept(cc_state *st, const cc_eq_work *w)
{
    for (size_t j = 0; j < st->n; j++)
        st->x[j] = w->sol[j];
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

    /* One-sided walls: the contact set of the solution is the one whose
     * solve is consistent (a wall in contact pushes, a wall out of contact
     * is not entered). The energy is convex, so one of the at most four sets
     * is; try the current contacts first, then the others, and take the
     * least inconsistent if rounding leaves none exactly consistent. */
    const cc_boundary_state *b = &st->boundary;
    int guess_left = b->wall_left && cc_wall_force_left(st) > 0;
    int guess_right = b->wall_right && cc_wall_force_right(st) < 0;
    int tries = (b->wall_left ? 2 : 1) * (b->wall_right ? 2 : 1);
    int best_left = guess_left, best_right = guess_right;
    double best_violation = HUGE_VAL;
    for (int t = 0; t < tries; t++) {
        int left = b->wall_left ? guess_left ^ (t & 1) : 0;
        int right = b->wall_right ? guess_right ^ (b->wall_left ? t >> 1 : t) : 0;
        if (solve_once(st, P, w, left, right, total_attached) != 0)
            return cc_error_set(err, "equilibrium: the linear system of %zu cells is singular", n);
        double violation = 0;
        if (b->wall_left)
            violation =
                fmax(violation, contact_violation(left, b->wall_left_x - (w->sol[0] - st->L[0]),
                                                  b->wall_left_x, st->L[0]));
        if (b->wall_right)
            violation =
                fmax(violation,
                     contact_violation(right, (w->sol[n - 1] + st->L[n - 1]) - b->wall_right_x,
                                       b->wall_right_x, st->L[n - 1]));
        if (violation == 0) return accept(st, w);
        if (violation < best_violation) {
            best_violation = violation;
            best_left = left;
            best_right = right;
        }
    }
    if (solve_once(st, P, w, best_left, best_right, total_attached) != 0)
        return cc_error_set(err, "equilibrium: the linear system of %zu cells is singular", n);
    return accept(st, w);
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

/* Forces on the two ends of an end cell (0 or N-1): its springs, the
 * ring's closing spring, and the walls. */
static void end_cell_forces(cc_state *st, size_t j, int closed)
{
    size_t n = st->n;
    double right_end = 0, left_end = 0;
    if (j + 1 < n)
        right_end += st->spring[j];
    else if (closed)
        right_end += st->spring[n - 1];
    if (j > 0)
        left_end -= st->spring[j - 1];
    else if (closed)
        left_end -= st->spring[n - 1];
    if (j == 0) left_end += cc_wall_force_left(st);
    if (j == n - 1) right_end += cc_wall_force_right(st);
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
    int closed = cc_ring_closed(st);
    if (closed)
        spring[n - 1] =
            kcc * (cc_left_end(st, 0) + st->boundary.circumference - cc_right_end(st, n - 1) - l0);
    end_cell_forces(st, 0, closed);
    /* Interior cells: a spring on each side (0 + f keeps the sign of zero
     * the end cells give). */
    for (size_t j = 1; j + 1 < n; j++)
        cell_forces(st, j, 0.0 - spring[j - 1], 0.0 + spring[j]);
    if (n > 1) end_cell_forces(st, n - 1, closed);
}

double cc_net_force(const cc_state *st, const cc_params *P, size_t j, double *scale)
{
    (void)P;
    size_t n = st->n, A = st->A;
    int closed = cc_ring_closed(st);
    double net = 0, biggest = 0;
#define ADD(force)                                                                                 \
    do {                                                                                           \
        double f_ = (force);                                                                       \
        net += f_;                                                                                 \
        if (fabs(f_) > biggest) biggest = fabs(f_);                                                \
    } while (0)
    if (j + 1 < n)
        ADD(st->spring[j]);
    else if (closed)
        ADD(st->spring[n - 1]);
    if (j > 0)
        ADD(-st->spring[j - 1]);
    else if (closed)
        ADD(-st->spring[n - 1]);
    if (j == 0) ADD(cc_wall_force_left(st));
    if (j == n - 1) ADD(cc_wall_force_right(st));
    const double *r = st->r + j * A, *s = st->s + j * A;
    const unsigned char *att = st->att + j * A;
    for (size_t i = 0; i < A; i++)
        if (att[i]) ADD(st->k[j] * (s[i] - (st->x[j] + st->p[j] * st->L[j] * r[i])));
#undef ADD
    if (scale) *scale = biggest;
    return net;
}
