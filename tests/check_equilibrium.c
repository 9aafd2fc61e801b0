/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The exact equilibrium solve (models/MODEL.md §3) against an independent dense
 * solve on random systems: open chains, walls and closed rings, and the
 * floating cluster that keeps its mean; and the two-ended tridiagonal
 * solver against GSL's one-ended one. */
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_linalg.h>
#include <gsl/gsl_rng.h>

#include "boundary_util.h"
#include "equilibrium.h"
#include "state.h"
#include "test_util.h"
#include "tridiag.h"

static const cc_params params = {
    .L0 = 5, .l0 = 5, .k_cc = 1, .k = 1, .T_s = 10, .r_contr = 0.2, .F_hs = 1.5};

/* The boundary as the reference forces below see it, written apart from the
 * plugins that the engine runs: a closed ring of circumference C, or walls
 * at W_L and W_R of stiffness k_w. */
static struct {
    int closed;
    double C;
    int walls;
    double W_L, W_R, k_w;
} reference_boundary;

static void ref_none(void)
{
    reference_boundary.closed = 0;
    reference_boundary.C = NAN;
    reference_boundary.walls = 0;
}

/* Walls at W_L and W_R of stiffness 10, in the engine (the walls plugin)
 * and in the reference. */
static void bind_walls(cc_test_boundary *tb, cc_state *st, double W_L, double W_R)
{
    const char *keys[] = {"left", "right", "k_w"};
    double values[] = {W_L, W_R, 10};
    cc_test_boundary_bind(tb, st, &params, "walls", keys, values, 3);
    ref_none();
    reference_boundary.walls = 1;
    reference_boundary.W_L = W_L;
    reference_boundary.W_R = W_R;
    reference_boundary.k_w = 10;
}

/* A random cluster of n cells, each with A adhesions, about a fraction
 * `attached` of them attached, anchors scattered around the cell. */
static void random_state(cc_state *st, gsl_rng *rng, size_t n, double attached)
{
    size_t A = 18;
    ck_assert_int_eq(cc_state_init(st, n, A), 0);
    ref_none();
    double x = 0;
    for (size_t j = 0; j < n; j++) {
        st->L[j] = 4 + gsl_rng_uniform(rng);
        x += st->L[j] + (j ? 3 + 4 * gsl_rng_uniform(rng) : 0);
        st->x[j] = x;
        x += st->L[j];
        st->p[j] = gsl_rng_uniform(rng) < 0.5 ? -1 : 1;
        st->k[j] = 0.2 + 2 * gsl_rng_uniform(rng);
        st->F_d[j] = 0.75;
        st->id[j] = (long)j;
        for (size_t i = 0; i < A; i++) {
            st->r[j * A + i] = 2 * gsl_rng_uniform(rng) - 1;
            st->s[j * A + i] =
                st->x[j] + st->p[j] * st->L[j] * st->r[j * A + i] + (gsl_rng_uniform(rng) - 0.5);
            st->att[j * A + i] = gsl_rng_uniform(rng) < attached;
        }
    }
    cc_sums_refresh_all(st);
}

/* The net force on cell j at midpoints x, written from models/MODEL.md §2 on its
 * own (not through the engine), with the walls' contact set fixed: a wall in
 * `contact` acts as a two-sided harmonic spring, one not in contact is
 * absent. With the set fixed the forces are affine in x. */
static double reference_force(const cc_state *st, const double *x, size_t j, int contact_left,
                              int contact_right)
{
    size_t n = st->n, A = st->A;
    double f = 0;
    for (size_t i = 0; i < A; i++)
        if (st->att[j * A + i])
            f += st->k[j] * (st->s[j * A + i] - (x[j] + st->p[j] * st->L[j] * st->r[j * A + i]));
    double C = reference_boundary.C;
    if (j + 1 < n)
        f += params.k_cc * ((x[j + 1] - st->L[j + 1]) - (x[j] + st->L[j]) - params.l0);
    else if (reference_boundary.closed && n >= 2)
        f += params.k_cc * ((x[0] - st->L[0] + C) - (x[j] + st->L[j]) - params.l0);
    if (j > 0)
        f -= params.k_cc * ((x[j] - st->L[j]) - (x[j - 1] + st->L[j - 1]) - params.l0);
    else if (reference_boundary.closed && n >= 2)
        f -= params.k_cc * ((x[0] - st->L[0] + C) - (x[n - 1] + st->L[n - 1]) - params.l0);
    if (j == 0 && contact_left)
        f += reference_boundary.k_w * (reference_boundary.W_L - (x[0] - st->L[0]));
    if (j == n - 1 && contact_right)
        f -= reference_boundary.k_w * ((x[n - 1] + st->L[n - 1]) - reference_boundary.W_R);
    return f;
}

