/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The host's side of an elastic substrate (core/engine/layer.h): the
 * solver of the cells' and points' system (layer_system.h) against a dense
 * Cholesky solve of random systems of its shape;
 * the coupled equilibrium of cells and substrate points against a dense
 * solve of the same energy written here from models/MODEL.md §8.1 on its own;
 * a new adhesion placed where the substrate is, with no force; the points
 * and stiffness kept between solves against a rebuild; the force
 * balance of the substrate points; and the rigid limit. The substrate here
 * is a stand-in written for the test (a chain of springs between
 * neighbouring points and to a base), not a shipped plugin: only the host
 * is under test. */
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_linalg.h>
#include <gsl/gsl_rng.h>

#include "layer_system.h"
#include "equilibrium.h"
#include "layer.h"
#include "state.h"
#include "test_util.h"

static const cc_params params = {
    .L0 = 5, .l0 = 5, .k_cc = 1, .k = 1, .T_s = 10, .r_contr = 0.2, .F_hs = 1.5};

/* The stand-in substrate: springs `chain` / (gap + 0.1) between
 * neighbouring points, `base` to the base at each point. */
typedef struct stand_in {
    double chain, base;
} stand_in;

static void stand_in_stiffness(void *instance, size_t m, const double *a, double *diag, double *off)
{
    const stand_in *s = instance;
    for (size_t v = 0; v < m; v++)
        diag[v] = s->base;
    for (size_t v = 0; v + 1 < m; v++) {
        double c = s->chain / (a[v + 1] - a[v] + 0.1);
        off[v] = -c;
        diag[v] += c;
        diag[v + 1] += c;
    }
}

/* Between points, linear; outside, the end point's value fading over 1 um. */
static double stand_in_at(size_t m, const double *a, const double *u, double x)
{
    if (x <= a[0]) return u[0] * exp(x - a[0]);
    if (x >= a[m - 1]) return u[m - 1] * exp(a[m - 1] - x);
    size_t lo = 0, hi = m - 1;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (a[mid] <= x)
            lo = mid;
        else
            hi = mid;
    }
    double t = (x - a[lo]) / (a[hi] - a[lo]);
    return (1 - t) * u[lo] + t * u[hi];
}

static void stand_in_displacement(void *instance, size_t m, const double *a, const double *u,
                                  size_t n, const double *x, double *out)
{
    (void)instance;
    for (size_t q = 0; q < n; q++)
        out[q] = stand_in_at(m, a, u, x[q]);
}

static cc_substrate_ops stand_in_ops = {.size = sizeof(cc_substrate_ops),
                                        .layer_stiffness = stand_in_stiffness,
                                        .layer_displacement = stand_in_displacement};

/* ---- the system's solver ----------------------------------------------------- */

/* Random SPD systems of the layer's shape (layer_system.h): n cells in a
 * chain, m points in a chain, random couplings sorted by point with
 * repeated pairs, each cell's points scattered over `reach` points around
 * its place (a wide reach: many cells open at once, the front's ring grows),
 * some cells with no point; against GSL's dense Cholesky. */
