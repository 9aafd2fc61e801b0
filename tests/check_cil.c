/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Stage 4 of models/MODEL.md §6 (CIL, Eq 7) on states built by hand: which pairs
 * are eligible, which adhesions relocate and where to, when a cell flips and
 * what a flip keeps; head_stop_only never flips. */
#include <math.h>
#include <stdlib.h>

#include "sim.h"
#include "stages.h"
#include "boundary_util.h"
#include "sim_util.h"
#include "test_util.h"
#include "truncnorm.h"

/* Error record for the CIL stage calls (their messages are not inspected). */
static cc_error cil_err;

/* Cells with the given CIL plugin and relocation prefactor K' (1e6 makes
 * P(k_r, dt) = 1), in the given probability form. */
static cc_sim *make_sim_form(cc_test_model *tm, const char *cil, size_t cells, const char *k_prime,
                             const char *form)
{
    char cil_set[128], count_set[64], k_set[64], form_set[64];
    snprintf(cil_set, sizeof cil_set, "mechanisms.cil.plugin=%s", cil);
    snprintf(count_set, sizeof count_set, "cells.count=%zu", cells);
    snprintf(k_set, sizeof k_set, "mechanisms.cil.K_prime=%s", k_prime);
    snprintf(form_set, sizeof form_set, "run.detach_probability=%s", form);
    const char *sets[] = {cil_set, count_set, "cells.polarity=all_right", k_set, form_set};
    cc_test_model_load(tm, "single_cell", sets, 5);
    return cc_test_sim(tm, 23, 0, 0);
}

static cc_sim *make_sim(cc_test_model *tm, const char *cil, size_t cells, int certain)
{
    return make_sim_form(tm, cil, cells, certain ? "1e6" : "1", "linear");
}

static void put_cell(cc_sim *sim, size_t j, double x, double L, int p)
{
    cc_state *st = &sim->st;
    st->x[j] = x;
    st->L[j] = L;
    st->p[j] = p;
    cc_place_adhesions(sim, j);
}

/* Detach the first `count` front-half adhesions of cell j other than the
 * front-end one (slots N_back .. A-2 hold the front ones of Eq 3). */
static void detach_front(cc_sim *sim, size_t j, int count)
{
    cc_state *st = &sim->st;
    size_t A = st->A;
    int done = 0;
    for (size_t i = 0; i < A && done < count; i++) {
        double r = st->r[j * A + i];
        if (r > 0 && r < 1) {
            st->att[j * A + i] = 0;
            done++;
        }
    }
    ck_assert_int_eq(done, count);
}

/* A head-to-head pair 0 (p = +1) and 1 (p = -1) whose fronts are 3 um
 * apart: the spring is compressed by 2 um (t = -2 nN). */
static void head_on_pair(cc_sim *sim)
{
    put_cell(sim, 0, 0, 4.5, 1);
    put_cell(sim, 1, 4.5 + 3 + 4.5, 4.5, -1);
    cc_update_derived(&sim->st, sim->P);
    ck_assert_double_eq_tol(sim->st.spring[0], -2, 1e-12);
}

static double place(const cc_state *st, size_t j, size_t i)
{
    return st->x[j] + st->p[j] * st->r[j * st->A + i] * st->L[j];
}

/* All nine eligible front adhesions detached, relocation certain: they all
 * move to the back half (17 against 1), so the cell flips: p <- -p and
 * r <- -r, every world place and every attached anchor unchanged but those
 * of the relocated (detached) adhesions, x and L unchanged. The front-end
 * adhesion (r = +1) is never relocated: after the flip it is the r = -1
 * one, at the same place. */