/* An independent dense solve of the same linear system: recover M of
 * F(x) = F(x0) - M (x - x0) by unit probes about x0, the positions before the
 * solve (there the individual forces are moderate, so probing loses no
 * digits; probing about x = 0 cancels forces of size k |anchor| ~ 1e4 nN and
 * made the reference itself wrong by ~1e-9 um), solve by LU, and return the
 * largest |x_dense - x| of the engine's solution x. *cond returns the
 * infinity-norm condition number of M. The wall contact set is that of the
 * engine's solution, held fixed while probing: one-sided walls are not affine
 * and a probe would flip the set. */
static double dense_difference(const cc_state *st, const double *x0, int contact_left,
                               int contact_right, double *cond)
{
    size_t n = st->n;
    gsl_matrix *M = gsl_matrix_alloc(n, n), *LU = gsl_matrix_alloc(n, n),
               *inv = gsl_matrix_alloc(n, n);
    gsl_vector *b = gsl_vector_alloc(n), *dx = gsl_vector_alloc(n);
    gsl_permutation *perm = gsl_permutation_alloc(n);
    double *probe = malloc(n * sizeof *probe);
    for (size_t j = 0; j < n; j++)
        probe[j] = x0[j];
    for (size_t i = 0; i < n; i++)
        gsl_vector_set(b, i, reference_force(st, probe, i, contact_left, contact_right));
    for (size_t j = 0; j < n; j++) {
        probe[j] = x0[j] + 1;
        for (size_t i = 0; i < n; i++)
            gsl_matrix_set(M, i, j,
                           gsl_vector_get(b, i) -
                               reference_force(st, probe, i, contact_left, contact_right));
        probe[j] = x0[j];
    }
    gsl_matrix_memcpy(LU, M);
    int sign;
    gsl_linalg_LU_decomp(LU, perm, &sign);
    gsl_linalg_LU_solve(LU, perm, b, dx);
    gsl_linalg_LU_invert(LU, perm, inv);
    double norm = 0, norm_inv = 0;
    for (size_t i = 0; i < n; i++) {
        double row = 0, row_inv = 0;
        for (size_t j = 0; j < n; j++) {
            row += fabs(gsl_matrix_get(M, i, j));
            row_inv += fabs(gsl_matrix_get(inv, i, j));
        }
        norm = fmax(norm, row);
        norm_inv = fmax(norm_inv, row_inv);
    }
    *cond = norm * norm_inv;
    double worst = 0;
    for (size_t j = 0; j < n; j++)
        worst = fmax(worst, fabs(x0[j] + gsl_vector_get(dx, j) - st->x[j]));
    free(probe);
    gsl_permutation_free(perm);
    gsl_vector_free(b);
    gsl_vector_free(dx);
    gsl_matrix_free(M);
    gsl_matrix_free(LU);
    gsl_matrix_free(inv);
    return worst;
}

/* Tolerance for the dense comparison: both solves are backward stable, so
 * they may differ by a few eps times the condition number, relative to the
 * size of the solution. */
static double dense_tolerance(const cc_state *st, double cond)
{
    double size = 1;
    for (size_t j = 0; j < st->n; j++)
        size = fmax(size, fabs(st->x[j]));
    return 64 * DBL_EPSILON * cond * size;
}

static double *copy_positions(const cc_state *st)
{
    double *x0 = malloc(st->n * sizeof *x0);
    for (size_t j = 0; j < st->n; j++)
        x0[j] = st->x[j];
    return x0;
}

/* The force on the end of cell j on `side` (+1 right, -1 left), from
 * models/MODEL.md §2 with the given wall contact set. A closed ring of one cell
 * has its closing spring from its right end to its own left end: no net
 * force, but a force on each end. */