START_TEST(test_system_matches_dense)
{
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 11 + (unsigned long)_i);
    size_t n = 1 + 9 * (size_t)_i, m = 1 + 30 * (size_t)_i, N = n + m;
    size_t reach = _i % 2 ? 4 : 1 + m / 2;
    size_t cap = 8 * n + 1, count = 0;
    size_t *cp = malloc(cap * sizeof *cp), *cc = malloc(cap * sizeof *cc);
    double *cv = malloc(cap * sizeof *cv);
    gsl_matrix *M = gsl_matrix_calloc(N, N); /* points 0..m-1, then cells */
    for (size_t c = 0; c < n; c++) {
        if (c + 1 < n) {
            double v = -0.2 - gsl_rng_uniform(rng);
            gsl_matrix_set(M, m + c, m + c + 1, v);
            gsl_matrix_set(M, m + c + 1, m + c, v);
        }
        if (gsl_rng_uniform(rng) < 0.15) continue; /* a cell with no point */
        if ((c == 0 && _i % 2 == 0) || (c + 1 == n && n > 1 && _i % 3 == 1))
            continue; /* the first or the last cell with no point */
        size_t centre = m * c / n, k = 1 + gsl_rng_uniform_int(rng, 7);
        for (size_t q = 0; q < k; q++) {
            long v = (long)centre + (long)gsl_rng_uniform_int(rng, 2 * reach + 1) - (long)reach;
            v = v < 0 ? 0 : v >= (long)m ? (long)m - 1 : v;
            double val = -0.1 - gsl_rng_uniform(rng);
            cp[count] = (size_t)v;
            cc[count] = c;
            cv[count++] = val;
            if (q == 0 && gsl_rng_uniform(rng) < 0.3) { /* the same pair twice */
                cp[count] = (size_t)v;
                cc[count] = c;
                cv[count++] = val;
                val *= 2;
            }
            double old = gsl_matrix_get(M, (size_t)v, m + c);
            gsl_matrix_set(M, (size_t)v, m + c, old + val);
            gsl_matrix_set(M, m + c, (size_t)v, old + val);
        }
    }
    /* sorted by point (insertion sort keeps pairs' order within a point) */
    for (size_t i = 1; i < count; i++)
        for (size_t k = i; k > 0 && cp[k - 1] > cp[k]; k--) {
            size_t tp = cp[k], tc = cc[k];
            double tv = cv[k];
            cp[k] = cp[k - 1], cc[k] = cc[k - 1], cv[k] = cv[k - 1];
            cp[k - 1] = tp, cc[k - 1] = tc, cv[k - 1] = tv;
        }
    double *point_off = malloc(m * sizeof *point_off), *off = malloc(n * sizeof *off);
    for (size_t v = 0; v + 1 < m; v++) {
        point_off[v] = -0.5 * gsl_rng_uniform(rng);
        gsl_matrix_set(M, v, v + 1, point_off[v]);
        gsl_matrix_set(M, v + 1, v, point_off[v]);
    }
    for (size_t c = 0; c + 1 < n; c++)
        off[c] = gsl_matrix_get(M, m + c, m + c + 1);
    /* diagonally dominant */
    double *d = malloc(N * sizeof *d), *b = malloc(N * sizeof *b), *y = malloc(N * sizeof *y);
    gsl_vector *rhs = gsl_vector_alloc(N);
    for (size_t r = 0; r < N; r++) {
        double row = 0;
        for (size_t c = 0; c < N; c++)
            row += fabs(gsl_matrix_get(M, r, c));
        d[r] = row + 0.01 + gsl_rng_uniform(rng);
        gsl_matrix_set(M, r, r, d[r]);
        b[r] = gsl_rng_uniform(rng) * 10 - 5;
        gsl_vector_set(rhs, r, b[r]);
    }
    gsl_linalg_cholesky_decomp1(M);
    gsl_linalg_cholesky_svx(M, rhs);
    cc_layer_system sys = {0};
    for (int again = 0; again < 2; again++) { /* a fresh work, then the same one reused */
        ck_assert_int_eq(cc_layer_system_solve(&sys, n, d + m, off, b + m, m, d, point_off, b,
                                               count, cp, cc, cv, y + m, y),
                         CC_LAYER_SYSTEM_OK);
        for (size_t r = 0; r < N; r++)
            ck_assert_msg(fabs(y[r] - gsl_vector_get(rhs, r)) < 1e-12 * (1 + fabs(y[r])),
                          "solve %d, unknown %zu: %.17g against %.17g", again, r, y[r],
                          gsl_vector_get(rhs, r));
    }
    cc_layer_system_free(&sys);
    gsl_matrix_free(M);
    gsl_vector_free(rhs);
    free(cp);
    free(cc);
    free(cv);
    free(point_off);
    free(off);
    free(d);
    free(b);
    free(y);
    gsl_rng_free(rng);
}
END_TEST

