/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Small statistical versions of three of the paper's claims, with fixed
 * seeds and tolerances from standard errors, each a few seconds: a free
 * cell moves faster on a stiffer substrate (SI Fig 5); a head-on pair always
 * ends with one polarity reversed or both (SI Figs 1-2), with flip_one never
 * both; in a static two-domain cluster the traction is confined to the edges
 * (Fig 2c, e). models/README.md has the full-size measurements. */
#include <math.h>

#include "sim.h"
#include "sim_util.h"
#include "test_util.h"

/* Mean and SE of v[0..n-1]. */
static void mean_se(const double *v, int n, double *mean, double *se)
{
    double s = 0, ss = 0;
    for (int i = 0; i < n; i++)
        s += v[i];
    *mean = s / n;
    for (int i = 0; i < n; i++)
        ss += (v[i] - *mean) * (v[i] - *mean);
    *se = sqrt(ss / (n - 1) / n);
}

/* v1 of a free cell, net displacement over 10 ... 50 min, for n samples. */
static void free_cell_speeds(const char *k_set, double *v, int n)
{
    const char *sets[] = {k_set};
    cc_test_model tm;
    cc_test_model_load(&tm, "single_cell", sets, 1);
    for (int k = 0; k < n; k++) {
        cc_sim *sim = cc_test_sim(&tm, 5, k, 0);
        cc_test_run(sim, 1000);
        double x0 = sim->st.x[0], t0 = sim->time;
        cc_test_run(sim, 4000);
        v[k] = fabs(sim->st.x[0] - x0) / (sim->time - t0);
        cc_sim_free(sim);
    }
    cc_test_model_free(&tm);
}

/* SI Fig 5: v1(k = 2) exceeds v1(k = 0.5) by more than 4 combined SE. */
START_TEST(test_speed_rises_with_k)
{
    enum { N = 40 };
    double soft[N], stiff[N], ms, ss, mh, sh;
    free_cell_speeds("params.k=0.5", soft, N);
    free_cell_speeds("params.k=2", stiff, N);
    mean_se(soft, N, &ms, &ss);
    mean_se(stiff, N, &mh, &sh);
    double se = sqrt(ss * ss + sh * sh);
    ck_assert_msg(mh - ms > 4 * se, "v1(k=2) = %g ± %g, v1(k=0.5) = %g ± %g um/min", mh, sh, ms,
                  ss);
}
END_TEST

/* SI Figs 1-2: 40 head-on pairs (relocate) each end no longer head to head
 * within 30 min: one flipped (both one way: translating) or both
 * (tail to tail: static). With flip_one no sample ever flips both. */
START_TEST(test_head_on_resolves)
{
    const char *plugins[2] = {"mechanisms.cil.plugin=relocate", "mechanisms.cil.plugin=flip_one"};
    for (int c = 0; c < 2; c++) {
        const char *sets[] = {plugins[c]};
        cc_test_model tm;
        cc_test_model_load(&tm, "two_cells_head_on", sets, 1);
        int translating = 0, static_ = 0;
        for (long k = 0; k < 40; k++) {
            cc_sim *sim = cc_test_sim(&tm, 3, k, 0);
            cc_test_run(sim, 3000);
            int p0 = sim->st.p[0], p1 = sim->st.p[1];
            ck_assert_msg(!(p0 == 1 && p1 == -1), "%s sample %ld still head on", plugins[c], k);
            translating += p0 == p1;
            static_ += p0 == -1 && p1 == 1;
            if (c == 1) ck_assert_int_eq(sim->totals.flips, 1);
            cc_sim_free(sim);
        }
        ck_assert_int_eq(translating + static_, 40);
        ck_assert_int_gt(translating, 0);
        cc_test_model_free(&tm);
    }
}
END_TEST

/* Fig 2(c, e): 50 cells in two equal domains (split polarity: a static
 * tug-of-war), no division; over 40 ... 60 min the mean |traction| of the
 * two edge cells exceeds that of the interior (cells 10 ... 39) by more
 * than 4 SE over 4 samples. */
START_TEST(test_traction_at_edges)
{
    const char *sets[] = {"cells.polarity=split"};
    cc_test_model tm;
    cc_test_model_load(&tm, "cluster50_random", sets, 1);
    enum { S = 4 };
    double diff[S];
    for (long k = 0; k < S; k++) {
        cc_sim *sim = cc_test_sim(&tm, 9, k, 0);
        cc_test_run(sim, 4000);
        double edge = 0, inner = 0;
        long frames = 0;
        for (int f = 0; f < 200; f++) {
            cc_test_run(sim, 10);
            size_t n = sim->st.n;
            edge += 0.5 * (fabs(sim->st.traction[0]) + fabs(sim->st.traction[n - 1]));
            double in = 0;
            for (size_t j = 10; j < 40; j++)
                in += fabs(sim->st.traction[j]);
            inner += in / 30;
            frames++;
        }
        diff[k] = (edge - inner) / (double)frames;
        cc_sim_free(sim);
    }
    double m, se;
    mean_se(diff, S, &m, &se);
    ck_assert_msg(m > 4 * se && m > 0, "edge - interior |traction| = %g ± %g nN", m, se);
    cc_test_model_free(&tm);
}
END_TEST

static Suite *claims_suite(void)
{
    Suite *s = suite_create("claims");
    TCase *tc = tcase_create("paper");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_speed_rises_with_k);
    tcase_add_test(tc, test_head_on_resolves);
    tcase_add_test(tc, test_traction_at_edges);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(claims_suite)