static double end_force(const cc_state *st, size_t j, int side, int contact_left, int contact_right)
{
    size_t n = st->n;
    double C = reference_boundary.C, f = 0;
    if (side > 0) {
        if (j + 1 < n)
            f += params.k_cc * (cc_left_end(st, j + 1) - cc_right_end(st, j) - params.l0);
        else if (reference_boundary.closed)
            f += params.k_cc * (cc_left_end(st, 0) + C - cc_right_end(st, j) - params.l0);
        if (j == n - 1 && contact_right)
            f -= reference_boundary.k_w * (cc_right_end(st, j) - reference_boundary.W_R);
    } else {
        if (j > 0)
            f -= params.k_cc * (cc_left_end(st, j) - cc_right_end(st, j - 1) - params.l0);
        else if (reference_boundary.closed)
            f -= params.k_cc * (cc_left_end(st, 0) + C - cc_right_end(st, n - 1) - params.l0);
        if (j == 0 && contact_left)
            f += reference_boundary.k_w * (reference_boundary.W_L - cc_left_end(st, 0));
    }
    return f;
}

/* At the solution: the engine's own net force (cc_net_force, with the real
 * one-sided walls) and the independent one vanish; T (Eq 5) is p times the
 * front half's external forces and, at equilibrium, minus p times the back
 * half's; F_h (Eq 6) is p times the front end's force; the traction is the
 * sum of the adhesion forces. */
static void check_balance(const cc_state *st, int contact_left, int contact_right)
{
    size_t A = st->A;
    for (size_t j = 0; j < st->n; j++) {
        double scale, net = cc_net_force(st, &params, j, &scale);
        double ref = reference_force(st, st->x, j, contact_left, contact_right);
        double tol = 1e-9 * fmax(scale, 1);
        ck_assert_double_le(fabs(net), tol);
        ck_assert_double_le(fabs(ref), tol);
        int p = st->p[j];
        double front = end_force(st, j, p, contact_left, contact_right);
        double back = end_force(st, j, -p, contact_left, contact_right), traction = 0;
        for (size_t i = 0; i < A; i++) {
            if (!st->att[j * A + i]) continue;
            double r = st->r[j * A + i];
            double f = st->k[j] * (st->s[j * A + i] - (st->x[j] + p * r * st->L[j]));
            traction += f;
            if (r > 0)
                front += f;
            else
                back += f;
        }
        ck_assert_double_le(fabs(st->tension[j] - p * front), tol);
        ck_assert_double_le(fabs(st->tension[j] + p * back), tol);
        ck_assert_double_le(
            fabs(st->head_force[j] - p * end_force(st, j, p, contact_left, contact_right)), tol);
        ck_assert_double_le(fabs(st->traction[j] - traction), tol);
    }
}

static double worst_net_force(const cc_state *st)
{
    double worst = 0;
    for (size_t j = 0; j < st->n; j++) {
        double f = fabs(cc_net_force(st, &params, j, NULL));
        if (f > worst) worst = f;
    }
    return worst;
}

START_TEST(test_open_chain_matches_dense)
{
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 11 + (unsigned long)_i);
    size_t sizes[] = {1, 2, 3, 7, 50, 200};
    cc_state st;
    cc_eq_work w = {0};
    cc_error err;
    random_state(&st, rng, sizes[_i], 0.6);
    double *x0 = copy_positions(&st), cond;
    ck_assert_int_eq(cc_equilibrate(&st, &params, &w, &err), 0);
    ck_assert_double_le(worst_net_force(&st), 1e-10);
    check_balance(&st, 0, 0);
    ck_assert_double_le(dense_difference(&st, x0, 0, 0, &cond), dense_tolerance(&st, cond));
    free(x0);
    cc_state_free(&st);
    cc_eq_work_free(&w);
    gsl_rng_free(rng);
}
END_TEST

