/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Whole samples against models/MODEL.md: bit-identical reproducibility per (seed,
 * sample), a 50-cell cluster with division under the invariant checker, the
 * single-cell speed v1 and cycle time T_cycle against an analytic limit, and
 * two cells head on flipping. Measured values go to stderr. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sim.h"
#include "sim_util.h"
#include "test_util.h"
#include "truncnorm.h"

/* Two states are bit-identical: every cell and adhesion array. */
static int same_state(const cc_state *a, const cc_state *b)
{
    if (a->n != b->n || a->A != b->A || a->next_id != b->next_id) return 0;
    size_t n = a->n, A = a->A;
#define SAME(f, count) (memcmp(a->f, b->f, (count) * sizeof *a->f) == 0)
    return SAME(x, n) && SAME(L, n) && SAME(p, n) && SAME(id, n) && SAME(parent, n) &&
           SAME(tension, n) && SAME(head_force, n) && SAME(attached, n) && SAME(r, n * A) &&
           SAME(s, n * A) && SAME(att, n * A);
#undef SAME
}

/* Same model, seed and sample: the same state, bit for bit, also when two
 * samples are stepped interleaved (no hidden shared state); another sample
 * or seed: a different one. */
START_TEST(test_reproducible)
{
    const char *sets[] = {"cells.count=12", "mechanisms.division.plugin=tension_threshold"};
    cc_test_model tm;
    cc_test_model_load(&tm, "cluster50_random", sets, 2);
    long steps = 1500;
    cc_sim *a = cc_test_sim(&tm, 7, 3, 0);
    cc_test_run(a, steps);
    cc_sim *b = cc_test_sim(&tm, 7, 3, 0), *other = cc_test_sim(&tm, 7, 4, 0);
    for (long s = 0; s < steps; s++) {
        cc_test_run(other, 1);
        cc_test_run(b, 1);
    }
    cc_sim *seed = cc_test_sim(&tm, 8, 3, 0);
    cc_test_run(seed, steps);
    ck_assert(same_state(&a->st, &b->st));
    ck_assert(!same_state(&a->st, &other->st));
    ck_assert(!same_state(&a->st, &seed->st));
    cc_sample_summary sa, sb;
    cc_sim_summary(a, &sa);
    cc_sim_summary(b, &sb);
    ck_assert_int_eq(sa.protrusions, sb.protrusions);
    ck_assert_int_eq(sa.flips, sb.flips);
    ck_assert_int_eq(sa.divisions, sb.divisions);
    ck_assert(sa.protrusions > 0);
    cc_sim_free(a);
    cc_sim_free(b);
    cc_sim_free(other);
    cc_sim_free(seed);
    cc_test_model_free(&tm);
}
END_TEST

/* The paper's 50-cell cluster with division by tension threshold (the
 * paper's T_div = 0.99 T_s, and T_div = 5 nN for many divisions), 4000
 * steps under --check-invariants (force balance, order, no overlap, lengths
 * within [floor, L0], finite values after every stage): no violation, cells
 * really divided, and the count adds up. */
