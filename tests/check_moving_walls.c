/* SPDX-License-Identifier: GPL-3.0-or-later */
/* moving_walls (plugins/boundary/moving_walls.c), a boundary written on the
 * boundary ops alone: with speed 0 it is `walls` byte for byte; walls that
 * close in compress the cluster, so the contact force grows; after the
 * release the walls push no more and the cluster spreads out. */
#include <math.h>
#include <string.h>

#include "equilibrium.h"
#include "sim.h"
#include "sim_util.h"

/* The force the two walls put on the cluster: left end push minus right end
 * push (both >= 0 while the walls press). */
static double squeeze(const cc_state *st)
{
    double left, right;
    cc_boundary_end_forces(st, &left, &right);
    ck_assert_double_ge(left, 0);
    ck_assert_double_le(right, 0);
    return left - right;
}

static double extent(const cc_state *st)
{
    return cc_right_end(st, st->n - 1) - cc_left_end(st, 0);
}

/* Still walls released at step 300: every cell array the same bits as
 * under `walls`, step after step, with the invariants checked. */
START_TEST(test_still_walls_are_walls)
{
    const char *walls_sets[] = {"cells.count=12", "cells.spacing=13",
                                "mechanisms.boundary.plugin=walls",
                                "mechanisms.boundary.release_step=300"};
    const char *moving_sets[] = {"cells.count=12", "cells.spacing=13",
                                 "mechanisms.boundary.plugin=moving_walls",
                                 "mechanisms.boundary.release_step=300"};
    cc_test_model a, b;
    cc_test_model_load(&a, "cluster50_random", walls_sets, 4);
    cc_test_model_load(&b, "cluster50_random", moving_sets, 4);
    cc_sim *sa = cc_test_sim(&a, 3, 0, 1), *sb = cc_test_sim(&b, 3, 0, 1);
    int released = 0;
    for (long s = 0; s < 600; s++) {
        cc_test_run(sa, 1);
        cc_test_run(sb, 1);
        ck_assert_uint_eq(sa->st.n, sb->st.n);
        size_t n = sa->st.n;
        ck_assert_int_eq(memcmp(sa->st.x, sb->st.x, n * sizeof(double)), 0);
        ck_assert_int_eq(memcmp(sa->st.L, sb->st.L, n * sizeof(double)), 0);
        ck_assert_int_eq(memcmp(sa->st.tension, sb->st.tension, n * sizeof(double)), 0);
        ck_assert_int_eq(memcmp(sa->st.p, sb->st.p, n * sizeof(int)), 0);
        ck_assert_uint_eq(sa->n_events, sb->n_events);
        for (size_t e = 0; e < sb->n_events; e++) {
            ck_assert_int_eq(sa->events[e].kind, sb->events[e].kind);
            released += sb->events[e].kind == CC_EVENT_WALL_RELEASE;
        }
    }
    ck_assert_int_eq(released, 1);
    cc_sim_free(sa);
    cc_sim_free(sb);
    cc_test_model_free(&a);
    cc_test_model_free(&b);
}
END_TEST

/* The shipped compression model, shortened: the walls stand still to step
 * 500, then close in at 0.5 um/min each; the squeeze grows with the
 * compression; at step 3000 they go (one release event), push no more,
 * and the cluster spreads beyond where they stood. */