START_TEST(test_closed_ring_matches_dense)
{
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 101 + (unsigned long)_i);
    size_t sizes[] = {1, 2, 3, 4, 30};
    cc_state st;
    cc_eq_work w = {0};
    cc_error err;
    random_state(&st, rng, sizes[_i], 0.5);
    /* The ring plugin closes at step 0 with its closing spring at rest;
     * with cell 0 held 3 um further left while it closes, the spring is
     * then stretched by 3 um (a ring of one cell moves both its ends). */
    cc_test_boundary tb;
    const char *keys[] = {"close_step"};
    double values[] = {0};
    cc_test_boundary_bind(&tb, &st, &params, "ring", keys, values, 1);
    st.x[0] -= 3;
    double C = cc_right_end(&st, st.n - 1) - cc_left_end(&st, 0) + params.l0;
    ck_assert_int_eq(cc_test_boundary_step(&tb, &st, 0), CC_BOUNDARY_RING_CLOSED);
    st.x[0] += 3;
    ck_assert(st.boundary.shape.closed);
    ck_assert_double_eq_tol(st.boundary.shape.period, C, 1e-12);
    ref_none();
    reference_boundary.closed = 1;
    reference_boundary.C = st.boundary.shape.period;
    double *x0 = copy_positions(&st), cond;
    ck_assert_int_eq(cc_equilibrate(&st, &params, &w, &err), 0);
    ck_assert_double_le(worst_net_force(&st), 1e-10);
    check_balance(&st, 0, 0);
    ck_assert_double_le(dense_difference(&st, x0, 0, 0, &cond), dense_tolerance(&st, cond));
    free(x0);
    /* The closing spring really acts: its tension is k_cc times its extension. */
    double e = cc_left_end(&st, 0) + reference_boundary.C - cc_right_end(&st, st.n - 1) - params.l0;
    ck_assert_double_eq_tol(st.spring[st.n - 1], params.k_cc * e, 1e-12);
    cc_test_boundary_free(&tb);
    cc_state_free(&st);
    cc_eq_work_free(&w);
    gsl_rng_free(rng);
}
END_TEST

START_TEST(test_walls_active_set)
{
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 7 + (unsigned long)_i);
    cc_state st;
    cc_eq_work w = {0};
    cc_error err;
    random_state(&st, rng, 10, 0.5);
    /* _i = 0: both walls press in; 1: walls far away (no contact); 2: one in contact */
    double a0 = cc_left_end(&st, 0), b = cc_right_end(&st, st.n - 1);
    double in[] = {3, -30, 3}, in_right[] = {3, -30, -30};
    cc_test_boundary tb;
    bind_walls(&tb, &st, a0 + in[_i], b - in_right[_i]);
    double *x0 = copy_positions(&st), cond;
    ck_assert_int_eq(cc_equilibrate(&st, &params, &w, &err), 0);
    ck_assert_double_le(worst_net_force(&st), 1e-10);
    double fl, fr;
    cc_boundary_end_forces(&st, &fl, &fr);
    ck_assert_double_ge(fl, 0);
    ck_assert_double_le(fr, 0);
    if (_i == 0) {
        ck_assert_double_gt(fl, 0);
        ck_assert_double_lt(fr, 0);
    }
    if (_i >= 1) ck_assert_double_eq(fr, 0);
    if (_i == 1) ck_assert_double_eq(fl, 0);
    /* The contact set of the solution is consistent (a wall in the set
     * presses, one outside it does not touch), and with that set held the
     * solution is the linear one. */
    int contact_left = fl > 0, contact_right = fr < 0;
    check_balance(&st, contact_left, contact_right);
    ck_assert_double_le(dense_difference(&st, x0, contact_left, contact_right, &cond),
                        dense_tolerance(&st, cond));
    free(x0);
    cc_test_boundary_free(&tb);
    cc_state_free(&st);
    cc_eq_work_free(&w);
    gsl_rng_free(rng);
}
END_TEST