/* An indefinite system is refused at its pivot: one point, one cell,
 * [[1, 2], [2, 1]]. */
START_TEST(test_system_refuses_indefinite)
{
    size_t point = 0, cell = 0;
    double one = 1, two = 2, zero = 0, x, u;
    cc_layer_system sys = {0};
    ck_assert_int_eq(cc_layer_system_solve(&sys, 1, &one, &zero, &zero, 1, &one, &zero, &zero, 1,
                                           &point, &cell, &two, &x, &u),
                     CC_LAYER_SYSTEM_INDEFINITE);
    cc_layer_system_free(&sys);
}
END_TEST

/* ---- the coupled equilibrium ------------------------------------------------- */

/* A random cluster on the stand-in substrate: anchors scattered near each
 * cell (within `scatter` um: wide enough, the anchors of neighbours
 * interleave), already placed (not pending), the substrate displaced by u, and one
 * pair of adhesions of cell 0 sharing an anchor (one substrate point). */
static void random_state(cc_state *st, gsl_rng *rng, size_t n, double scatter, stand_in *sub)
{
    size_t A = 18;
    ck_assert_int_eq(cc_state_init(st, n, A), 0);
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
            size_t a = j * A + i;
            st->r[a] = 2 * gsl_rng_uniform(rng) - 1;
            st->anchor[a] =
                st->x[j] + st->p[j] * st->L[j] * st->r[a] + scatter * (gsl_rng_uniform(rng) - 0.5);
            st->u[a] = 0.1 * (gsl_rng_uniform(rng) - 0.5);
            st->s[a] = st->anchor[a] + st->u[a];
            st->att[a] = gsl_rng_uniform(rng) < 0.6;
        }
    }
    st->att[0] = st->att[1] = 1;
    st->anchor[1] = st->anchor[0];
    st->u[1] = st->u[0];
    st->s[1] = st->s[0];
    cc_sums_refresh_all(st);
    sub->chain = 0.5 + gsl_rng_uniform(rng);
    sub->base = 0.05 + 0.2 * gsl_rng_uniform(rng);
    st->layer = (cc_layer_slot){.ops = &stand_in_ops, .instance = sub};
}

/* The substrate points of the state's attached adhesions, as the reference
 * sees them: the distinct anchors, sorted (the state has one exact pair). */
typedef struct points {
    size_t m;
    double a[4096];
} points;

static int by_value(const void *p, const void *q)
{
    double x = *(const double *)p, y = *(const double *)q;
    return (x > y) - (x < y);
}

static void reference_points(const cc_state *st, points *P)
{
    size_t A = st->A;
    P->m = 0;
    for (size_t a = 0; a < st->n * A; a++)
        if (st->att[a]) P->a[P->m++] = st->anchor[a];
    qsort(P->a, P->m, sizeof(double), by_value);
    size_t m = 0;
    for (size_t v = 0; v < P->m; v++)
        if (m == 0 || P->a[v] != P->a[m - 1]) P->a[m++] = P->a[v];
    P->m = m;
}

static size_t point_of(const points *P, double anchor)
{
    for (size_t v = 0; v < P->m; v++)
        if (P->a[v] == anchor) return v;
    ck_abort_msg("anchor %g is not a point", anchor);
    return 0;
}

/* The net forces on the unknowns y = (x_0 .. x_{n-1}, u_0 .. u_{m-1}),
 * from models/MODEL.md §2 and §8.1: on cell j its adhesions and springs, on
 * point v minus its adhesions' forces and the substrate's own -K u. */
