/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Adhesions against models/MODEL.md: the truncated normal (its samples against its
 * moments), Eq 3 placement at the start of a contraction cycle, and the
 * per-step probabilities of detachment (Eq 4) and attachment in both forms
 * of §6. Every statistical check uses a fixed seed and a tolerance of 4
 * standard errors. */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_rng.h>

#include "rng.h"
#include "sim.h"
#include "stages.h"
#include "sim_util.h"
#include "test_util.h"
#include "truncnorm.h"

/* Sample mean and variance against cc_truncnorm_moments, all samples inside
 * [lo, hi]. The variance's standard error uses the sample's fourth central
 * moment: SE(s^2) ~ sqrt((m4 - s^4) / n). */
static void check_truncnorm_case(double mu, double sigma, double lo, double hi, long n)
{
    gsl_rng *rng = cc_rng_alloc(2021, 7);
    double *v = malloc((size_t)n * sizeof *v);
    double sum = 0, sum_sq = 0;
    for (long i = 0; i < n; i++) {
        v[i] = cc_truncnorm(rng, mu, sigma, lo, hi);
        ck_assert_msg(v[i] >= lo && v[i] <= hi, "TN(%g, %g) on [%g, %g] gave %.17g", mu, sigma, lo,
                      hi, v[i]);
        sum += v[i];
        sum_sq += v[i] * v[i];
    }
    double mean = sum / (double)n;
    double m2 = 0, m4 = 0;
    for (long i = 0; i < n; i++) {
        double d = v[i] - mean;
        m2 += d * d;
        m4 += d * d * d * d;
    }
    m2 /= (double)(n - 1);
    m4 /= (double)n;
    double tm, tv;
    cc_truncnorm_moments(mu, sigma, lo, hi, &tm, &tv);
    double se_mean = cc_test_sem(sum, sum_sq, n);
    double se_var = sqrt((m4 - m2 * m2) / (double)n);
    ck_assert_msg(fabs(mean - tm) <= 4 * se_mean,
                  "TN(%g, %g) on [%g, %g]: mean %.6g, expected %.6g (SE %.2g)", mu, sigma, lo, hi,
                  mean, tm, se_mean);
    ck_assert_msg(fabs(m2 - tv) <= 4 * se_var,
                  "TN(%g, %g) on [%g, %g]: variance %.6g, expected %.6g (SE %.2g)", mu, sigma, lo,
                  hi, m2, tv, se_var);
    free(v);
    gsl_rng_free(rng);
}

/* Rejection (most mass inside), inversion in either tail, a centre outside
 * the interval, and the Eq 3 / Eq 7 shapes. */
START_TEST(test_truncnorm_moments)
{
    static const double cases[][4] = {
        {0, 1, -1, 1},          {-7.0 / 8, 1.0 / 32, -1, 1},
        {0.9, 1.0 / 40, -1, 1}, {0.95, 0.2, -1, 1},
        {0, 1, 2, 3},           {0, 1, -3, -2.5},
        {1.5, 0.3, -1, 1},      {-0.4, 0.6, -1, 0},
        {0, 1, 4, 30},          {-0.03, 0.0075, -1, 1},
    };
    const double *c = cases[_i];
    check_truncnorm_case(c[0], c[1], c[2], c[3], 100000);
}
END_TEST

/* The moments themselves at a case with a closed form: TN(0, 1) on [-1, 1]
 * has mean 0 and variance 1 - 2 phi(1) / (2 Phi(1) - 1). */
START_TEST(test_truncnorm_moments_closed_form)
{
    double m, v;
    cc_truncnorm_moments(0, 1, -1, 1, &m, &v);
    double phi1 = exp(-0.5) / sqrt(2 * 3.14159265358979323846), mass = erf(1 / sqrt(2.0));
    ck_assert_double_eq_tol(m, 0, 1e-15);
    ck_assert_double_eq_tol(v, 1 - 2 * phi1 / mass, 1e-14);
    /* a one-sided tail: mean of N(0,1) on [2, inf) is phi(2) / Q(2) */
    cc_truncnorm_moments(0, 1, 2, 60, &m, &v);
    double phi2 = exp(-2.0) / sqrt(2 * 3.14159265358979323846), q2 = 0.5 * erfc(2 / sqrt(2.0));
    ck_assert_double_eq_tol(m, phi2 / q2, 1e-12);
}
END_TEST

/* Eq 3: slot 0 is r = -1, then the back ones i = -N_back+1 .. -1 at
 * TN(i/N_back, 1/(4 N_back)), the front ones i = 1 .. N_front-1 at
 * TN(i/N_front, 1/(4 N_front)), and r = +1 last; every one attached at rest
 * (s = z = x + p r L) and inside the cell. Checked for both polarities, the
 * per-slot statistics over many cycles against the truncated moments. */