START_TEST(test_floating_cluster_keeps_mean)
{
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 5);
    size_t sizes[] = {1, 2, 5, 40};
    cc_state st;
    cc_eq_work w = {0};
    cc_error err;
    random_state(&st, rng, sizes[_i], 0.0); /* nothing attached */
    double mean = 0;
    for (size_t j = 0; j < st.n; j++)
        mean += st.x[j];
    mean /= (double)st.n;
    ck_assert_int_eq(cc_equilibrate(&st, &params, &w, &err), 0);
    double after = 0;
    for (size_t j = 0; j < st.n; j++)
        after += st.x[j];
    after /= (double)st.n;
    ck_assert_double_eq_tol(after, mean, 1e-10);
    ck_assert_double_le(worst_net_force(&st), 1e-10);
    /* every spring at rest */
    for (size_t j = 0; j + 1 < st.n; j++)
        ck_assert_double_eq_tol(st.spring[j], 0, 1e-10);
    cc_state_free(&st);
    cc_eq_work_free(&w);
    gsl_rng_free(rng);
}
END_TEST

/* A cluster with nothing attached pressed against a wall: the wall pushes it
 * out until it just touches (every force zero, no penetration); one not in
 * contact keeps its mean position. */
START_TEST(test_floating_against_wall)
{
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 9);
    size_t sizes[] = {1, 4};
    cc_state st;
    cc_eq_work w = {0};
    cc_error err;
    random_state(&st, rng, sizes[_i], 0.0);
    /* the left wall 2 um deep, the right one far away */
    cc_test_boundary tb;
    double W_L = cc_left_end(&st, 0) + 2;
    bind_walls(&tb, &st, W_L, cc_right_end(&st, st.n - 1) + 1000);
    ck_assert_msg(cc_equilibrate(&st, &params, &w, &err) == 0, "%s", err.message);
    ck_assert_double_le(worst_net_force(&st), 1e-10);
    ck_assert_double_ge(cc_left_end(&st, 0), W_L - 1e-10);
    ck_assert_double_le(cc_left_end(&st, 0), W_L + 1e-10);
    for (size_t j = 0; j + 1 < st.n; j++)
        ck_assert_double_eq_tol(st.spring[j], 0, 1e-10);
    cc_test_boundary_free(&tb);
    cc_state_free(&st);
    cc_eq_work_free(&w);
    gsl_rng_free(rng);
}
END_TEST

START_TEST(test_derived_tension_single_cell)
{
    /* One cell, p = +1, two attached adhesions: front (r = 0.5) anchored 1 um
     * ahead of its place, back (r = -0.5) at rest. T is p times the front-half
     * force; F_h is 0 for a free front. */
    cc_state st;
    ck_assert_int_eq(cc_state_init(&st, 1, 2), 0);
    st.x[0] = 0;
    st.L[0] = 4;
    st.p[0] = 1;
    st.k[0] = 2;
    st.r[0] = -0.5;
    st.s[0] = -2;
    st.att[0] = 1;
    st.r[1] = 0.5;
    st.s[1] = 3;
    st.att[1] = 1;
    cc_sums_refresh_all(&st);
    cc_eq_work w = {0};
    cc_error err;
    ck_assert_int_eq(cc_equilibrate(&st, &params, &w, &err), 0);
    /* equilibrium: 2 (-2 - x + 2) + 2 (3 - x - 2) = 0 -> x = 0.5 */
    ck_assert_double_eq_tol(st.x[0], 0.5, 1e-14);
    ck_assert_double_eq_tol(st.tension[0], 2 * (3 - 0.5 - 2), 1e-14);
    ck_assert_double_eq_tol(st.traction[0], 0, 1e-14);
    ck_assert_double_eq(st.head_force[0], 0);
    /* flipped polarity: the front half is now r > 0 measured the other way */
    st.p[0] = -1;
    st.r[0] = 0.5;
    st.r[1] = -0.5;
    cc_sums_refresh_all(&st); /* r changed by hand */
    cc_update_derived(&st, &params);
    ck_assert_double_eq_tol(st.tension[0], -1 * 2 * (-2 - 0.5 + 2), 1e-14);
    cc_state_free(&st);
    cc_eq_work_free(&w);
}
END_TEST

/* cc_tridiag_solve against gsl_linalg_solve_symm_tridiag on random
 * symmetric positive definite systems of every size from 1 to 64 and a few
 * large ones, from barely to strongly diagonally dominant (as the chain is
 * with few or many adhesions attached): they agree to rounding. */