static void reference_forces(const cc_state *st, const stand_in *sub, const points *P,
                             const double *y, double *F)
{
    size_t n = st->n, A = st->A, m = P->m;
    const double *x = y, *u = y + n;
    for (size_t q = 0; q < n + m; q++)
        F[q] = 0;
    for (size_t j = 0; j < n; j++) {
        for (size_t i = 0; i < A; i++) {
            size_t a = j * A + i;
            if (!st->att[a]) continue;
            size_t v = point_of(P, st->anchor[a]);
            double f = st->k[j] * (st->anchor[a] + u[v] - (x[j] + st->p[j] * st->L[j] * st->r[a]));
            F[j] += f;
            F[n + v] -= f;
        }
        if (j + 1 < n) {
            double t = params.k_cc * ((x[j + 1] - st->L[j + 1]) - (x[j] + st->L[j]) - params.l0);
            F[j] += t;
            F[j + 1] -= t;
        }
    }
    for (size_t v = 0; v < m; v++) {
        F[n + v] -= sub->base * u[v];
        if (v + 1 < m) {
            double c = sub->chain / (P->a[v + 1] - P->a[v] + 0.1);
            F[n + v] -= c * (u[v] - u[v + 1]);
            F[n + v + 1] -= c * (u[v + 1] - u[v]);
        }
    }
}

/* Solve F(y) = 0 densely: probe the affine forces about y0 = (x, 0). */
static void reference_solve(const cc_state *st, const stand_in *sub, const points *P, double *y)
{
    size_t N = st->n + P->m;
    double *probe = calloc(N, sizeof *probe), *F0 = malloc(N * sizeof *F0),
           *F = malloc(N * sizeof *F);
    for (size_t j = 0; j < st->n; j++)
        probe[j] = st->x[j];
    reference_forces(st, sub, P, probe, F0);
    gsl_matrix *M = gsl_matrix_alloc(N, N);
    for (size_t c = 0; c < N; c++) {
        probe[c] += 1;
        reference_forces(st, sub, P, probe, F);
        for (size_t r = 0; r < N; r++)
            gsl_matrix_set(M, r, c, F0[r] - F[r]);
        probe[c] -= 1;
    }
    gsl_vector_view b = gsl_vector_view_array(F0, N);
    gsl_vector *dy = gsl_vector_alloc(N);
    gsl_permutation *perm = gsl_permutation_alloc(N);
    int sign;
    gsl_linalg_LU_decomp(M, perm, &sign);
    gsl_linalg_LU_solve(M, perm, &b.vector, dy);
    for (size_t q = 0; q < N; q++)
        y[q] = probe[q] + gsl_vector_get(dy, q);
    gsl_permutation_free(perm);
    gsl_vector_free(dy);
    gsl_matrix_free(M);
    free(probe);
    free(F0);
    free(F);
}

START_TEST(test_coupled_matches_dense)
{
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 101 + (unsigned long)_i);
    cc_state st;
    stand_in sub;
    random_state(&st, rng, 1 + 7 * (size_t)_i, _i % 2 ? 8 : 1, &sub);
    points P;
    reference_points(&st, &P);
    double *y = malloc((st.n + P.m) * sizeof *y);
    reference_solve(&st, &sub, &P, y);
    cc_eq_work w = {0};
    cc_error err = {{0}};
    ck_assert_msg(cc_equilibrate(&st, &params, &w, &err) == 0, "%s", err.message);
    double size = 1;
    for (size_t q = 0; q < st.n + P.m; q++)
        size = fmax(size, fabs(y[q]));
    for (size_t j = 0; j < st.n; j++)
        ck_assert_msg(fabs(st.x[j] - y[j]) < 1e-9 * size, "cell %zu: %.15g against %.15g", j,
                      st.x[j], y[j]);
    /* every attached adhesion: u of its point, and s = anchor + u */
    for (size_t a = 0; a < st.n * st.A; a++) {
        if (!st.att[a]) continue;
        double u = y[st.n + point_of(&P, st.anchor[a])];
        ck_assert_msg(fabs(st.u[a] - u) < 1e-9 * size, "adhesion %zu: u %.15g against %.15g", a,
                      st.u[a], u);
        ck_assert(st.s[a] == st.anchor[a] + st.u[a]);
    }
    /* the balance the invariant checker reads: cells and points */
    double worst, scale;
    ck_assert_int_eq(cc_layer_balance(&st, &worst, &scale), 0);
    ck_assert_msg(worst < 1e-9 * fmax(1, scale), "points: %g of %g", worst, scale);
    for (size_t j = 0; j < st.n; j++) {
        double net = cc_net_force(&st, &params, j, &scale);
        ck_assert_msg(fabs(net) < 1e-9 * fmax(1, scale), "cell %zu: %g of %g", j, net, scale);
    }
    /* and the balance check notices a point out of balance */
    size_t a = st.order[0];
    st.u[a] += 0.1;
    st.s[a] += 0.1;
    ck_assert_int_eq(cc_layer_balance(&st, &worst, &scale), 0);
    ck_assert(worst > 1e-3);
    free(y);
    cc_eq_work_free(&w);
    cc_state_free(&st);
    gsl_rng_free(rng);
}
END_TEST

