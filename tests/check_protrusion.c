/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Stage 1 of models/MODEL.md §6 on small states built by hand: the contraction law
 * L <- max(L - dt f(T) g(F_h), (1 - r_contr) L0), and the protrusion rules:
 * the new back end at the rear-most attached adhesion, the front 2 L0
 * ahead but never past the neighbour's stage-start facing end, the shared
 * gap of two fronts that reach the floor together, walls entered only
 * F_hs / k_w deep, blocked protrusions, and the new contraction cycle.
 *
 * Parameters are the paper's: L0 = 5, floor 4, v_f dt = 0.05 um, l0 = 5. */
#include <math.h>

#include "sim.h"
#include "stages.h"
#include "boundary_util.h"
#include "sim_util.h"
#include "test_util.h"

#define TOL 1e-12

/* A sample of `cells` cells with the given CIL plugin (the cells are then laid out
 * by hand). */
static cc_sim *make_sim(cc_test_model *tm, const char *cil, size_t cells)
{
    char cil_set[128], count_set[64];
    snprintf(cil_set, sizeof cil_set, "mechanisms.cil.plugin=%s", cil);
    snprintf(count_set, sizeof count_set, "cells.count=%zu", cells);
    const char *sets[] = {cil_set, count_set, "cells.polarity=all_right"};
    cc_test_model_load(tm, "single_cell", sets, 3);
    return cc_test_sim(tm, 5, 0, 0);
}

/* Cell j at midpoint x, half-length L, polarity p, with a fresh Eq 3 cycle
 * (all attached at rest). */
static void put_cell(cc_sim *sim, size_t j, double x, double L, int p)
{
    cc_state *st = &sim->st;
    st->x[j] = x;
    st->L[j] = L;
    st->p[j] = p;
    cc_place_adhesions(sim, j);
}

/* Detach every adhesion of cell j whose ratio is below r_min (so the
 * rear-most attached one is the first at or above it). */
static void detach_below(cc_sim *sim, size_t j, double r_min)
{
    cc_state *st = &sim->st;
    for (size_t i = 0; i < st->A; i++)
        if (st->r[j * st->A + i] < r_min) st->att[j * st->A + i] = 0;
}

static double rear_attached(const cc_state *st, size_t j)
{
    double rear = 2;
    for (size_t i = 0; i < st->A; i++)
        if (st->att[j * st->A + i] && st->r[j * st->A + i] < rear) rear = st->r[j * st->A + i];
    return rear;
}

static int contract(cc_sim *sim)
{
    cc_error err = {{0}};
    int rc = cc_stage_contract(sim, &err);
    ck_assert_msg(rc >= 0, "contract: %s", err.message);
    return rc;
}

/* A new contraction cycle: Eq 3 placement, all attached at rest on the new
 * body. */
static void check_new_cycle(const cc_sim *sim, size_t j)
{
    const cc_state *st = &sim->st;
    size_t A = st->A;
    ck_assert_int_eq(st->attached[j], (int)A);
    ck_assert_double_eq(st->r[j * A], -1.0);
    ck_assert_double_eq(st->r[j * A + A - 1], 1.0);
    for (size_t i = 0; i < A; i++) {
        ck_assert(st->att[j * A + i]);
        ck_assert_double_eq(st->s[j * A + i], st->x[j] + st->p[j] * st->r[j * A + i] * st->L[j]);
    }
    ck_assert_double_eq_tol(st->last_protrusion[j], sim->time + sim->dt, TOL);
}

/* Eq 1-2 and Eq 6: with front and back adhesions pulling 5 nN apart, T = 5
 * nN gives f = v_f (1 - 5/10); a front spring compressed by 0.75 um gives
 * F_h = -0.75 nN and g = 1/2 under relocate, g = 1 under none. */