START_TEST(test_cluster_with_division_invariants)
{
    const char *sets[] = {"mechanisms.division.plugin=tension_threshold",
                          _i ? "mechanisms.division.T_div=5" : "mechanisms.division.T_div=9.9"};
    cc_test_model tm;
    cc_test_model_load(&tm, "cluster50_random", sets, 2);
    cc_sim *sim = cc_test_sim(&tm, 1, 0, 1);
    cc_test_run(sim, 4000);
    cc_sample_summary s;
    cc_sim_summary(sim, &s);
    fprintf(stderr,
            "cluster50 + division (T_div %g), 4000 steps: %ld divisions, %ld flips, %ld cells\n",
            _i ? 5.0 : 9.9, s.divisions, s.flips, s.cells_final);
    ck_assert_int_gt(s.divisions, 0);
    ck_assert_int_eq(s.cells_final, 50 + s.divisions);
    ck_assert_int_eq((long)sim->st.n, s.cells_final);
    /* ids unique, parents known */
    for (size_t j = 0; j < sim->st.n; j++) {
        ck_assert_int_lt(sim->st.id[j], sim->st.next_id);
        ck_assert_int_lt(sim->st.parent[j], sim->st.id[j]);
        for (size_t k = j + 1; k < sim->st.n; k++)
            ck_assert_int_ne(sim->st.id[j], sim->st.id[k]);
    }
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* A ring (models/MODEL.md §7). By close_step: it closes at the start of that step
 * (the event carries t = close_step dt) with the circumference that puts the
 * closing spring at rest in the state the step started from. By a given
 * circumference: it closes in exactly the first step that starts with a seam
 * gap (a_0 + C) - b_{N-1} <= l0, and while open no front crosses the seam.
 * Then it runs on closed, with division, under the invariant checker. */
START_TEST(test_ring_closure)
{
    const char *sets[] = {"cells.count=20", "mechanisms.boundary.plugin=ring",
                          _i ? "mechanisms.boundary.circumference=301"
                             : "mechanisms.boundary.close_step=150",
                          "mechanisms.division.plugin=tension_threshold", "params.T_div=5"};
    cc_test_model tm;
    cc_test_model_load(&tm, "cluster50_random", sets, 5);
    cc_sim *sim = cc_test_sim(&tm, 2, 0, 1);
    cc_state *st = &sim->st;
    double l0 = sim->P->l0;
    long closed_at = -1;
    for (long s = 0; s < 3000; s++) {
        int was_closed = st->boundary.shape.closed;
        double a0 = cc_left_end(st, 0), b_last = cc_right_end(st, st->n - 1);
        double gap = _i ? a0 + 301 - b_last : NAN;
        cc_test_run(sim, 1);
        int event = 0;
        for (size_t e = 0; e < sim->n_events; e++)
            if (sim->events[e].kind == CC_EVENT_RING_CLOSURE) {
                event = 1;
                ck_assert_double_eq_tol(sim->events[e].time, (double)s * sim->dt, 1e-12);
            }
        ck_assert_int_eq(event, !was_closed && st->boundary.shape.closed);
        if (was_closed) continue;
        if (_i) {
            ck_assert_int_eq(st->boundary.shape.closed, gap <= l0);
            if (!st->boundary.shape.closed)
                ck_assert_double_le(cc_right_end(st, st->n - 1), cc_left_end(st, 0) + 301 + 1e-9);
        } else {
            ck_assert_int_eq(st->boundary.shape.closed, s >= 150);
            if (st->boundary.shape.closed)
                ck_assert_double_eq_tol(st->boundary.shape.period, b_last + l0 - a0, 1e-9);
        }
        if (st->boundary.shape.closed) closed_at = s;
    }
    fprintf(stderr, "ring (%s): closed at step %ld, %ld divisions, %zu cells\n",
            _i ? "C = 301" : "close_step 150", closed_at, sim->totals.divisions, st->n);
    ck_assert_int_ge(closed_at, 0);
    ck_assert(st->boundary.shape.closed);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* Walls (models/MODEL.md §6-7): placed touching the outer ends at t = 0, here
 * over a pre-confined cluster (spacing 12 < 2 L0 + l0, so the springs start
 * compressed and the outer cells press into the walls); removed at the start
 * of step release_step, with the event at t = release_step dt. While present,
 * a wall's force is one-sided and no cell goes deeper than the compression
 * the cluster can carry; invariants hold throughout. */
START_TEST(test_walls_release)
{
    const char *sets[] = {"cells.count=10", "cells.spacing=12", "mechanisms.boundary.plugin=walls",
                          "mechanisms.boundary.release_step=200"};
    cc_test_model tm;
    cc_test_model_load(&tm, "cluster50_random", sets, 4);
    cc_sim *sim = cc_test_sim(&tm, 4, 0, 1);
    cc_state *st = &sim->st;
    /* the walls' shape: where they stand, and a front stopping F_hs / k_w
     * deep in them */
    const cc_boundary_shape *shape = &st->boundary.shape;
    double half = 0.5 * 9 * 12 + 5, depth = sim->P->F_hs / 10;
    ck_assert_double_eq_tol(shape->left, -half, 1e-12);
    ck_assert_double_eq_tol(shape->right, half, 1e-12);
    ck_assert_double_eq_tol(shape->protrude_left, -half - depth, 1e-12);
    ck_assert_double_eq_tol(shape->protrude_right, half + depth, 1e-12);
    /* pre-confined: the equilibrium presses the outer cells into the walls */
    double left, right;
    cc_boundary_end_forces(st, &left, &right);
    ck_assert_double_gt(left, 0);
    ck_assert_double_lt(right, 0);
    for (long s = 0; s < 400; s++) {
        cc_test_run(sim, 1);
        int released = 0;
        for (size_t e = 0; e < sim->n_events; e++)
            if (sim->events[e].kind == CC_EVENT_WALL_RELEASE) {
                released = 1;
                ck_assert_double_eq_tol(sim->events[e].time, (double)s * sim->dt, 1e-12);
            }
        ck_assert_int_eq(released, s == 200);
        ck_assert_int_eq(isfinite(shape->left), s < 200);
        ck_assert_int_eq(isfinite(shape->right), s < 200);
        cc_boundary_end_forces(st, &left, &right);
        if (s < 200) {
            ck_assert_double_ge(left, 0);
            ck_assert_double_le(right, 0);
        } else {
            ck_assert_double_eq(left, 0);
            ck_assert_double_eq(right, 0);
        }
    }
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* A stiffness gradient (models/MODEL.md §8): k_j = max(k_min, k_0 + slope x_j) at
 * each cell's midpoint at the start of each step (lagged), so after a step a
 * cell carries the value of where it was when the step began (daughters
 * from the next step on). */
START_TEST(test_substrate_lagged)
{
    const char *sets[] = {"cells.count=10", "mechanisms.substrate.plugin=gradient_k",
                          "mechanisms.substrate.slope=0.004",
                          "mechanisms.division.plugin=tension_threshold", "params.T_div=3"};
    cc_test_model tm;
    cc_test_model_load(&tm, "cluster50_random", sets, 5);
    cc_sim *sim = cc_test_sim(&tm, 6, 0, 1);
    cc_state *st = &sim->st;
    double x[256];
    long id[256], born = 0;
    for (long s = 0; s < 3000; s++) {
        size_t n = st->n;
        long next_id = st->next_id;
        ck_assert_uint_lt(n, 256);
        for (size_t j = 0; j < n; j++) {
            x[j] = st->x[j];
            id[j] = st->id[j];
        }
        cc_test_run(sim, 1);
        for (size_t j = 0; j < st->n; j++) {
            if (st->id[j] >= next_id) { /* born in this step */
                born++;
                continue;
            }
            size_t k = 0;
            while (k < n && id[k] != st->id[j])
                k++;
            ck_assert_uint_lt(k, n);
            ck_assert_double_eq_tol(st->k[j], fmax(0.2, 0.4 + 0.004 * x[k]), 1e-15);
        }
    }
    ck_assert_int_gt(born, 0);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* Run one free cell and measure, between its first protrusion after the
 * 10 min transient and its last one, the displacement over time (v1, along
 * the polarity) and the mean time between protrusions (T_cycle) over the
 * whole run. Measuring between protrusions takes whole cycles only. *waits
 * counts the steps inside those cycles in which the cell had no attached
 * adhesion at the start of stage 1 (so it waited); the attached count after
 * a step is that stage's input in the next one (free, uniform: nothing
 * happens at a step's start). */
typedef struct single_measure {
    double v1, t_cycle;
    long cycles, waits;
} single_measure;

static single_measure measure_single(cc_sim *sim, long steps)
{
    double t0 = NAN, x0 = NAN, t1 = NAN, x1 = NAN, last = NAN, sum = 0;
    long cycles = 0, waits = 0, waits_now = 0;
    int p = sim->st.p[0];
    for (long s = 0; s < steps; s++) {
        waits_now += sim->st.attached[0] == 0;
        cc_test_run(sim, 1);
        ck_assert_int_eq(sim->st.p[0], p);
        int protruded = 0;
        for (size_t e = 0; e < sim->n_events; e++)
            protruded |= sim->events[e].kind == CC_EVENT_PROTRUSION;
        if (!protruded) continue;
        if (!isnan(last)) {
            sum += sim->time - last;
            cycles++;
            waits += waits_now;
        }
        waits_now = 0;
        last = sim->time;
        if (sim->time >= 10 && isnan(t0)) {
            t0 = sim->time;
            x0 = sim->st.x[0];
        }
        t1 = sim->time;
        x1 = sim->st.x[0];
    }
    ck_assert(t1 > t0);
    return (single_measure){.v1 = p * (x1 - x0) / (t1 - t0),
                            .t_cycle = sum / (double)cycles,
                            .cycles = cycles,
                            .waits = waits};
}

/* v1 and T_cycle in a limit where both are analytic. With K dt = 1 (K =
 * 100/min) and the linear form, every adhesion detaches and reattaches at
 * rest in every step, so at each stage start the cell carries no force: T =
 * 0, f(T) = v_f, g = 1. A contraction by delta then moves the midpoint, at
 * equilibrium of anchors s_i = z_i, by p rbar delta, rbar the mean ratio of
 * the cycle's 18 adhesions. With v_f = 4.5, dt = 0.01 the cell reaches the
 * floor 4 at step n = ceil(1 / 0.045) = 23 (22 x 0.045 = 0.99 < 1, so no
 * rounding tie), so T_cycle = 23 dt = 0.23 min exactly. In step n the back
 * end goes to the r = -1 adhesion at x_{n-1} - p 4 and the front 10 ahead:
 * x jumps by p (L0 - floor) = p 1. A cycle moves the cell by
 * D = 0.99 rbar + 1 along p, and v1 = (1 + 0.99 E[rbar]) / 0.23, E[rbar]
 * = (sum of the Eq 3 truncated-normal means + (-1) + 1) / 18. */
START_TEST(test_single_cell_analytic_limit)
{
    int p = _i ? -1 : 1;
    const char *sets[] = {"params.K=100", "params.v_f=4.5",
                          p > 0 ? "cells.polarity=all_right" : "cells.polarity=all_left"};
    cc_test_model tm;
    cc_test_model_load(&tm, "single_cell", sets, 3);
    const cc_params *P = &tm.model.params;
    double rsum = 0;
    for (int i = -P->N_back + 1; i <= -1; i++) {
        double m, v;
        cc_truncnorm_moments((double)i / P->N_back, 1.0 / (4.0 * P->N_back), -1, 1, &m, &v);
        rsum += m;
    }
    for (int i = 1; i <= P->N_front - 1; i++) {
        double m, v;
        cc_truncnorm_moments((double)i / P->N_front, 1.0 / (4.0 * P->N_front), -1, 1, &m, &v);
        rsum += m;
    }
    double rbar = rsum / (P->N_back + P->N_front);
    double v_theory = (1 + 0.99 * rbar) / 0.23, t_theory = 0.23;
    double sv = 0, sv2 = 0, st = 0, st2 = 0;
    long seeds = 20;
    for (long seed = 1; seed <= seeds; seed++) {
        cc_sim *sim = cc_test_sim(&tm, (unsigned long long)seed, 0, 0);
        single_measure m = measure_single(sim, 7000);
        double v1 = m.v1, tc = m.t_cycle;
        ck_assert_int_eq(m.waits, 0);
        cc_sample_summary summary; /* the engine's own count of cycles agrees */
        cc_sim_summary(sim, &summary);
        ck_assert_double_eq_tol(summary.mean_cycle_time, 0.23, 1e-9);
        ck_assert_int_eq(summary.protrusions, m.cycles + 1);
        sv += v1;
        sv2 += v1 * v1;
        st += tc;
        st2 += tc * tc;
        cc_sim_free(sim);
    }
    double v = sv / seeds, t = st / seeds;
    double se_v = cc_test_sem(sv, sv2, seeds), se_t = cc_test_sem(st, st2, seeds);
    fprintf(stderr,
            "analytic limit p=%+d: v1 = %.5f +- %.5f (theory %.5f), T_cycle = %.6f +- %.2g "
            "(theory %.2f)\n",
            p, v, se_v, v_theory, t, se_t, t_theory);
    ck_assert_double_le(fabs(v - v_theory), 4 * se_v + 1e-9);
    ck_assert_double_le(fabs(t - t_theory), 4 * se_t + 1e-9);
    cc_test_model_free(&tm);
}
END_TEST

/* The paper's single cell (Eq 2, K = 10/min), 20 seeds, 200 min: it moves
 * along its polarity. With f(T) <= v_f a cycle lasts at least
 * ceil(1 / (v_f dt)) = 20 contracting steps; with the constant law f = v_f
 * = 4.5 exactly 23, and a cycle lasts that plus the steps in which the cell
 * had nothing attached and waited. */
START_TEST(test_single_cell_paper)
{
    const char *speed =
        _i ? "mechanisms.speed_load.plugin=constant" : "mechanisms.speed_load.plugin=linear_clutch";
    const char *sets[] = {speed, _i ? "params.v_f=4.5" : "params.v_f=5"};
    cc_test_model tm;
    cc_test_model_load(&tm, "single_cell", sets, 2);
    double sv = 0, sv2 = 0, st = 0, st2 = 0;
    long seeds = 20, waits = 0;
    for (long seed = 1; seed <= seeds; seed++) {
        cc_sim *sim = cc_test_sim(&tm, (unsigned long long)seed, 0, 0);
        single_measure m = measure_single(sim, 20000);
        double v1 = m.v1, tc = m.t_cycle;
        ck_assert_double_gt(v1, 0);
        waits += m.waits;
        /* constant law: every cycle is 23 contracting steps plus the steps
         * it waited; Eq 2: at least 20 (f <= v_f) */
        double steps_per_cycle = tc / 0.01, waited = (double)m.waits / (double)m.cycles;
        if (_i)
            ck_assert_double_eq_tol(steps_per_cycle, 23 + waited, 1e-6);
        else
            ck_assert_double_ge(steps_per_cycle, 20 + waited - 1e-6);
        sv += v1;
        sv2 += v1 * v1;
        st += tc;
        st2 += tc * tc;
        cc_sim_free(sim);
    }
    double v = sv / seeds, t = st / seeds;
    double se_v = cc_test_sem(sv, sv2, seeds), se_t = cc_test_sem(st, st2, seeds);
    fprintf(stderr,
            "single cell (%s): v1 = %.4f +- %.4f um/min, T_cycle = %.5f +- %.5f min, %ld "
            "waiting steps\n",
            _i ? "constant, v_f = 4.5" : "linear_clutch", v, se_v, t, se_t, waits);
    cc_test_model_free(&tm);
}
END_TEST

/* Two cells head on ([1, -1]), the paper's parameters, 100 min: CIL flips
 * at least one of them in nearly every seed. */
START_TEST(test_head_on_flips)
{
    cc_test_model tm;
    cc_test_model_load(&tm, "two_cells_head_on", NULL, 0);
    long seeds = 40, any = 0, both_same_step = 0, one = 0;
    double first_sum = 0;
    for (long seed = 1; seed <= seeds; seed++) {
        cc_sim *sim = cc_test_sim(&tm, (unsigned long long)seed, 0, 0);
        double first = NAN;
        int same_step = 0;
        for (long s = 0; s < tm.model.steps && isnan(first); s++) {
            cc_test_run(sim, 1);
            int flips = 0;
            for (size_t e = 0; e < sim->n_events; e++)
                flips += sim->events[e].kind == CC_EVENT_FLIP;
            if (flips) {
                first = sim->time;
                same_step = flips == 2;
            }
        }
        if (!isnan(first)) {
            any++;
            first_sum += first;
            both_same_step += same_step;
            one += !same_step;
        }
        cc_sim_free(sim);
    }
    fprintf(stderr,
            "head on: %ld/%ld seeds flipped (one cell first: %ld, both in one step: %ld), mean "
            "first flip at %.2f min\n",
            any, seeds, one, both_same_step, any ? first_sum / any : NAN);
    ck_assert_int_ge(any, seeds - 2);
    cc_test_model_free(&tm);
}
END_TEST

/* run.integrator: midstep locates the floor's crossing within the step and
 * gives the new cycle the rest of it. With the constant law every cycle
 * then contracts for exactly (L0 - floor) / v_f = 1 / 4.5 min, not a whole
 * number of steps (held: 23 steps, 0.23 min): over the measured cycles the
 * mean, less the steps spent waiting, is 1 / 4.5 to within one step spread
 * over them. */
START_TEST(test_midstep_cycle_time)
{
    const char *sets[] = {"mechanisms.speed_load.plugin=constant", "params.v_f=4.5",
                          "run.integrator=midstep"};
    cc_test_model tm;
    cc_test_model_load(&tm, "single_cell", sets, 3);
    for (long seed = 1; seed <= 4; seed++) {
        cc_sim *sim = cc_test_sim(&tm, (unsigned long long)seed, 0, 0);
        single_measure m = measure_single(sim, 20000);
        double contracting = m.t_cycle - 0.01 * (double)m.waits / (double)m.cycles;
        ck_assert_msg(fabs(contracting - 1 / 4.5) <= 0.01 / (double)m.cycles + 1e-12,
                      "seed %ld: contraction per cycle %.6f min, expected %.6f (%ld cycles)", seed,
                      contracting, 1 / 4.5, m.cycles);
        cc_sim_free(sim);
    }
    cc_test_model_free(&tm);
}
END_TEST

/* v1 of a free cell at dt = 0.02: with midstep it is within half the
 * distance of held's from a reference at dt = 0.00125 (held), by more than
 * three standard errors (measured: held is 10 % low, midstep within 1 %). */
static void single_v1(const char *integrator, double dt, long seeds, double *mean, double *se)
{
    char b_dt[64], b_int[64];
    snprintf(b_dt, sizeof b_dt, "run.dt=%g", dt);
    snprintf(b_int, sizeof b_int, "run.integrator=%s", integrator);
    const char *sets[] = {b_dt, b_int};
    cc_test_model tm;
    cc_test_model_load(&tm, "single_cell", sets, 2);
    double sv = 0, sv2 = 0;
    for (long seed = 1; seed <= seeds; seed++) {
        cc_sim *sim = cc_test_sim(&tm, (unsigned long long)seed, 0, 0);
        single_measure m = measure_single(sim, (long)(100.0 / dt + 0.5));
        sv += m.v1;
        sv2 += m.v1 * m.v1;
        cc_sim_free(sim);
    }
    *mean = sv / (double)seeds;
    *se = cc_test_sem(sv, sv2, seeds);
    cc_test_model_free(&tm);
}

START_TEST(test_midstep_closer_to_limit)
{
    double ref, ref_se, held, held_se, mid, mid_se;
    single_v1("held", 0.00125, 20, &ref, &ref_se);
    single_v1("held", 0.02, 20, &held, &held_se);
    single_v1("midstep", 0.02, 20, &mid, &mid_se);
    fprintf(stderr,
            "single cell v1 at dt = 0.02: held %.3f +- %.3f, midstep %.3f +- %.3f; dt = 0.00125 "
            "held %.3f +- %.3f um/min\n",
            held, held_se, mid, mid_se, ref, ref_se);
    double mid_off = fabs(mid - ref), held_off = fabs(held - ref);
    double se = sqrt(mid_se * mid_se + ref_se * ref_se);
    ck_assert_msg(mid_off + 3 * se < 0.5 * held_off, "midstep %.3f, held %.3f off the reference",
                  mid_off, held_off);
}
END_TEST

static Suite *sim_suite(void)
{
    Suite *s = suite_create("sim");
    TCase *tc = tcase_create("samples");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_reproducible);
    tcase_add_loop_test(tc, test_cluster_with_division_invariants, 0, 2);
    tcase_add_loop_test(tc, test_ring_closure, 0, 2);
    tcase_add_test(tc, test_walls_release);
    tcase_add_test(tc, test_substrate_lagged);
    tcase_add_loop_test(tc, test_single_cell_analytic_limit, 0, 2);
    tcase_add_loop_test(tc, test_single_cell_paper, 0, 2);
    tcase_add_test(tc, test_head_on_flips);
    tcase_add_test(tc, test_midstep_cycle_time);
    tcase_add_test(tc, test_midstep_closer_to_limit);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(sim_suite)