/* A new adhesion is anchored where the substrate is, with no force: its
 * anchor a solves a + u(a) = s on the field of the equilibrium before. */
START_TEST(test_pending_anchor_placed_with_no_force)
{
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 7);
    cc_state st;
    stand_in sub;
    random_state(&st, rng, 6, 1, &sub);
    cc_eq_work w = {0};
    cc_error err = {{0}};
    ck_assert_msg(cc_equilibrate(&st, &params, &w, &err) == 0, "%s", err.message);
    /* The field after the first solve, as the reference sees it. */
    points P;
    reference_points(&st, &P);
    double *u_field = malloc(P.m * sizeof *u_field);
    for (size_t a = 0; a < st.n * st.A; a++)
        if (st.att[a]) u_field[point_of(&P, st.anchor[a])] = st.u[a];
    /* Attach two detached adhesions of cell 2 where the cell is now. */
    size_t A = st.A, j = 2, placed[2], count = 0;
    for (size_t i = 0; i < A && count < 2; i++) {
        size_t a = j * A + i;
        if (st.att[a]) continue;
        st.att[a] = 1;
        st.s[a] = st.x[j] + st.p[j] * st.L[j] * st.r[a];
        st.anchor[a] = NAN;
        placed[count++] = a;
    }
    ck_assert_uint_eq(count, 2);
    cc_sums_refresh_all(&st);
    double target[2] = {st.s[placed[0]], st.s[placed[1]]};
    ck_assert_msg(cc_equilibrate(&st, &params, &w, &err) == 0, "%s", err.message);
    for (int q = 0; q < 2; q++) {
        double a = st.anchor[placed[q]];
        ck_assert(isfinite(a));
        double shift = stand_in_at(P.m, P.a, u_field, a);
        ck_assert_msg(fabs(a + shift - target[q]) < 1e-11, "anchor %.15g + u %.15g != %.15g", a,
                      shift, target[q]);
    }
    free(u_field);
    cc_eq_work_free(&w);
    cc_state_free(&st);
    gsl_rng_free(rng);
}
END_TEST

/* A stiff substrate is the rigid one: the midpoints converge to the rigid
 * solve's, at the rate the substrate's compliance sets. */
/* cc_layer_sorted_slots gives the placed anchors' slots sorted by anchor,
 * ties by slot, as a qsort of them does; and NULL once the state is no
 * longer the list's (one adhesion let go, or pending). */
typedef struct slot_key {
    double anchor;
    size_t slot;
} slot_key;

static int by_anchor_then_slot(const void *p, const void *q)
{
    const slot_key *x = p, *y = q;
    if (x->anchor != y->anchor) return x->anchor < y->anchor ? -1 : 1;
    return (x->slot > y->slot) - (x->slot < y->slot);
}