START_TEST(test_compression_then_release)
{
    const char *sets[] = {"cells.count=20", "mechanisms.division.plugin=none"};
    cc_test_model tm;
    cc_test_model_load(&tm, "moving_walls_compression", sets, 2);
    cc_sim *sim = cc_test_sim(&tm, 5, 0, 1);
    cc_state *st = &sim->st;
    const cc_boundary_shape *shape = &st->boundary.shape;
    double left0 = shape->left, right0 = shape->right, dt = sim->dt;
    cc_test_run(sim, 502); /* through step 501: one step of motion */
    ck_assert_double_eq_tol(shape->left, left0 + 0.5 * dt, 1e-12);
    ck_assert_double_eq_tol(shape->right, right0 - 0.5 * dt, 1e-12);
    double early = 0, late = 0;
    for (long s = 502; s < 3000; s++) {
        cc_test_run(sim, 1);
        if (s < 602) early += squeeze(st) / 100;
        if (s >= 2900) late += squeeze(st) / 100;
    }
    /* 25 min at 1 um/min: each wall 12.5 um in (less one step) */
    double moved = 0.5 * (double)(2999 - 500) * dt;
    ck_assert_double_eq_tol(shape->left, left0 + moved, 1e-9);
    ck_assert_double_eq_tol(shape->right, right0 - moved, 1e-9);
    ck_assert_double_lt(extent(st), (right0 - left0) - moved); /* the cluster is shorter */
    ck_assert_msg(late > 1.3 * early, "squeeze %g nN early, %g nN late", early, late);
    double right_wall = shape->right, left_wall = shape->left;
    cc_test_run(sim, 1); /* step 3000: the release */
    int released = 0;
    for (size_t e = 0; e < sim->n_events; e++)
        released += sim->events[e].kind == CC_EVENT_WALL_RELEASE;
    ck_assert_int_eq(released, 1);
    ck_assert(isinf(shape->left) && isinf(shape->right));
    ck_assert_double_eq(squeeze(st), 0);
    cc_test_run(sim, 2000);
    ck_assert_double_gt(cc_right_end(st, st->n - 1), right_wall);
    ck_assert_double_lt(cc_left_end(st, 0), left_wall);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* Walls receding at 20 um/min, faster than the cells can follow: the squeeze
 * drops to nothing. */
START_TEST(test_receding_walls_let_go)
{
    const char *sets[] = {"cells.count=10", "mechanisms.division.plugin=none",
                          "mechanisms.boundary.start_step=0", "mechanisms.boundary.left_speed=-20",
                          "mechanisms.boundary.right_speed=20"};
    cc_test_model tm;
    cc_test_model_load(&tm, "moving_walls_compression", sets, 5);
    cc_sim *sim = cc_test_sim(&tm, 5, 0, 1);
    ck_assert_double_gt(squeeze(&sim->st), 0); /* pre-confined */
    cc_test_run(sim, 2000);
    ck_assert_double_eq(squeeze(&sim->st), 0);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* --check-invariants holds a boundary to its own terms: end forces that
 * are not the forces of its equilibrium terms (here twice them) break the
 * force balance check. */
static const cc_boundary_ops *true_walls;

static void doubled_end_forces(const void *instance, const void *state, const cc_cells_view *cells,
                               double *left, double *right)
{
    true_walls->end_forces(instance, state, cells, left, right);
    *left *= 2;
    *right *= 2;
}

START_TEST(test_invariants_see_boundary_terms)
{
    const char *sets[] = {"cells.count=10", "mechanisms.division.plugin=none"};
    cc_test_model tm;
    cc_test_model_load(&tm, "moving_walls_compression", sets, 2);
    cc_sim *sim = cc_test_sim(&tm, 5, 0, 0);
    cc_error err = {{0}};
    ck_assert_double_gt(squeeze(&sim->st), 0); /* the walls press */
    ck_assert_msg(cc_check_invariants(sim, "test", &err) == 0, "%s", err.message);
    true_walls = sim->st.boundary.ops;
    cc_boundary_ops wrong = *true_walls;
    wrong.end_forces = doubled_end_forces;
    sim->st.boundary.ops = &wrong;
    ck_assert_int_ne(cc_check_invariants(sim, "test", &err), 0);
    ck_assert_ptr_nonnull(strstr(err.message, "invariant broken"));
    sim->st.boundary.ops = true_walls;
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

static Suite *moving_walls_suite(void)
{
    Suite *s = suite_create("moving_walls");
    TCase *tc = tcase_create("boundary");
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, test_still_walls_are_walls);
    tcase_add_test(tc, test_compression_then_release);
    tcase_add_test(tc, test_receding_walls_let_go);
    tcase_add_test(tc, test_invariants_see_boundary_terms);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(moving_walls_suite());
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? 0 : 1;
}
