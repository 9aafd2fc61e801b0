/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Stage 5 of models/MODEL.md §6 (division) on states built by hand: where the
 * daughter goes and how long it is, ids and parent ids, skipped divisions,
 * the tension threshold, and the per-step probability in both forms. */
#include <math.h>

#include "sim.h"
#include "stages.h"
#include "boundary_util.h"
#include "sim_util.h"
#include "test_util.h"

#define TOL 1e-12

static cc_sim *make_sim(cc_test_model *tm, size_t cells, const char *k_div, const char *form)
{
    char count_set[64], kdiv_set[64], form_set[64];
    snprintf(count_set, sizeof count_set, "cells.count=%zu", cells);
    snprintf(kdiv_set, sizeof kdiv_set, "mechanisms.division.k_div=%s", k_div);
    snprintf(form_set, sizeof form_set, "run.detach_probability=%s", form);
    const char *sets[] = {count_set,
                          "cells.polarity=all_right",
                          "mechanisms.division.plugin=tension_threshold",
                          "mechanisms.division.T_div=9.9",
                          kdiv_set,
                          form_set};
    cc_test_model_load(tm, "single_cell", sets, 6);
    return cc_test_sim(tm, 29, 0, 0);
}

static void put_cell(cc_sim *sim, size_t j, double x, double L, int p, double tension)
{
    cc_state *st = &sim->st;
    st->x[j] = x;
    st->L[j] = L;
    st->p[j] = p;
    cc_place_adhesions(sim, j);
    st->tension[j] = tension;
}

static int divide(cc_sim *sim)
{
    cc_error err = {{0}};
    int rc = cc_stage_divide(sim, &err);
    ck_assert_msg(rc >= 0, "divide: %s", err.message);
    return rc;
}

static void check_daughter(const cc_sim *sim, size_t d, long parent_id, int p)
{
    const cc_state *st = &sim->st;
    size_t A = st->A;
    ck_assert_int_eq(st->parent[d], parent_id);
    ck_assert_int_eq(st->p[d], p);
    ck_assert_int_eq(st->attached[d], (int)A);
    ck_assert_double_eq(st->r[d * A], -1.0);
    ck_assert_double_eq(st->r[d * A + A - 1], 1.0);
    for (size_t i = 0; i < A; i++) {
        ck_assert(st->att[d * A + i]);
        ck_assert_double_eq(st->s[d * A + i], st->x[d] + st->p[d] * st->r[d * A + i] * st->L[d]);
    }
}

/* A free cell (no neighbours): the daughter goes at rest distance l0 with
 * half-length L0, left or right with probability 1/2 each (both seen over
 * the repetitions, and their split within 4 binomial SE of 1/2). */