static void check_sorted_slots(cc_state *st, const cc_layer_work *w)
{
    size_t slots = st->n * st->A, placed = 0, count = 0, some = slots;
    slot_key *key = malloc((slots + 1) * sizeof *key);
    for (size_t a = 0; a < slots; a++)
        if (st->att[a] && st->anchor[a] == st->anchor[a]) {
            key[placed++] = (slot_key){st->anchor[a], a};
            some = a;
        }
    qsort(key, placed, sizeof *key, by_anchor_then_slot);
    const size_t *sorted = cc_layer_sorted_slots(st, w, &count);
    ck_assert_msg(sorted != NULL, "the list after a solve is the state's");
    ck_assert_uint_eq(count, placed);
    for (size_t t = 0; t < placed; t++)
        ck_assert_uint_eq(sorted[t], key[t].slot);
    if (some < slots) {
        st->att[some] = 0; /* lets go: the list is not the state's */
        ck_assert(cc_layer_sorted_slots(st, w, &count) == NULL);
        st->att[some] = 1;
        double anchor = st->anchor[some];
        st->anchor[some] = NAN; /* pending again */
        ck_assert(cc_layer_sorted_slots(st, w, &count) == NULL);
        st->anchor[some] = anchor;
        ck_assert(cc_layer_sorted_slots(st, w, &count) == sorted);
    }
    free(key);
}

/* The points and stiffness kept from one solve to the next (updated where
 * adhesions let go and where new ones joined) give, bit for bit, what a
 * rebuild from the state gives: two copies of a cluster see the same
 * detachments and attachments, one keeping its work, the other forgetting
 * it after every solve and rebuilding the field from the state, as a run
 * resumed from a checkpoint does. */
START_TEST(test_kept_points_match_rebuild)
{
    gsl_rng *rng[2] = {gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_alloc(gsl_rng_mt19937)};
    cc_state st[2];
    stand_in sub[2];
    cc_eq_work w[2] = {{0}, {0}};
    cc_error err = {{0}};
    for (int c = 0; c < 2; c++) {
        gsl_rng_set(rng[c], 41 + (unsigned long)_i);
        random_state(&st[c], rng[c], 3 + 4 * (size_t)_i, _i % 2 ? 8 : 1, &sub[c]);
        sub[c].chain *= 100; /* a stiff, smooth layer: every new anchor settles */
        sub[c].base *= 100;
        ck_assert_msg(cc_equilibrate(&st[c], &params, &w[c], &err) == 0, "%s", err.message);
    }
    size_t slots = st[0].n * st[0].A, changed = 0;
    for (int round = 0; round < 30; round++) {
        for (int c = 0; c < 2; c++) {
            for (size_t a = 0; a < slots; a++) {
                double coin = gsl_rng_uniform(rng[c]), place = gsl_rng_uniform(rng[c]);
                size_t j = a / st[c].A;
                if (st[c].att[a] && coin < 0.15) { /* lets go */
                    st[c].att[a] = 0;
                    st[c].anchor[a] = NAN;
                    st[c].u[a] = 0;
                    changed += c == 0;
                } else if (!st[c].att[a] && coin < 0.25) { /* attaches: pending */
                    st[c].att[a] = 1;
                    st[c].anchor[a] = NAN;
                    st[c].u[a] = 0;
                    st[c].s[a] = st[c].x[j] + (2 * place - 1) * st[c].L[j];
                    changed += c == 0;
                }
            }
            cc_sums_refresh_all(&st[c]);
            ck_assert_msg(cc_equilibrate(&st[c], &params, &w[c], &err) == 0, "%s", err.message);
            if (c == 1) { /* as a resumed run: the field rebuilt from the state */
                cc_layer_forget_field(&w[c].layer);
                ck_assert_int_eq(cc_layer_field(&st[c], &w[c].layer), 0);
            }
        }
        for (size_t j = 0; j < st[0].n; j++)
            ck_assert_msg(st[0].x[j] == st[1].x[j], "round %d, cell %zu: %.17g against %.17g",
                          round, j, st[0].x[j], st[1].x[j]);
        for (size_t a = 0; a < slots; a++) {
            if (!st[0].att[a]) continue;
            ck_assert(st[0].anchor[a] == st[1].anchor[a]);
            ck_assert_msg(st[0].u[a] == st[1].u[a], "round %d, adhesion %zu: %.17g against %.17g",
                          round, a, st[0].u[a], st[1].u[a]);
        }
        for (int c = 0; c < 2; c++) /* kept, and rebuilt from the state */
            check_sorted_slots(&st[c], &w[c].layer);
    }
    ck_assert(changed > 30);
    for (int c = 0; c < 2; c++) {
        cc_eq_work_free(&w[c]);
        cc_state_free(&st[c]);
        gsl_rng_free(rng[c]);
    }
}
END_TEST

