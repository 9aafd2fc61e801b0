/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The elastic substrate in whole runs (models/MODEL.md §8.1): the rigid
 * limit, statistically (a stiff layer gives the rigid model's single-cell
 * speed v1 and the split cluster's edge traction within 3 standard errors
 * of the difference); a soft layer is displaced under the cluster, with a
 * positive elastic energy; and the force balance of cells and substrate
 * points under --check-invariants through divisions. */
#include <math.h>

#include "sim_util.h"
#include "test_util.h"

/* A stiff layer: point stiffness 2 sqrt(kappa E_h) = 2e5 nN/um against the
 * adhesions' k = 1 nN/um. */
static const char *const stiff_sets[] = {"mechanisms.substrate.plugin=elastic_layer",
                                         "mechanisms.substrate.E_h=1e6",
                                         "mechanisms.substrate.kappa=1e4"};

/* Mean and standard error (test_util.h) of v[0..n). */
static void mean_se(const double *v, int n, double *mean, double *se)
{
    double s = 0, ss = 0;
    for (int i = 0; i < n; i++) {
        s += v[i];
        ss += v[i] * v[i];
    }
    *mean = s / n;
    *se = cc_test_sem(s, ss, n);
}

/* v1 of one sample: the midpoint's speed from 10 min to the end (the first
 * cycles left out), um/min. */
static double single_cell_speed(const cc_test_model *tm, long sample, long steps)
{
    cc_sim *sim = cc_test_sim(tm, 12345, sample, 0);
    long transient = 1000; /* 10 min */
    cc_test_run(sim, transient);
    double x0 = sim->st.x[0];
    cc_test_run(sim, steps - transient);
    double v = (sim->st.x[0] - x0) / ((double)(steps - transient) * sim->dt);
    cc_sim_free(sim);
    return v;
}

START_TEST(test_rigid_limit_single_cell_speed)
{
    enum { SAMPLES = 24, STEPS = 4000 };
    cc_test_model rigid, stiff;
    cc_test_model_load(&rigid, "single_cell", NULL, 0);
    cc_test_model_load(&stiff, "single_cell", stiff_sets, 3);
    double vr[SAMPLES], ve[SAMPLES];
    for (int i = 0; i < SAMPLES; i++) {
        vr[i] = single_cell_speed(&rigid, i, STEPS);
        ve[i] = single_cell_speed(&stiff, i, STEPS);
    }
    double mr, ser, me, see;
    mean_se(vr, SAMPLES, &mr, &ser);
    mean_se(ve, SAMPLES, &me, &see);
    ck_assert_msg(mr > 5 && ser > 0, "the rigid v1 %g +- %g um/min is not the model's", mr, ser);
    ck_assert_msg(fabs(me - mr) < 3 * sqrt(ser * ser + see * see),
                  "v1: stiff layer %.4f +- %.4f, rigid %.4f +- %.4f um/min", me, see, mr, ser);
    cc_test_model_free(&rigid);
    cc_test_model_free(&stiff);
}
END_TEST

/* The split cluster's edge traction (left edge cell, whose front faces
 * out): its time mean over the second half of the run. */
static double edge_traction(const cc_test_model *tm, long sample, long steps)
{
    cc_sim *sim = cc_test_sim(tm, 777, sample, 0);
    cc_test_run(sim, steps / 2);
    double sum = 0;
    for (long s = 0; s < steps / 2; s++) {
        cc_test_run(sim, 1);
        sum += -sim->st.traction[0]; /* pulled left, against its leftward front */
    }
    cc_sim_free(sim);
    return sum / (double)(steps / 2);
}

START_TEST(test_rigid_limit_split_cluster_edge_traction)
{
    enum { SAMPLES = 8, STEPS = 1500 };
    const char *rigid_sets[] = {"cells.count=20", "cells.polarity=split"};
    const char *stiff_split[] = {"cells.count=20", "cells.polarity=split", stiff_sets[0],
                                 stiff_sets[1], stiff_sets[2]};
    cc_test_model rigid, stiff;
    cc_test_model_load(&rigid, "cluster50_random", rigid_sets, 2);
    cc_test_model_load(&stiff, "cluster50_random", stiff_split, 5);
    double tr[SAMPLES], te[SAMPLES];
    for (int i = 0; i < SAMPLES; i++) {
        tr[i] = edge_traction(&rigid, i, STEPS);
        te[i] = edge_traction(&stiff, i, STEPS);
    }
    double mr, ser, me, see;
    mean_se(tr, SAMPLES, &mr, &ser);
    mean_se(te, SAMPLES, &me, &see);
    ck_assert_msg(fabs(mr) > 3 * ser, "the rigid edge traction %g +- %g nN is not resolved", mr,
                  ser);
    ck_assert_msg(fabs(me - mr) < 3 * sqrt(ser * ser + see * see),
                  "edge traction: stiff layer %.4f +- %.4f, rigid %.4f +- %.4f nN", me, see, mr,
                  ser);
    cc_test_model_free(&rigid);
    cc_test_model_free(&stiff);
}
END_TEST

/* A soft layer under a dividing cluster: every stage keeps cells and
 * substrate points in balance (the invariant checker stops the run
 * otherwise), and the substrate is displaced, storing a positive energy. */
START_TEST(test_soft_layer_balance_through_divisions)
{
    const char *sets[] = {"cells.count=20", "mechanisms.substrate.plugin=elastic_layer",
                          "mechanisms.substrate.E_h=20", "mechanisms.substrate.kappa=0.05"};
    cc_test_model tm;
    cc_test_model_load(&tm, "fig4_division_more", sets, 4);
    cc_sim *sim = cc_test_sim(&tm, 99, 0, 1);
    size_t cells_before = sim->st.n;
    cc_test_run(sim, 3000);
    ck_assert_msg(sim->st.n > cells_before, "no division in 30 min: the test needs one");
    cc_frame frame;
    ck_assert_int_eq(cc_sim_frame(sim, &frame), 0);
    double energy = 0, largest = 0;
    for (size_t j = 0; j < frame.n; j++) {
        energy += frame.strain_energy[j];
        largest = fmax(largest, fabs(frame.substrate_u[j]));
    }
    ck_assert_msg(energy > 0, "the layer's energy %g nN um is not positive", energy);
    ck_assert_msg(largest > 1e-3, "the soft layer is hardly displaced (%g um)", largest);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

static Suite *elastic_suite(void)
{
    Suite *s = suite_create("elastic");
    TCase *tc = tcase_create("runs");
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, test_rigid_limit_single_cell_speed);
    tcase_add_test(tc, test_rigid_limit_split_cluster_edge_traction);
    tcase_add_test(tc, test_soft_layer_balance_through_divisions);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(elastic_suite)