START_TEST(test_flip_keeps_world)
{
    cc_test_model tm;
    cc_sim *sim = make_sim(&tm, "relocate", 2, 1);
    cc_state *st = &sim->st;
    size_t A = st->A;
    head_on_pair(sim);
    detach_front(sim, 0, 9);
    detach_front(sim, 1, 9);
    st->att[A - 1] = 0; /* cell 0's front end detached too: still not relocated */
    cc_update_derived(st, sim->P);
    double z[2][64], s[2][64], r[2][64], x[2], L[2], net[2];
    unsigned char att[2][64];
    for (size_t j = 0; j < 2; j++) {
        x[j] = st->x[j];
        L[j] = st->L[j];
        net[j] = cc_net_force(st, sim->P, j, NULL);
        for (size_t i = 0; i < A; i++) {
            z[j][i] = place(st, j, i);
            s[j][i] = st->s[j * A + i];
            r[j][i] = st->r[j * A + i];
            att[j][i] = st->att[j * A + i];
        }
    }
    ck_assert_int_eq(cc_stage_cil(sim, &cil_err), 1);
    ck_assert_int_eq(sim->totals.flips, 2);
    ck_assert_int_eq(st->p[0], -1);
    ck_assert_int_eq(st->p[1], 1);
    for (size_t j = 0; j < 2; j++) {
        ck_assert_double_eq(st->x[j], x[j]);
        ck_assert_double_eq(st->L[j], L[j]);
        int back = 0;
        for (size_t i = 0; i < A; i++) {
            double rn = st->r[j * A + i];
            back += rn <= 0;
            ck_assert_int_eq(st->att[j * A + i], att[j][i]);
            if (att[j][i] || r[j][i] <= 0 || r[j][i] == 1.0) {
                /* not relocated: only the flip touched it */
                ck_assert_double_eq(rn, -r[j][i]);
                ck_assert_double_eq_tol(place(st, j, i), z[j][i], 1e-12);
                if (att[j][i]) ck_assert_double_eq(st->s[j * A + i], s[j][i]);
            } else {
                /* relocated into the old back half, i.e. the new front half */
                ck_assert_double_ge(rn, 0);
            }
        }
        ck_assert_int_eq(back, 1); /* the old front end, now at r = -1 */
        ck_assert_double_eq(st->r[j * A + A - 1], -1.0);
    }
    /* the flip moved no force */
    cc_update_derived(st, sim->P);
    for (size_t j = 0; j < 2; j++)
        ck_assert_double_eq_tol(cc_net_force(st, sim->P, j, NULL), net[j], 1e-12);
    /* and the fronts now face away: no pair, nothing happens */
    ck_assert_int_eq(cc_stage_cil(sim, &cil_err), 0);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* One eligible adhesion relocates: back 9 against front 9 is not more, so no
 * flip; two make 10 against 8 and the cell flips. */
START_TEST(test_flip_needs_majority)
{
    cc_test_model tm;
    cc_sim *sim = make_sim(&tm, "relocate", 2, 1);
    cc_state *st = &sim->st;
    head_on_pair(sim);
    detach_front(sim, 0, 1);
    detach_front(sim, 1, 2);
    cc_update_derived(st, sim->P);
    ck_assert_int_eq(cc_stage_cil(sim, &cil_err), 1);
    ck_assert_int_eq(st->p[0], 1);
    ck_assert_int_eq(st->p[1], 1);
    ck_assert_int_eq(sim->totals.flips, 1);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* No relocation without a compressed head-to-head spring: a spring at rest
 * or stretched, a tail-to-head pair, or a front pressed into a wall. */
START_TEST(test_no_pair_no_relocation)
{
    cc_test_model tm;
    cc_sim *sim = make_sim(&tm, "relocate", 2, 1);
    cc_state *st = &sim->st;
    size_t A = st->A;
    for (int c = 0; c < 3; c++) {
        if (c == 0) { /* head to head, spring stretched by 1 um */
            put_cell(sim, 0, 0, 4.5, 1);
            put_cell(sim, 1, 4.5 + 6 + 4.5, 4.5, -1);
        } else if (c == 1) { /* both p = +1, spring compressed */
            put_cell(sim, 0, 0, 4.5, 1);
            put_cell(sim, 1, 4.5 + 3 + 4.5, 4.5, 1);
        } else { /* back to back, compressed */
            put_cell(sim, 0, 0, 4.5, -1);
            put_cell(sim, 1, 4.5 + 3 + 4.5, 4.5, 1);
        }
        detach_front(sim, 0, 9);
        detach_front(sim, 1, 9);
        cc_update_derived(st, sim->P);
        double r[36];
        for (size_t i = 0; i < 2 * A; i++)
            r[i] = st->r[i];
        ck_assert_int_eq(cc_stage_cil(sim, &cil_err), 0);
        for (size_t i = 0; i < 2 * A; i++)
            ck_assert_double_eq(st->r[i], r[i]);
    }
    cc_sim_free(sim);
    cc_test_model_free(&tm);

    /* a single cell pressed into the right wall: walls never trigger CIL */
    sim = make_sim(&tm, "relocate", 1, 1);
    st = &sim->st;
    put_cell(sim, 0, 0, 4.5, 1);
    detach_front(sim, 0, 9);
    cc_test_boundary walls;
    const char *keys[] = {"left", "right", "k_w"};
    double values[] = {-1000, 4, 10};
    cc_test_boundary_bind(&walls, st, sim->P, "walls", keys, values, 3);
    cc_update_derived(st, sim->P);
    ck_assert_double_lt(st->head_force[0], 0);
    ck_assert_int_eq(cc_stage_cil(sim, &cil_err), 0);
    ck_assert_int_eq(st->p[0], 1);
    cc_test_boundary_free(&walls);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* The closing spring of a ring makes a pair too: cell 2 (p = +1) and cell 0
 * (p = -1) across the seam. */
START_TEST(test_ring_closing_pair)
{
    cc_test_model tm;
    cc_sim *sim = make_sim(&tm, "relocate", 3, 1);
    cc_state *st = &sim->st;
    put_cell(sim, 0, 0, 4.5, -1);
    put_cell(sim, 1, 14, 4.5, 1);
    put_cell(sim, 2, 28, 4.5, 1);
    /* seam gap 3 um: closing spring compressed by 2; the ring closes at
     * once, its gap being below l0 */
    cc_test_boundary ring;
    const char *keys[] = {"circumference"};
    double values[] = {(28 + 4.5) + 3 - (0 - 4.5)};
    cc_test_boundary_bind(&ring, st, sim->P, "ring", keys, values, 1);
    ck_assert_int_eq(cc_test_boundary_step(&ring, st, 0), CC_BOUNDARY_RING_CLOSED);
    detach_front(sim, 0, 9);
    detach_front(sim, 2, 9);
    detach_front(sim, 1, 9);
    cc_update_derived(st, sim->P);
    ck_assert_double_eq_tol(st->spring[2], -2, 1e-12);
    ck_assert_int_eq(cc_stage_cil(sim, &cil_err), 1);
    ck_assert_int_eq(st->p[0], 1);
    ck_assert_int_eq(st->p[1], 1); /* not in a pair: untouched */
    ck_assert_int_eq(st->p[2], -1);
    cc_test_boundary_free(&ring);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* Where a relocated adhesion goes: back-half ratios -1, -0.2 (x7) make the
 * intervals [-1, -0.2] (length 0.8), six empty ones and [-0.2, 0] (length
 * 0.2), chosen with probability proportional to length, the new ratio drawn
 * from TN(centre, l/8). The relocated ratios are then a mixture: 0.8 of
 * TN(-0.6, 0.1) and 0.2 of TN(-0.1, 0.025), on [-1, 1]; their mean and
 * variance against the mixture's within 4 SE. One eligible adhesion per
 * cell, so no flip. */
START_TEST(test_relocation_intervals)
{
    cc_test_model tm;
    cc_sim *sim = make_sim(&tm, "relocate", 2, 1);
    cc_state *st = &sim->st;
    size_t A = st->A;
    int nb = sim->P->N_back;
    double m1, v1, m2, v2;
    cc_truncnorm_moments(-0.6, 0.1, -1, 1, &m1, &v1);
    cc_truncnorm_moments(-0.1, 0.025, -1, 1, &m2, &v2);
    double mean = 0.8 * m1 + 0.2 * m2;
    double var = 0.8 * (v1 + m1 * m1) + 0.2 * (v2 + m2 * m2) - mean * mean;
    double sum = 0, sum_sq = 0;
    long count = 0;
    for (int rep = 0; rep < 10000; rep++) {
        head_on_pair(sim);
        /* ratios by hand (Eq 3 may put a front one at r <= 0, 4 sigma out) */
        for (size_t j = 0; j < 2; j++)
            for (size_t i = 1; i + 1 < A; i++) {
                st->r[j * A + i] = i < (size_t)nb ? -0.2 : 0.5;
                st->s[j * A + i] = place(st, j, i);
            }
        detach_front(sim, 0, 1);
        detach_front(sim, 1, 1);
        cc_update_derived(st, sim->P);
        double before[36];
        for (size_t i = 0; i < 2 * A; i++)
            before[i] = st->r[i];
        ck_assert_int_eq(cc_stage_cil(sim, &cil_err), 0);
        int moved = 0;
        for (size_t i = 0; i < 2 * A; i++) {
            if (st->r[i] == before[i]) continue;
            moved++;
            ck_assert(!st->att[i]);
            sum += st->r[i];
            sum_sq += st->r[i] * st->r[i];
            count++;
        }
        ck_assert_int_eq(moved, 2);
    }
    double got = sum / (double)count, se = sqrt(var / (double)count);
    double got_var = (sum_sq - count * got * got) / (double)(count - 1);
    /* SE of a variance estimate, sqrt((m4 - var^2) / n), with the mixture's
     * fourth central moment sum_k w_k (3 v_k^2 + 6 v_k d_k^2 + d_k^4),
     * d_k = m_k - mean (both components are 4 sigma inside [-1, 1]) */
    double d1 = m1 - mean, d2 = m2 - mean;
    double m4 = 0.8 * (3 * v1 * v1 + 6 * v1 * d1 * d1 + d1 * d1 * d1 * d1) +
                0.2 * (3 * v2 * v2 + 6 * v2 * d2 * d2 + d2 * d2 * d2 * d2);
    double se_var = sqrt((m4 - var * var) / (double)count);
    ck_assert_msg(fabs(got - mean) <= 4 * se, "relocated mean %.5f, expected %.5f (SE %.2g)", got,
                  mean, se);
    ck_assert_msg(fabs(got_var - var) <= 4 * se_var,
                  "relocated variance %.5f, expected %.5f (SE %.2g)", got_var, var, se_var);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* With t = -2 nN, k_r = K' exp(2/1.5): over many independent trials the
 * fraction of eligible adhesions relocated in one step is P(k_r, dt) in the
 * run's form, within 4 binomial SE: K' = 1/min (k_r dt = 0.038), and K' =
 * 20/min (k_r dt = 0.76), where the linear 0.76 and the exact 0.53 differ. */
START_TEST(test_relocation_rate)
{
    static const char *k_prime[] = {"1", "20", "20"};
    static const char *form[] = {"linear", "linear", "exact"};
    cc_test_model tm;
    cc_sim *sim = make_sim_form(&tm, "relocate", 2, k_prime[_i], form[_i]);
    cc_state *st = &sim->st;
    size_t A = st->A;
    long trials = 0, moved = 0;
    for (int rep = 0; rep < 4000; rep++) {
        head_on_pair(sim);
        detach_front(sim, 0, 1);
        detach_front(sim, 1, 1);
        cc_update_derived(st, sim->P);
        double before[36];
        for (size_t i = 0; i < 2 * A; i++)
            before[i] = st->r[i];
        cc_stage_cil(sim, &cil_err);
        for (size_t i = 0; i < 2 * A; i++)
            moved += st->r[i] != before[i];
        trials += 2;
    }
    double q = strtod(k_prime[_i], NULL) * exp(2 / 1.5) * sim->dt; /* F_CIL = 1.5 nN */
    double pe = _i == 2 ? 1 - exp(-q) : fmin(1, q);
    double frac = (double)moved / (double)trials, se = sqrt(pe * (1 - pe) / (double)trials);
    ck_assert_msg(fabs(frac - pe) <= 4 * se, "relocated %.5f, expected %.5f (SE %.2g)", frac, pe,
                  se);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* head_stop_only: head stopping but no relocation stage, so two cells head
 * on never flip, however long they push. */
START_TEST(test_head_stop_only_never_flips)
{
    const char *sets[] = {"mechanisms.cil.plugin=head_stop_only"};
    cc_test_model tm;
    cc_test_model_load(&tm, "two_cells_head_on", sets, 1);
    for (long sample = 0; sample < 5; sample++) {
        cc_sim *sim = cc_test_sim(&tm, 1, sample, 0);
        ck_assert_int_eq(sim->plan.cil_stage, 0);
        ck_assert_int_eq(sim->plan.head_factor, 1);
        int head_stopped = 0;
        for (int step = 0; step < 3000; step++) {
            cc_test_run(sim, 1);
            ck_assert_int_eq(sim->st.p[0], 1);
            ck_assert_int_eq(sim->st.p[1], -1);
            head_stopped |= sim->st.head_force[0] <= -sim->P->F_hs;
        }
        ck_assert_int_eq(sim->totals.flips, 0);
        ck_assert(head_stopped); /* they did push head to head */
        cc_sim_free(sim);
    }
    cc_test_model_free(&tm);
}
END_TEST

/* flip_one (SI §2 scheme) with a certain event: every stage with a
 * compressed head-to-head pair flips exactly one partner, relocating no
 * adhesion (every r only changes sign), and over many samples either partner
 * is chosen about half the time. Back in the head-on state, the event is
 * drawn again. */
START_TEST(test_flip_one_flips_one_partner)
{
    cc_test_model tm;
    cc_sim_free(make_sim(&tm, "flip_one", 2, 1)); /* loads the model */
    int left_chosen = 0, trials = 400;
    for (int k = 0; k < trials; k++) {
        cc_sim *sim = cc_test_sim(&tm, 77, k, 0);
        cc_state *st = &sim->st;
        size_t A = st->A;
        head_on_pair(sim);
        detach_front(sim, 0, 9);
        detach_front(sim, 1, 9);
        cc_update_derived(st, sim->P);
        double r[2][64];
        for (size_t j = 0; j < 2; j++)
            for (size_t i = 0; i < A; i++)
                r[j][i] = st->r[j * A + i];
        ck_assert_int_eq(cc_stage_cil(sim, &cil_err), 1);
        ck_assert_int_eq(sim->totals.flips, 1);
        ck_assert_int_eq(st->p[0] == 1, st->p[1] == 1); /* one flipped: now the same way */
        size_t flipped = st->p[0] == -1 ? 0 : 1;
        left_chosen += flipped == 0;
        for (size_t j = 0; j < 2; j++)
            for (size_t i = 0; i < A; i++)
                ck_assert_double_eq(st->r[j * A + i], j == flipped ? -r[j][i] : r[j][i]);
        cc_sim_free(sim);
    }
    cc_test_model_free(&tm);
    /* binomial(400, 1/2): SD 10; 5 SD either way */
    ck_assert_int_ge(left_chosen, trials / 2 - 50);
    ck_assert_int_le(left_chosen, trials / 2 + 50);
}
END_TEST

/* flip_one with K' = 1/min: the per-pair event rate follows Eq 7's form,
 * K' exp(|t|/F_CIL), and a compression-free pair never flips. */
START_TEST(test_flip_one_rate)
{
    cc_test_model tm;
    cc_sim *sim = make_sim(&tm, "flip_one", 2, 0);
    double c[2] = {0, 3}, rate[2];
    ck_assert(sim->cil->flip_rate != NULL);
    ck_assert(sim->cil->relocation_rate == NULL);
    sim->cil->flip_rate(sim->mech[CC_KIND_CIL].instance, 2, c, rate);
    ck_assert_double_eq_tol(rate[0], 1.0, 1e-12);
    ck_assert_double_eq_tol(rate[1], exp(3 / 1.5), 1e-12);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* A cil plugin whose table is the ABI 2.0 minimum (its size ends after
 * relocation_rate, before the appended flip_rate) loads: the registry hands
 * out a table of the host's size with flip_rate filled as NULL, and the
 * head-on pair flips by relocation, never through the flip_one path. */
START_TEST(test_old_cil_table_still_loads)
{
    const char *sets[] = {"mechanisms.cil.plugin=" CC_TEST_PLUGIN_DIR "/cil_v1_table.so"};
    cc_test_model tm;
    cc_test_model_load(&tm, "two_cells_head_on", sets, 1);
    const cc_cil_ops *ops = tm.model.mechanism[CC_KIND_CIL].descriptor->ops;
    ck_assert_uint_eq(ops->size, sizeof(cc_cil_ops));
    ck_assert(ops->relocation_rate != NULL);
    ck_assert(ops->flip_rate == NULL);
    cc_sim *sim = cc_test_sim(&tm, 4, 0, 1);
    ck_assert_int_eq(sim->plan.cil_stage, 1);
    cc_test_run(sim, 300);
    ck_assert_int_ge(sim->totals.flips, 1);
    ck_assert(!(sim->st.p[0] == 1 && sim->st.p[1] == -1)); /* no longer head on */
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

static Suite *cil_suite(void)
{
    Suite *s = suite_create("cil");
    TCase *tc = tcase_create("stage4");
    tcase_add_test(tc, test_flip_keeps_world);
    tcase_add_test(tc, test_flip_needs_majority);
    tcase_add_test(tc, test_no_pair_no_relocation);
    tcase_add_test(tc, test_ring_closing_pair);
    tcase_add_test(tc, test_relocation_intervals);
    tcase_add_loop_test(tc, test_relocation_rate, 0, 3);
    tcase_add_test(tc, test_head_stop_only_never_flips);
    tcase_add_test(tc, test_flip_one_flips_one_partner);
    tcase_add_test(tc, test_flip_one_rate);
    tcase_add_test(tc, test_old_cil_table_still_loads);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(cil_suite)