START_TEST(test_tridiag_matches_gsl)
{
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 11);
    const size_t big[] = {255, 256, 1000, 4097};
    for (size_t t = 0; t < 64 + 4; t++) {
        size_t n = t < 64 ? t + 1 : big[t - 64];
        double *d = malloc(n * sizeof *d), *e = malloc(n * sizeof *e), *b = malloc(n * sizeof *b);
        double *x = malloc(n * sizeof *x), *ref = malloc(n * sizeof *ref);
        double *w1 = malloc(n * sizeof *w1), *w2 = malloc(n * sizeof *w2);
        double attached = t % 3 == 0 ? 1e-3 : 10 * gsl_rng_uniform(rng);
        for (size_t i = 0; i < n; i++) {
            e[i] = -(0.5 + gsl_rng_uniform(rng));
            b[i] = 100 * (gsl_rng_uniform(rng) - 0.5);
        }
        for (size_t i = 0; i < n; i++)
            d[i] = (i > 0 ? -e[i - 1] : 0) + (i + 1 < n ? -e[i] : 0) +
                   attached * gsl_rng_uniform(rng) + 1e-6;
        ck_assert_int_eq(cc_tridiag_solve(n, d, e, b, x, w1, w2), 0);
        gsl_vector_view D = gsl_vector_view_array(d, n), B = gsl_vector_view_array(b, n);
        gsl_vector_view X = gsl_vector_view_array(ref, n);
        if (n == 1) {
            ref[0] = b[0] / d[0];
        } else {
            gsl_vector_view E = gsl_vector_view_array(e, n - 1);
            ck_assert_int_eq(
                gsl_linalg_solve_symm_tridiag(&D.vector, &E.vector, &B.vector, &X.vector), 0);
        }
        double scale = 0, worst = 0;
        for (size_t i = 0; i < n; i++)
            scale = fmax(scale, fabs(ref[i]));
        for (size_t i = 0; i < n; i++)
            worst = fmax(worst, fabs(x[i] - ref[i]));
        /* Both are backward stable; their difference is bounded by the
         * condition number (up to ~1e6 / 1e-3 here) times rounding. */
        ck_assert_msg(worst <= 1e-9 * scale, "n = %zu: differs from GSL by %g (scale %g)", n, worst,
                      scale);
        free(d), free(e), free(b), free(x), free(ref), free(w1), free(w2);
    }
    gsl_rng_free(rng);
}
END_TEST

/* A zero pivot (a singular system) is reported, at either end and in the
 * middle row. */
START_TEST(test_tridiag_zero_pivot)
{
    double x[4], w1[4], w2[4], b[4] = {1, 2, 3, 4};
    double top[4] = {0, 2, 2, 2}, bottom[4] = {2, 2, 2, 0}, e[3] = {0, 0, 0};
    double middle[3] = {1, 1, 1}, em[2] = {1, 1}; /* pivots 1, then 1 - 1 - 1 ... */
    ck_assert_int_eq(cc_tridiag_solve(4, top, e, b, x, w1, w2), -1);
    ck_assert_int_eq(cc_tridiag_solve(4, bottom, e, b, x, w1, w2), -1);
    double mid_row[3] = {1, 2, 1}; /* [[1,1,0],[1,2,1],[0,1,1]] is singular */
    ck_assert_int_eq(cc_tridiag_solve(3, mid_row, em, b, x, w1, w2), -1);
    ck_assert_int_eq(cc_tridiag_solve(3, middle, (double[]){0, 0}, b, x, w1, w2), 0);
    ck_assert(fabs(x[1] - 2) < 1e-15);
}
END_TEST

static Suite *equilibrium_suite(void)
{
    Suite *s = suite_create("equilibrium");
    TCase *tc = tcase_create("solve");
    tcase_add_loop_test(tc, test_open_chain_matches_dense, 0, 6);
    tcase_add_loop_test(tc, test_closed_ring_matches_dense, 0, 5);
    tcase_add_loop_test(tc, test_walls_active_set, 0, 3);
    tcase_add_loop_test(tc, test_floating_cluster_keeps_mean, 0, 4);
    tcase_add_loop_test(tc, test_floating_against_wall, 0, 2);
    tcase_add_test(tc, test_derived_tension_single_cell);
    tcase_add_test(tc, test_tridiag_matches_gsl);
    tcase_add_test(tc, test_tridiag_zero_pivot);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(equilibrium_suite)