START_TEST(test_daughter_free)
{
    cc_test_model tm;
    cc_sim *sim = make_sim(&tm, 1, "1e6", "linear");
    cc_state *st = &sim->st;
    long left = 0, reps = 400;
    for (long rep = 0; rep < reps; rep++) {
        st->n = 1;
        st->id[0] = 0;
        st->next_id = 1;
        sim->n_events = 0;
        put_cell(sim, 0, 0, 4.5, rep % 2 ? -1 : 1, 9.95);
        ck_assert_int_eq(divide(sim), 1);
        ck_assert_uint_eq(st->n, 2);
        size_t parent = st->id[0] == 0 ? 0 : 1, d = 1 - parent;
        left += d == 0;
        ck_assert_int_eq(st->id[parent], 0);
        ck_assert_int_eq(st->id[d], 1);
        ck_assert_int_eq(st->next_id, 2);
        ck_assert_double_eq(st->x[parent], 0);
        ck_assert_double_eq(st->L[parent], 4.5);
        ck_assert_double_eq_tol(st->L[d], 5, TOL);
        ck_assert_double_eq_tol(st->x[d], d == 0 ? -4.5 - 5 - 5 : 4.5 + 5 + 5, TOL);
        check_daughter(sim, d, 0, rep % 2 ? -1 : 1);
        ck_assert_uint_eq(sim->n_events, 1);
        ck_assert_int_eq(sim->events[0].kind, CC_EVENT_DIVISION);
        ck_assert_int_eq(sim->events[0].cell, 0);
        ck_assert_int_eq(sim->events[0].other, 1);
    }
    double se = sqrt(0.25 / (double)reps);
    ck_assert_double_le(fabs((double)left / (double)reps - 0.5), 4 * se);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* Between neighbours: the daughter is centred in the gap between the
 * parent's end and the neighbour's facing end, half-length min(L0, gap/2);
 * a gap shorter than 2 (1 - r_contr) L0 = 8 um skips the division. */
START_TEST(test_daughter_in_gap)
{
    static const double gaps[] = {12, 9, 7.9};
    double gap = gaps[_i];
    cc_test_model tm;
    cc_sim *sim = make_sim(&tm, 3, "1e6", "linear");
    cc_state *st = &sim->st;
    int sides_seen = 0;
    for (int rep = 0; rep < 40; rep++) {
        st->n = 3;
        st->next_id = 3;
        for (size_t j = 0; j < 3; j++)
            st->id[j] = (long)j;
        put_cell(sim, 0, -4.5 - gap - 4, 4, 1, 0);
        put_cell(sim, 1, 0, 4.5, 1, 10);
        put_cell(sim, 2, 4.5 + gap + 4, 4, 1, 0);
        int changed = divide(sim);
        if (gap < 8) {
            ck_assert_int_eq(changed, 0);
            ck_assert_uint_eq(st->n, 3);
            continue;
        }
        ck_assert_int_eq(changed, 1);
        ck_assert_uint_eq(st->n, 4);
        size_t d = st->id[1] == 3 ? 1 : 2;
        sides_seen |= d == 1 ? 1 : 2;
        ck_assert_int_eq(st->id[d], 3);
        double centre = d == 1 ? -4.5 - gap / 2 : 4.5 + gap / 2;
        ck_assert_double_eq_tol(st->x[d], centre, TOL);
        ck_assert_double_eq_tol(st->L[d], fmin(5, gap / 2), TOL);
        check_daughter(sim, d, 1, 1);
        for (size_t j = 0; j + 1 < st->n; j++)
            ck_assert_double_le(cc_right_end(st, j), cc_left_end(st, j + 1) + TOL);
        /* the springs across the old gap: two of rest length l0, which
         * equilibrium may now load */
        cc_error err = {{0}};
        ck_assert_int_eq(cc_equilibrate(st, sim->P, &sim->eq, &err), 0);
        ck_assert_int_eq(cc_check_invariants(sim, "divide", &err), 0);
        ck_assert_uint_eq(cc_spring_count(st), 3);
    }
    if (gap >= 8) ck_assert_int_eq(sides_seen, 3);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* Walls touching both ends: every daughter would cross one, so none is
 * placed. */
START_TEST(test_no_daughter_through_wall)
{
    cc_test_model tm;
    cc_sim *sim = make_sim(&tm, 1, "1e6", "linear");
    cc_state *st = &sim->st;
    cc_test_boundary walls;
    const char *keys[] = {"left", "right", "k_w"};
    double values[] = {-5, 5, 10};
    cc_test_boundary_bind(&walls, st, sim->P, "walls", keys, values, 3);
    for (int rep = 0; rep < 20; rep++) {
        put_cell(sim, 0, 0, 4.5, 1, 9.95);
        ck_assert_int_eq(divide(sim), 0);
        ck_assert_uint_eq(st->n, 1);
    }
    cc_test_boundary_free(&walls);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* tension_threshold: a cell divides only at T >= T_div (9.9 nN here). Six
 * cells far apart with tensions just below, at and above the threshold; at
 * k_div dt >> 1 those at or above all divide, the others never. */
START_TEST(test_threshold)
{
    static const double T[] = {9.9 - 1e-9, 9.9, 3, 12, -5, 9.95};
    cc_test_model tm;
    cc_sim *sim = make_sim(&tm, 6, "1e6", "linear");
    cc_state *st = &sim->st;
    for (int rep = 0; rep < 20; rep++) {
        st->n = 6;
        st->next_id = 6;
        for (size_t j = 0; j < 6; j++) {
            st->id[j] = (long)j;
            st->parent[j] = -1;
            put_cell(sim, j, 100.0 * (double)j, 4.5, 1, T[j]);
        }
        divide(sim);
        ck_assert_uint_eq(st->n, 9);
        int divided[6] = {0};
        for (size_t j = 0; j < st->n; j++)
            if (st->parent[j] >= 0) divided[st->parent[j]]++;
        for (size_t j = 0; j < 6; j++)
            ck_assert_int_eq(divided[j], T[j] >= 9.9);
        for (size_t j = 0; j + 1 < st->n; j++)
            ck_assert_double_lt(st->x[j], st->x[j + 1]);
    }
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* The probability of a division in one step is P(k_div, dt) in the run's
 * form: k_div = 50/min, dt = 0.01 gives 0.5 (linear) or 1 - e^-0.5 (exact). */
START_TEST(test_division_probability)
{
    cc_test_model tm;
    cc_sim *sim = make_sim(&tm, 1, "50", _i ? "exact" : "linear");
    cc_state *st = &sim->st;
    long reps = 4000, divided = 0;
    for (long rep = 0; rep < reps; rep++) {
        st->n = 1;
        st->id[0] = 0;
        put_cell(sim, 0, 0, 4.5, 1, 9.95);
        divided += divide(sim);
    }
    double pe = _i ? 1 - exp(-0.5) : 0.5;
    double frac = (double)divided / (double)reps, se = sqrt(pe * (1 - pe) / (double)reps);
    ck_assert_msg(fabs(frac - pe) <= 4 * se, "divided %.4f, expected %.4f (SE %.2g)", frac, pe, se);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* length_threshold: with L_div = 4.5 um and k_div = 5/min (dt = 0.01, so
 * P = 0.05 per step in the linear form), a cell at L >= L_div divides at
 * that probability and one below never. Fixed seed; the tolerance is four
 * standard errors of the binomial fraction. */
START_TEST(test_length_threshold)
{
    cc_test_model tm;
    const char *sets[] = {"cells.count=1", "cells.polarity=all_right",
                          "mechanisms.division.plugin=length_threshold",
                          "mechanisms.division.L_div=4.5", "mechanisms.division.k_div=5"};
    cc_test_model_load(&tm, "single_cell", sets, 5);
    cc_sim *sim = cc_test_sim(&tm, 31, 0, 0);
    cc_state *st = &sim->st;
    long reps = 8000, long_divided = 0, short_divided = 0;
    for (long rep = 0; rep < reps; rep++) {
        st->n = 1;
        st->id[0] = 0;
        put_cell(sim, 0, 0, 4.5, 1, 0); /* at the threshold, no tension */
        long_divided += divide(sim);
        st->n = 1;
        st->id[0] = 0;
        put_cell(sim, 0, 0, 4.5 - 1e-9, 1, 20); /* just below, even under high tension */
        short_divided += divide(sim);
    }
    double pe = 0.05;
    double frac = (double)long_divided / (double)reps, se = sqrt(pe * (1 - pe) / (double)reps);
    ck_assert_msg(fabs(frac - pe) <= 4 * se, "divided %.4f, expected %.4f (SE %.2g)", frac, pe, se);
    ck_assert_int_eq(short_divided, 0);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* length_threshold's default L_div is (1 - r_contr/2) L0 = 4.5 um for the
 * paper's L0 = 5 um, r_contr = 0.2 (computed in create). */
START_TEST(test_length_threshold_default)
{
    cc_test_model tm;
    const char *sets[] = {"cells.count=1", "cells.polarity=all_right",
                          "mechanisms.division.plugin=length_threshold",
                          "mechanisms.division.k_div=1e6"};
    cc_test_model_load(&tm, "single_cell", sets, 4);
    cc_sim *sim = cc_test_sim(&tm, 31, 0, 0);
    cc_state *st = &sim->st;
    st->n = 1;
    put_cell(sim, 0, 0, 4.5, 1, 0);
    ck_assert_int_eq(divide(sim), 1);
    st->n = 1;
    put_cell(sim, 0, 0, 4.499, 1, 0);
    ck_assert_int_eq(divide(sim), 0);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

static Suite *division_suite(void)
{
    Suite *s = suite_create("division");
    TCase *tc = tcase_create("stage5");
    tcase_add_test(tc, test_daughter_free);
    tcase_add_loop_test(tc, test_daughter_in_gap, 0, 3);
    tcase_add_test(tc, test_no_daughter_through_wall);
    tcase_add_test(tc, test_threshold);
    tcase_add_loop_test(tc, test_division_probability, 0, 2);
    tcase_add_test(tc, test_length_threshold);
    tcase_add_test(tc, test_length_threshold_default);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(division_suite)