START_TEST(test_placement_eq3)
{
    const char *sets[] = {_i ? "cells.polarity=all_left" : "cells.polarity=all_right"};
    cc_test_model tm;
    cc_test_model_load(&tm, "single_cell", sets, 1);
    cc_sim *sim = cc_test_sim(&tm, 3, (long)_i, 0);
    cc_state *st = &sim->st;
    int nb = tm.model.params.N_back, nf = tm.model.params.N_front;
    size_t A = st->A;
    ck_assert_int_eq(A, nb + nf);
    st->x[0] = 12.5;
    st->L[0] = 4.3;
    int p = st->p[0];
    ck_assert_int_eq(p, _i ? -1 : 1);
    long reps = 20000;
    double *sum = calloc(A, sizeof *sum), *sum_sq = calloc(A, sizeof *sum_sq);
    for (long rep = 0; rep < reps; rep++) {
        for (size_t i = 0; i < A; i++)
            st->att[i] = 0;
        cc_place_adhesions(sim, 0);
        ck_assert_int_eq(st->attached[0], (int)A);
        ck_assert_double_eq(st->r[0], -1.0);
        ck_assert_double_eq(st->r[A - 1], 1.0);
        for (size_t i = 0; i < A; i++) {
            double r = st->r[i];
            ck_assert(st->att[i] == 1);
            ck_assert(r >= -1 && r <= 1);
            double z = st->x[0] + p * r * st->L[0];
            ck_assert_double_eq(st->s[i], z);
            ck_assert(z >= cc_left_end(st, 0) && z <= cc_right_end(st, 0));
            sum[i] += r;
            sum_sq[i] += r * r;
        }
    }
    for (size_t slot = 1; slot + 1 < A; slot++) {
        int back = slot < (size_t)nb;
        int i = back ? (int)slot - nb : (int)slot - nb + 1;
        double mu = back ? (double)i / nb : (double)i / nf;
        double sigma = back ? 1.0 / (4.0 * nb) : 1.0 / (4.0 * nf);
        double tm_mean, tm_var;
        cc_truncnorm_moments(mu, sigma, -1, 1, &tm_mean, &tm_var);
        double mean = sum[slot] / (double)reps;
        double var = (sum_sq[slot] - reps * mean * mean) / (double)(reps - 1);
        double se = sqrt(tm_var / (double)reps);
        /* normal-ish: SE of the variance ~ var sqrt(2 / n) */
        double se_var = tm_var * sqrt(2.0 / (double)reps);
        ck_assert_msg(fabs(mean - tm_mean) <= 4 * se, "slot %zu (i = %d): mean %.6g vs %.6g", slot,
                      i, mean, tm_mean);
        ck_assert_msg(fabs(var - tm_var) <= 4 * se_var, "slot %zu (i = %d): var %.6g vs %.6g", slot,
                      i, var, tm_var);
    }
    free(sum);
    free(sum_sq);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* Force levels for the detachment test, nN: k_off dt = K exp(|f|/F_d) dt is
 * 0.1, 0.27, 0.74 and 1.44 at K = 10/min, F_d = 0.75 nN, dt = 0.01 min. */
static const double detach_forces[] = {0, 0.75, -1.5, 2};
#define N_LEVELS 4

static double expected_p(cc_probability_form form, double q)
{
    return form == CC_PROBABILITY_LINEAR ? fmin(1, q) : 1 - exp(-q);
}

/* Eq 4: each attached adhesion under force f detaches in one step with
 * P = min(1, k_off dt) (linear, the paper's) or 1 - exp(-k_off dt) (exact).
 * The force is made by hand: anchor s = z + f/k, so f = k (s - z). Each
 * level's fraction against P within 4 binomial SE; at P = 1 every one. */
START_TEST(test_detach_fraction)
{
    const char *sets[] = {"cells.count=100", "cells.polarity=all_right",
                          _i ? "run.detach_probability=exact" : "run.detach_probability=linear"};
    cc_test_model tm;
    cc_test_model_load(&tm, "single_cell", sets, 3);
    cc_sim *sim = cc_test_sim(&tm, 17, 0, 0);
    cc_state *st = &sim->st;
    cc_probability_form form = _i ? CC_PROBABILITY_EXACT : CC_PROBABILITY_LINEAR;
    ck_assert_int_eq(sim->form, form);
    const cc_params *P = sim->P;
    size_t A = st->A;
    long trials[N_LEVELS] = {0}, detached[N_LEVELS] = {0};
    for (int rep = 0; rep < 60; rep++) {
        for (size_t j = 0; j < st->n; j++) {
            for (size_t i = 0; i < A; i++) {
                size_t a = j * A + i;
                double f = detach_forces[a % N_LEVELS];
                st->s[a] = st->x[j] + st->p[j] * st->L[j] * st->r[a] + f / st->k[j];
                st->att[a] = 1;
            }
        }
        cc_sums_refresh_all(st); /* adhesions set by hand */
        cc_stage_detach(sim);
        for (size_t a = 0; a < st->n * A; a++) {
            trials[a % N_LEVELS]++;
            detached[a % N_LEVELS] += !st->att[a];
        }
    }
    for (int l = 0; l < N_LEVELS; l++) {
        double q = P->K * exp(fabs(detach_forces[l]) / P->F_d) * sim->dt;
        double pe = expected_p(form, q), frac = (double)detached[l] / (double)trials[l];
        double se = sqrt(pe * (1 - pe) / (double)trials[l]);
        if (pe == 1)
            ck_assert_int_eq(detached[l], trials[l]);
        else
            ck_assert_msg(fabs(frac - pe) <= 4 * se,
                          "f = %g: detached %.5f, expected %.5f (SE %.2g)", detach_forces[l], frac,
                          pe, se);
    }
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* Attachment: each detached adhesion attaches with P(K, dt), anchored where
 * it is (no force), and the cell's attached count follows; both forms, at
 * K dt = 0.1 and at K dt = 2 (linear: P = 1, every one). */
START_TEST(test_attach_fraction)
{
    const char *sets[] = {"cells.count=100", "cells.polarity=all_left",
                          _i % 2 ? "run.detach_probability=exact" : "run.detach_probability=linear",
                          "params.K=200"};
    cc_test_model tm;
    cc_test_model_load(&tm, "single_cell", sets, _i < 2 ? 3 : 4);
    cc_sim *sim = cc_test_sim(&tm, 19, 0, 0);
    cc_state *st = &sim->st;
    size_t A = st->A;
    long trials = 0, attached = 0;
    for (int rep = 0; rep < 60; rep++) {
        for (size_t j = 0; j < st->n; j++) {
            st->x[j] += 0.37; /* the cells moved since the adhesions let go */
            for (size_t i = 0; i < A; i++) {
                st->att[j * A + i] = 0;
                st->s[j * A + i] = NAN;
            }
            st->attached[j] = 0;
        }
        cc_sums_refresh_all(st); /* adhesions set by hand */
        cc_stage_attach(sim);
        for (size_t j = 0; j < st->n; j++) {
            int count = 0;
            for (size_t i = 0; i < A; i++) {
                size_t a = j * A + i;
                trials++;
                if (!st->att[a]) continue;
                count++;
                attached++;
                ck_assert_double_eq(st->s[a], st->x[j] + st->p[j] * st->L[j] * st->r[a]);
            }
            ck_assert_int_eq(st->attached[j], count);
        }
    }
    double q = sim->P->K * sim->dt;
    double pe = expected_p(sim->form, q), frac = (double)attached / (double)trials;
    double se = sqrt(pe * (1 - pe) / (double)trials);
    if (pe == 1)
        ck_assert_int_eq(attached, trials);
    else
        ck_assert_msg(fabs(frac - pe) <= 4 * se, "attached %.5f, expected %.5f (SE %.2g)", frac, pe,
                      se);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* cc_rng_threshold: the integer bound T decides u < P as the uniform does,
 * at the edge itself: T's uniform is below P and T + 1's is not, over P
 * from the smallest double to just below 1, exact multiples of 2^-53
 * among them. */
static double uniform_of(uint64_t bits)
{
    return (double)(bits >> 11) * 0x1.0p-53;
}

START_TEST(test_rng_threshold)
{
    gsl_rng *g = cc_rng_alloc(5, 0);
    double edges[] = {0x1.0p-1074, 1e-300, 0x1.0p-53,     0x1.8p-53,
                      0.1,         0.5,    1 - 0x1.0p-53, nextafter(1, 0)};
    for (int t = 0; t < 20000; t++) {
        double P = t < 8   ? edges[t]
                   : t % 2 ? gsl_rng_uniform_pos(g)
                           : ldexp((double)(1 + gsl_rng_get(g) % 4096), -12);
        uint64_t T = cc_rng_threshold(P);
        ck_assert_msg(uniform_of(T) < P, "P = %a: T = %llx is not below", P, (unsigned long long)T);
        ck_assert_msg(uniform_of(T + 1) >= P, "P = %a: T + 1 is below", P);
    }
    ck_assert_uint_eq(cc_rng_threshold(1), UINT64_MAX);
    ck_assert_uint_eq(cc_rng_threshold(3), UINT64_MAX);
    gsl_rng_free(g);
}
END_TEST

static Suite *adhesions_suite(void)
{
    Suite *s = suite_create("adhesions");
    TCase *tc = tcase_create("laws");
    tcase_add_loop_test(tc, test_truncnorm_moments, 0, 10);
    tcase_add_test(tc, test_truncnorm_moments_closed_form);
    tcase_add_loop_test(tc, test_placement_eq3, 0, 2);
    tcase_add_loop_test(tc, test_detach_fraction, 0, 2);
    tcase_add_loop_test(tc, test_attach_fraction, 0, 4);
    tcase_add_test(tc, test_rng_threshold);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(adhesions_suite)