START_TEST(test_contraction_law)
{
    cc_test_model tm;
    cc_sim *sim = make_sim(&tm, _i ? "none" : "relocate", 2);
    cc_state *st = &sim->st;
    size_t A = st->A;
    /* cell 0: only the end adhesions attached, each anchored 5 um off rest */
    put_cell(sim, 0, 0, 4.7, 1);
    for (size_t i = 1; i + 1 < A; i++)
        st->att[i] = 0;
    st->s[0] -= 5;     /* back end pulled backwards: f = -5 */
    st->s[A - 1] += 5; /* front end pulled forwards: f = +5 */
    /* cell 1 far away and at rest: no spring force on cell 0 */
    put_cell(sim, 1, 4.7 + 5 + 4.9, 4.9, 1);
    cc_sums_refresh_all(st); /* adhesions edited by hand */
    cc_update_derived(st, sim->P);
    ck_assert_double_eq_tol(st->tension[0], 5, TOL);
    ck_assert_double_eq_tol(st->head_force[0], 0, TOL);
    contract(sim);
    ck_assert_double_eq_tol(st->L[0], 4.7 - 0.01 * 5 * 0.5, TOL);

    /* head stopping: cell 0's front spring compressed by 0.75 um */
    put_cell(sim, 0, 0, 4.7, 1);
    put_cell(sim, 1, 4.7 + (5 - 0.75) + 4.9, 4.9, -1);
    cc_sums_refresh_all(st); /* adhesions edited by hand */
    cc_update_derived(st, sim->P);
    ck_assert_double_eq_tol(st->head_force[0], -0.75, TOL);
    ck_assert_double_eq_tol(st->head_force[1], -0.75, TOL);
    ck_assert_double_le(st->tension[0], 0); /* f = v_f */
    contract(sim);
    double g = _i ? 1.0 : 0.5;
    ck_assert_double_eq_tol(st->L[0], 4.7 - 0.01 * 5 * g, TOL);
    ck_assert_double_eq_tol(st->L[1], 4.9 - 0.01 * 5 * g, TOL);
    ck_assert_int_eq(sim->plan.head_factor, !_i);
    ck_assert_int_eq(sim->plan.cil_stage, !_i);

    /* a front compressed past F_hs: g = 0 under relocate, the cell waits */
    put_cell(sim, 0, 0, 4.7, 1);
    put_cell(sim, 1, 4.7 + (5 - 2) + 4.9, 4.9, -1);
    cc_sums_refresh_all(st); /* adhesions edited by hand */
    cc_update_derived(st, sim->P);
    contract(sim);
    ck_assert_double_eq_tol(st->L[0], _i ? 4.65 : 4.7, TOL);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* A free cell reaching the floor: the back end goes to the body place of its
 * rear-most attached adhesion (here r = -0.6, the ones behind detached),
 * taken with the stage-start x and the floor length; the front 2 L0 ahead. */
START_TEST(test_protrusion_free_cell)
{
    int p = _i ? -1 : 1;
    cc_test_model tm;
    cc_sim *sim = make_sim(&tm, "relocate", 1);
    cc_state *st = &sim->st;
    put_cell(sim, 0, 3, 4.02, p);
    detach_below(sim, 0, -0.6);
    double r_rear = rear_attached(st, 0);
    ck_assert_double_ge(r_rear, -0.6);
    ck_assert_double_lt(r_rear, -0.3);
    cc_sums_refresh_all(st); /* adhesions edited by hand */
    cc_update_derived(st, sim->P);
    long before = sim->totals.protrusions;
    ck_assert_int_eq(contract(sim), 1);
    double back = 3 + p * r_rear * 4.0, front = back + p * 10;
    ck_assert_double_eq_tol(st->L[0], 5, TOL);
    ck_assert_double_eq_tol(st->x[0], 0.5 * (back + front), TOL);
    ck_assert_int_eq(st->p[0], p);
    ck_assert_int_eq(sim->totals.protrusions, before + 1);
    ck_assert_uint_eq(sim->n_events, 1);
    ck_assert_int_eq(sim->events[0].kind, CC_EVENT_PROTRUSION);
    check_new_cycle(sim, 0);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* The front stops at the neighbour's stage-start facing end, not past it;
 * the neighbour (facing away, not at the floor) contracts meanwhile. */
START_TEST(test_protrusion_no_overlap)
{
    cc_test_model tm;
    cc_sim *sim = make_sim(&tm, "none", 2);
    cc_state *st = &sim->st;
    put_cell(sim, 0, 0, 4.02, 1);
    put_cell(sim, 1, 10.5, 5, 1); /* left end at 5.5 */
    cc_sums_refresh_all(st);      /* adhesions edited by hand */
    cc_update_derived(st, sim->P);
    contract(sim);
    double back = -4, front = 5.5;
    ck_assert_double_eq_tol(st->L[0], 0.5 * (front - back), TOL);
    ck_assert_double_eq_tol(st->x[0], 0.5 * (front + back), TOL);
    ck_assert_double_eq_tol(st->L[1], 4.95, TOL);
    ck_assert_double_eq_tol(st->x[1], 10.5, TOL); /* moved only by the next equilibrium */
    ck_assert_double_le(cc_right_end(st, 0), cc_left_end(st, 1) + TOL);
    check_new_cycle(sim, 0);
    /* mirrored: cell 1 with p = -1 protrudes leftwards up to cell 0's right end */
    put_cell(sim, 0, 0, 5, -1);
    put_cell(sim, 1, 10.5, 4.02, -1); /* back end at 10.5 + 4 = 14.5 */
    cc_sums_refresh_all(st);          /* adhesions edited by hand */
    cc_update_derived(st, sim->P);
    contract(sim);
    ck_assert_double_eq_tol(cc_left_end(st, 1), 5, TOL);
    ck_assert_double_eq_tol(cc_right_end(st, 1), 14.5, TOL);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* Two fronts facing across one gap, both reaching the floor in this stage:
 * each reaches at most the middle of the gap between the stage-start fronts
 * (4.02 and 5.98: the middle is 5). */
START_TEST(test_protrusion_shared_gap)
{
    cc_test_model tm;
    cc_sim *sim = make_sim(&tm, "none", 2);
    cc_state *st = &sim->st;
    put_cell(sim, 0, 0, 4.02, 1);
    put_cell(sim, 1, 10, 4.02, -1);
    cc_sums_refresh_all(st); /* adhesions edited by hand */
    cc_update_derived(st, sim->P);
    contract(sim);
    ck_assert_double_eq_tol(cc_right_end(st, 0), 5, TOL);
    ck_assert_double_eq_tol(cc_left_end(st, 0), -4, TOL);
    ck_assert_double_eq_tol(cc_left_end(st, 1), 5, TOL);
    ck_assert_double_eq_tol(cc_right_end(st, 1), 14, TOL);
    check_new_cycle(sim, 0);
    check_new_cycle(sim, 1);
    /* Only one at the floor: it may use the whole gap up to the other's
     * stage-start front. */
    put_cell(sim, 0, 0, 4.02, 1);
    put_cell(sim, 1, 10.5, 4.6, -1); /* front (left end) at 5.9 */
    cc_sums_refresh_all(st);         /* adhesions edited by hand */
    cc_update_derived(st, sim->P);
    contract(sim);
    ck_assert_double_eq_tol(cc_right_end(st, 0), 5.9, TOL);
    ck_assert_double_eq_tol(st->L[1], 4.55, TOL);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* Blocked: the rear-most attached adhesion is at r = 0.5, so the back end
 * would be at x + 2 and the front at most at the touching neighbour: the
 * new length would not exceed the floor. The cell keeps its place, its floor
 * length and its adhesions, and tries again next step. */
START_TEST(test_protrusion_blocked)
{
    cc_test_model tm;
    cc_sim *sim = make_sim(&tm, "none", 2);
    cc_state *st = &sim->st;
    size_t A = st->A;
    put_cell(sim, 0, 0, 4.02, 1);
    detach_below(sim, 0, 0.5);
    double r_rear = rear_attached(st, 0);
    put_cell(sim, 1, 4.02 + 5, 5, 1); /* touching */
    cc_sums_refresh_all(st);          /* adhesions edited by hand */
    cc_update_derived(st, sim->P);
    double r[64], s[64];
    unsigned char att[64];
    for (size_t i = 0; i < A; i++) {
        r[i] = st->r[i];
        s[i] = st->s[i];
        att[i] = st->att[i];
    }
    long before = sim->totals.protrusions;
    contract(sim);
    ck_assert_double_eq(st->x[0], 0);
    ck_assert_double_eq(st->L[0], 4);
    ck_assert_int_eq(sim->totals.protrusions, before);
    ck_assert_uint_eq(sim->n_events, 0);
    ck_assert(isnan(st->last_protrusion[0]));
    for (size_t i = 0; i < A; i++) {
        ck_assert_double_eq(st->r[i], r[i]);
        ck_assert_double_eq(st->s[i], s[i]);
        ck_assert_int_eq(st->att[i], att[i]);
    }
    /* next step, the neighbour gone further: now it protrudes from the floor */
    st->x[1] += 20;
    cc_sums_refresh_all(st); /* adhesions edited by hand */
    cc_update_derived(st, sim->P);
    contract(sim);
    ck_assert_int_eq(sim->totals.protrusions, before + 1);
    ck_assert_double_eq_tol(st->L[0], 5, TOL);
    ck_assert_double_eq_tol(cc_left_end(st, 0), r_rear * 4, TOL);
    check_new_cycle(sim, 0);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* The floor is always (1 - r_contr) L0, also for a cell whose cycle started
 * shorter than L0; a cell with no attached adhesion waits, even at the
 * floor. */
START_TEST(test_floor_and_waiting)
{
    cc_test_model tm;
    cc_sim *sim = make_sim(&tm, "none", 2);
    cc_state *st = &sim->st;
    size_t A = st->A;
    put_cell(sim, 0, 0, 4.52, 1);  /* a cycle that started at 4.52 */
    put_cell(sim, 1, 13.52, 4, 1); /* spring at rest */
    for (size_t i = 0; i < A; i++)
        st->att[A + i] = 0;  /* cell 1: nothing attached */
    cc_sums_refresh_all(st); /* adhesions edited by hand */
    cc_update_derived(st, sim->P);
    for (int step = 0; step < 10; step++) {
        contract(sim);
        ck_assert_double_eq_tol(st->L[0], 4.52 - 0.05 * (step + 1), 1e-12);
        ck_assert_double_eq(st->L[1], 4);
        ck_assert_double_eq(st->x[1], 13.52);
    }
    ck_assert_int_eq(sim->totals.protrusions, 0);
    contract(sim); /* 4.02 -> 4.00: the floor, not 0.8 * 4.52 */
    ck_assert_int_eq(sim->totals.protrusions, 1);
    ck_assert_double_eq(st->L[1], 4);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* Into a wall only as deep as F_hs / k_w = 0.15 um (k_w = 10). */
START_TEST(test_protrusion_into_wall)
{
    cc_test_model tm;
    cc_sim *sim = make_sim(&tm, "none", 1);
    cc_state *st = &sim->st;
    put_cell(sim, 0, 0, 4.02, _i ? -1 : 1);
    cc_test_boundary walls;
    const char *keys[] = {"left", "right", "k_w"};
    double values[] = {-5, 5, 10};
    cc_test_boundary_bind(&walls, st, sim->P, "walls", keys, values, 3);
    cc_sums_refresh_all(st); /* adhesions edited by hand */
    cc_update_derived(st, sim->P);
    contract(sim);
    if (_i == 0) {
        ck_assert_double_eq_tol(cc_left_end(st, 0), -4, TOL);
        ck_assert_double_eq_tol(cc_right_end(st, 0), 5.15, TOL);
    } else {
        ck_assert_double_eq_tol(cc_right_end(st, 0), 4, TOL);
        ck_assert_double_eq_tol(cc_left_end(st, 0), -5.15, TOL);
    }
    cc_test_boundary_free(&walls);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

static Suite *protrusion_suite(void)
{
    Suite *s = suite_create("protrusion");
    TCase *tc = tcase_create("stage1");
    tcase_add_loop_test(tc, test_contraction_law, 0, 2);
    tcase_add_loop_test(tc, test_protrusion_free_cell, 0, 2);
    tcase_add_test(tc, test_protrusion_no_overlap);
    tcase_add_test(tc, test_protrusion_shared_gap);
    tcase_add_test(tc, test_protrusion_blocked);
    tcase_add_test(tc, test_floor_and_waiting);
    tcase_add_loop_test(tc, test_protrusion_into_wall, 0, 2);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(protrusion_suite)