START_TEST(test_stiff_substrate_is_rigid)
{
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 3);
    cc_state st, rigid;
    stand_in sub;
    random_state(&st, rng, 12, 1, &sub);
    for (size_t a = 0; a < st.n * st.A; a++) { /* at rest: s = anchor */
        st.u[a] = 0;
        st.s[a] = st.anchor[a];
    }
    cc_sums_refresh_all(&st);
    ck_assert_int_eq(cc_state_init(&rigid, st.n, st.A), 0);
    for (size_t j = 0; j < st.n; j++) {
        rigid.x[j] = st.x[j], rigid.L[j] = st.L[j], rigid.p[j] = st.p[j], rigid.k[j] = st.k[j];
        rigid.F_d[j] = st.F_d[j], rigid.id[j] = st.id[j];
    }
    for (size_t a = 0; a < st.n * st.A; a++)
        rigid.r[a] = st.r[a], rigid.s[a] = st.s[a], rigid.att[a] = st.att[a];
    cc_sums_refresh_all(&rigid);
    cc_eq_work w = {0}, wr = {0};
    cc_error err = {{0}};
    ck_assert(cc_equilibrate(&rigid, &params, &wr, &err) == 0);
    double *x0 = malloc(st.n * sizeof *x0);
    for (size_t j = 0; j < st.n; j++)
        x0[j] = st.x[j];
    double last = HUGE_VAL;
    for (double stiff = 1e2; stiff <= 1e8; stiff *= 100) {
        sub.base = stiff;
        sub.chain = stiff;
        for (size_t j = 0; j < st.n; j++) /* the same start each time */
            st.x[j] = x0[j];
        for (size_t a = 0; a < st.n * st.A; a++)
            st.u[a] = 0, st.s[a] = st.anchor[a];
        cc_sums_refresh_all(&st);
        cc_layer_forget_field(&w.layer);
        ck_assert_msg(cc_equilibrate(&st, &params, &w, &err) == 0, "%s", err.message);
        double diff = 0;
        for (size_t j = 0; j < st.n; j++)
            diff = fmax(diff, fabs(st.x[j] - rigid.x[j]));
        /* compliance 1/stiff: each factor 100 takes the difference down ~100 */
        ck_assert_msg(diff < last / 30, "stiffness %g: %g after %g", stiff, diff, last);
        last = diff;
    }
    ck_assert(last < 1e-6);
    free(x0);
    cc_eq_work_free(&w);
    cc_eq_work_free(&wr);
    cc_state_free(&st);
    cc_state_free(&rigid);
    gsl_rng_free(rng);
}
END_TEST

static Suite *layer_suite(void)
{
    Suite *s = suite_create("layer");
    TCase *tc = tcase_create("solve");
    tcase_add_loop_test(tc, test_system_matches_dense, 0, 8);
    tcase_add_test(tc, test_system_refuses_indefinite);
    tcase_add_loop_test(tc, test_coupled_matches_dense, 0, 5);
    tcase_add_test(tc, test_pending_anchor_placed_with_no_force);
    tcase_add_test(tc, test_stiff_substrate_is_rigid);
    tcase_add_loop_test(tc, test_kept_points_match_rebuild, 0, 4);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(layer_suite)
