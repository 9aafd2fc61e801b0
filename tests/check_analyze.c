/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of the observables (analyze.h) and the reader (h5_read.h) on
 * synthetic output files whose answers are known by construction: a cell
 * moving at a set speed with protrusions at a set period, centres of mass
 * moving at set rates, a fixed traction profile, cells activated at set
 * times after a wall release, and set final polarities. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "analyze.h"
#include "h5_read.h"
#include "synth_h5.h"
#include "test_util.h"

#define CLOSE(a, b, tol)                                                                           \
    ck_assert_msg(fabs((a) - (b)) <= (tol), "%s = %.12g, expected %.12g", #a, (double)(a),         \
                  (double)(b))

static const char small_model[] = "name: synth\n"
                                  "params: {l0: 10, T_s: 10, F_hs: 1.5, L0: 5, k: 1}\n"
                                  "cells: {count: 8, spacing: 15}\n"
                                  "run: {steps: 50, dt: 0.1}\n"
                                  "output: {every: 1}\n";

static cc_h5r *reopen(const char *path)
{
    cc_error err = {{0}};
    cc_h5r *r = cc_h5r_open(path, &err);
    ck_assert_msg(r != NULL, "%s", err.message);
    return r;
}

/* speed: sample 0 moves at 2 um/min, sample 1 at 4 um/min after a fast
 * transient; protrusions every 0.5 min (sample 0) and 0.25 min (sample 1). */
START_TEST(test_speed)
{
    char path[64];
    synth_path(path, sizeof path, "speed");
    synth_file s;
    synth_open(&s, path, small_model);
    const double v[2] = {2, 4}, period[2] = {0.5, 0.25};
    for (int k = 0; k < 2; k++) {
        synth_begin(&s);
        for (long n = 0; n <= 300; n++) { /* t = 0 ... 30 min */
            double t = 0.1 * (double)n;
            synth_frame f;
            /* 100 um/min during the first 10 min must not count */
            double x = t < 10 ? 100 * t : 1000 + v[k] * (t - 10);
            synth_row(&f, n, t, 1, x, 0, 1);
            synth_frame_write(&s, &f);
        }
        for (int p = 0; p * period[k] <= 30; p++)
            synth_event(&s, p, p * period[k], 0, 0);
        synth_end(&s);
    }
    synth_close(&s);
    cc_h5r *r = reopen(path);
    const cc_h5r_info *in = cc_h5r_get_info(r);
    ck_assert_int_eq(in->samples, 2);
    ck_assert_str_eq(in->model_name, "synth");
    CLOSE(in->dt, 0.1, 0);
    cc_speed_result res;
    cc_error err = {{0}};
    ck_assert_msg(cc_analyze_speed(r, 10, &res, &err) == 0, "%s", err.message);
    CLOSE(res.v1[0], 2, 1e-9);
    CLOSE(res.v1[1], 4, 1e-9);
    CLOSE(res.v1_stat.mean, 3, 1e-9);
    CLOSE(res.v1_stat.se, 1, 1e-9); /* SD sqrt 2, over sqrt 2 */
    CLOSE(res.t_cycle[0], 0.5, 1e-9);
    CLOSE(res.t_cycle[1], 0.25, 1e-9);
    CLOSE(res.t_cycle_stat.mean, 0.375, 1e-9);
    cc_speed_result_free(&res);
    cc_h5r_close(r);
    unlink(path);
}
END_TEST

/* com: three cells; the centre of mass moves at 1 and 3 um/min. */
START_TEST(test_com)
{
    char path[64];
    synth_path(path, sizeof path, "com");
    synth_file s;
    synth_open(&s, path, small_model);
    const double rate[2] = {1, 3};
    for (int k = 0; k < 2; k++) {
        synth_begin(&s);
        for (long n = 0; n <= 20; n++) {
            double t = 0.5 * (double)n;
            synth_frame f;
            synth_row(&f, n, t, 3, -15 + rate[k] * t, 15, -1);
            f.x[0] -= 2; /* uneven cells, same mean shift */
            f.x[2] += 2;
            synth_frame_write(&s, &f);
        }
        synth_end(&s);
    }
    synth_close(&s);
    cc_h5r *r = reopen(path);
    cc_com_result c;
    cc_error err = {{0}};
    ck_assert_msg(cc_analyze_com(r, &c, &err) == 0, "%s", err.message);
    ck_assert_uint_eq(c.n_frames, 21);
    for (size_t f = 0; f < c.n_frames; f++) {
        CLOSE(c.time[f], 0.5 * (double)f, 1e-12);
        CLOSE(c.mean[f], 2 * c.time[f], 1e-9);
        CLOSE(c.sd[f], sqrt(2.0) * c.time[f], 1e-9);
        CLOSE(c.width[f], 30 + 4 + 2 * 4, 1e-9); /* ends 34 apart plus two half-lengths */
        CLOSE(c.width_sd[f], 0, 1e-6);
        CLOSE(c.cells[f], 3, 0);
    }
    cc_com_result_free(&c);
    cc_h5r_close(r);
    unlink(path);
}
END_TEST

/* traction-profile: 6 cells; in the second half the tractions are fixed at
 * -3, -2, -1, 1, 2, 4 (the first half holds junk that must not count). */
START_TEST(test_traction_profile)
{
    char path[64];
    synth_path(path, sizeof path, "traction");
    synth_file s;
    synth_open(&s, path, small_model);
    synth_begin(&s);
    const double tau[6] = {-3, -2, -1, 1, 2, 4};
    for (long n = 0; n <= 40; n++) {
        double t = 0.25 * (double)n; /* 0 ... 10 min: the second half is t >= 5 */
        synth_frame f;
        synth_row(&f, n, t, 6, 0, 15, 1);
        for (int i = 0; i < 6; i++)
            f.traction[i] = t >= 5 ? tau[i] : 1000;
        synth_frame_write(&s, &f);
    }
    synth_end(&s);
    synth_close(&s);
    cc_h5r *r = reopen(path);
    cc_traction_result res;
    cc_error err = {{0}};
    ck_assert_msg(cc_analyze_traction(r, 12, &res, &err) == 0, "%s", err.message);
    ck_assert_uint_eq(res.n, 3); /* half of the cells */
    CLOSE(res.left[0], -3, 1e-12);
    CLOSE(res.left[1], -2, 1e-12);
    CLOSE(res.left[2], -1, 1e-12);
    CLOSE(res.right[0], 4, 1e-12);
    CLOSE(res.right[1], 2, 1e-12);
    CLOSE(res.right[2], 1, 1e-12);
    /* theory, T_s = 10: tau_0 (1 - T/T_s) with T the sum of outer |tau| */
    CLOSE(res.left_theory[0], -3, 1e-12);
    CLOSE(res.left_theory[1], -3 * 0.7, 1e-12);
    CLOSE(res.left_theory[2], -3 * (1 - (3 + 2.1) / 10), 1e-12);
    CLOSE(res.right_theory[1], 4 * 0.6, 1e-12);
    CLOSE(res.right_theory[2], 4 * (1 - (4 + 2.4) / 10), 1e-12);
    cc_traction_result_free(&res);
    cc_h5r_close(r);
    unlink(path);
}
END_TEST

/* release-wave: 8 cells 15 um apart, walls released at t = 1 min; the cell
 * i from its edge becomes active (F_h > -F_hs) at 1.1 + 0.5 i on the left
 * and 1.1 + 0.3 i on the right: speeds 30 and 50 um/min. */
START_TEST(test_release_wave)
{
    char path[64];
    synth_path(path, sizeof path, "release");
    synth_file s;
    synth_open(&s, path, small_model);
    synth_begin(&s);
    for (long n = 0; n <= 50; n++) {
        double t = 0.1 * (double)n;
        synth_frame f;
        synth_row(&f, n, t, 8, -52.5, 15, 1);
        for (int i = 0; i < 8; i++) {
            int from_edge = i < 4 ? i : 7 - i;
            double t_on = 1.1 + (i < 4 ? 0.5 : 0.3) * from_edge;
            f.polarity[i] = i < 4 ? -1 : 1;
            f.head_force[i] = t < t_on - 1e-9 ? -5 : -1; /* -1 > -F_hs: active */
        }
        synth_frame_write(&s, &f);
    }
    synth_event(&s, 10, 1.0, 3, -1);
    synth_end(&s);
    synth_close(&s);
    cc_h5r *r = reopen(path);
    double v;
    ck_assert_int_eq(cc_h5r_param(r, "l0", &v), 0);
    CLOSE(v, 10, 0);
    ck_assert_int_ne(cc_h5r_param(r, "no_such_parameter", &v), 0);
    cc_release_result res;
    cc_error err = {{0}};
    ck_assert_msg(cc_analyze_release(r, 2.0, 0.2, &res, &err) == 0, "%s", err.message);
    CLOSE(res.release_time, 1.0, 1e-12);
    CLOSE(res.spacing, 15, 1e-12);
    CLOSE(res.speed_left[0], 30, 1e-6);
    CLOSE(res.speed_right[0], 50, 1e-6);
    CLOSE(res.speed_stat.mean, 40, 1e-6);
    CLOSE(res.activation[0], 0.1, 1e-9);
    CLOSE(res.activation[3], 1.6, 1e-9);
    CLOSE(res.activation[7], 0.1, 1e-9);
    /* gap l0 - (dx - 2 L0) = 5: naive 15 v1 / 3.5, better 15 v1 / 4.25 */
    CLOSE(res.naive, 30 / 3.5, 1e-9);
    CLOSE(res.better, 30 / 4.25, 1e-9);
    CLOSE(res.division_wave, (10 + 10 + 10) / 0.2, 1e-9);
    cc_release_result_free(&res);
    /* without a release event the analysis refuses, naming the cause */
    cc_h5r_close(r);
    unlink(path);

    synth_open(&s, path, small_model);
    synth_begin(&s);
    synth_frame f;
    synth_row(&f, 0, 0, 4, 0, 15, 1);
    synth_frame_write(&s, &f);
    synth_end(&s);
    synth_close(&s);
    r = reopen(path);
    ck_assert_int_ne(cc_analyze_release(r, NAN, NAN, &res, &err), 0);
    ck_assert_msg(strstr(err.message, "wall release") != NULL, "%s", err.message);
    cc_h5r_close(r);
    unlink(path);
}
END_TEST

/* domains: final polarities [-1 -1 -1 1] (sorted, 0.75) and [-1 1 -1 1]
 * (0.5, not sorted); the earlier frames' polarities must not count. The
 * first cluster stands still, the second moves at 2 um/min and flipped a
 * cell at t = 0.2. */
START_TEST(test_domains)
{
    char path[64];
    synth_path(path, sizeof path, "domains");
    synth_file s;
    synth_open(&s, path, small_model);
    const int final[2][4] = {{-1, -1, -1, 1}, {-1, 1, -1, 1}};
    for (int k = 0; k < 2; k++) {
        synth_begin(&s);
        synth_frame f;
        for (long n = 0; n < 4; n++) { /* sample 1 moves at 2 um/min */
            synth_row(&f, n, 0.1 * (double)n, 4, k * 0.2 * (double)n, 15, 1);
            synth_frame_write(&s, &f);
        }
        synth_row(&f, 4, 0.4, 4, k * 0.8, 15, 1);
        memcpy(f.polarity, final[k], sizeof final[k]);
        synth_frame_write(&s, &f);
        if (k == 1) synth_event(&s, 2, 0.2, 1, 1);
        synth_end(&s);
    }
    synth_close(&s);
    cc_h5r *r = reopen(path);
    cc_domains_result res;
    cc_error err = {{0}};
    ck_assert_msg(cc_analyze_domains(r, &res, &err) == 0, "%s", err.message);
    CLOSE(res.portion[0], 0.75, 0);
    CLOSE(res.portion[1], 0.5, 0);
    ck_assert_int_eq(res.sorted[0], 1);
    ck_assert_int_eq(res.sorted[1], 0);
    ck_assert_int_eq(res.n_sorted, 1);
    CLOSE(res.portion_stat.mean, 0.625, 1e-12);
    ck_assert_int_eq(res.histogram[7], 1);
    ck_assert_int_eq(res.histogram[5], 1);
    /* over the last quarter (t >= 0.3) sample 0 stands still, sample 1 moves */
    ck_assert_int_eq(res.n_static, 1);
    CLOSE(res.com_speed[0], 0, 1e-12);
    CLOSE(res.com_speed[1], 2, 1e-9);
    ck_assert(isnan(res.last_flip[0]));
    CLOSE(res.last_flip[1], 0.2, 1e-12);
    cc_domains_result_free(&res);
    /* a zero threshold counts none as static */
    ck_assert_msg(cc_analyze_domains_at(r, 0, &res, &err) == 0, "%s", err.message);
    ck_assert_int_eq(res.n_static, 0);
    cc_domains_result_free(&res);
    cc_h5r_close(r);
    unlink(path);
}
END_TEST

/* The reader refuses what is not a complete output file. */
START_TEST(test_reader_refuses)
{
    char path[64];
    synth_path(path, sizeof path, "notes");
    FILE *f = fopen(path, "w");
    ck_assert_ptr_nonnull(f);
    fputs("not HDF5\n", f);
    fclose(f);
    cc_error err = {{0}};
    ck_assert_ptr_null(cc_h5r_open(path, &err));
    ck_assert_msg(strstr(err.message, path) != NULL, "%s", err.message);
    unlink(path);
    ck_assert_ptr_null(cc_h5r_open("no-such-file.h5", &err));
}
END_TEST

START_TEST(test_stat)
{
    const double v[] = {1, 2, 3, NAN, 6};
    cc_stat s = cc_stat_of(v, 5);
    ck_assert_int_eq(s.n, 4);
    CLOSE(s.mean, 3, 1e-12);
    CLOSE(s.sd, sqrt(14.0 / 3), 1e-12);
    CLOSE(s.se, sqrt(14.0 / 3) / 2, 1e-12);
    cc_stat one = cc_stat_of(v, 1);
    ck_assert(isnan(one.sd));
}
END_TEST

/* tension-profile: six cells with midpoint tensions 1 5 9 9 6 2 over the
 * second half (1000 before it); springs 15 - 8 - 10 = -3 nN each. */
START_TEST(test_tension_profile)
{
    char path[64];
    synth_path(path, sizeof path, "tension");
    synth_file s;
    synth_open(&s, path, small_model);
    synth_begin(&s);
    const double T[6] = {1, 5, 9, 9, 6, 2};
    for (long n = 0; n <= 40; n++) {
        double t = 0.25 * (double)n;
        synth_frame f;
        synth_row(&f, n, t, 6, 0, 15, 1);
        for (int i = 0; i < 6; i++)
            f.tension[i] = t >= 5 ? T[i] : 1000;
        synth_frame_write(&s, &f);
    }
    synth_end(&s);
    synth_close(&s);
    cc_h5r *r = reopen(path);
    cc_tension_result res;
    cc_error err = {{0}};
    ck_assert_msg(cc_analyze_tension_profile(r, 12, &res, &err) == 0, "%s", err.message);
    ck_assert_uint_eq(res.n, 3);
    CLOSE(res.left[0], 1, 1e-12);
    CLOSE(res.left[2], 9, 1e-12);
    CLOSE(res.right[0], 2, 1e-12);
    CLOSE(res.right[1], 6, 1e-12);
    CLOSE(res.spring_left[0], -3, 1e-12);
    CLOSE(res.spring_right[1], -3, 1e-12);
    CLOSE(res.mean_stat.mean, 32.0 / 6, 1e-12);
    CLOSE(res.peak, 9, 1e-12);
    ck_assert_int_eq(res.rise, 2); /* (1+2)/2, (5+6)/2 < 0.9 * 9 <= 9 */
    cc_tension_result_free(&res);
    cc_h5r_close(r);
    unlink(path);
}
END_TEST

/* division-wave: eight cells 15 um apart, all protrude at t = 0.5 and cell
 * 7 again at 4.5; cell 3 divides at t = 5. The stalled cells then protrude
 * at 5 + 0.5 i on the left (i = distance in cells: 30 um/min) and 5 + 0.25 i
 * on the right (60 um/min); cell 7 was active, so it does not count (its
 * late protrusion would spoil the fit). Estimate (10 + 10 + 10)/0.2. */
START_TEST(test_division_wave)
{
    char path[64];
    synth_path(path, sizeof path, "divwave");
    synth_file s;
    synth_open(&s, path, small_model);
    synth_begin(&s);
    for (long n = 0; n <= 100; n++) {
        synth_frame f;
        synth_row(&f, n, 0.1 * (double)n, 8, 0, 15, 1);
        synth_frame_write(&s, &f);
    }
    for (long i = 0; i < 8; i++)
        synth_event(&s, 5, 0.5, 0, i);
    synth_event(&s, 45, 4.5, 0, 7);
    cc_event div = {.step = 50, .time = 5.0, .kind = 2, .cell = 3, .other = 8};
    cc_error err = {{0}};
    ck_assert_msg(cc_h5_event(s.h, &div, &err) == 0, "%s", err.message);
    for (long i = 0; i < 3; i++) /* cells 2, 1, 0 */
        synth_event(&s, 55 + 5 * i, 5.5 + 0.5 * (double)i, 0, 2 - i);
    for (long i = 0; i < 4; i++) /* cells 4, 5, 6, 7 */
        synth_event(&s, 52 + 3 * i, 5.25 + 0.25 * (double)i, 0, 4 + i);
    synth_event(&s, 80, 8.0, 0, 7);
    synth_end(&s);
    synth_close(&s);
    cc_h5r *r = reopen(path);
    cc_division_wave_result res;
    ck_assert_msg(cc_analyze_division_wave(r, 2, 0.2, &res, &err) == 0, "%s", err.message);
    ck_assert_int_eq(res.n_divisions, 1);
    ck_assert_int_eq(res.n_fits, 2);
    CLOSE(res.fit_speed[0], 30, 1e-9);
    CLOSE(res.fit_speed[1], 60, 1e-9);
    CLOSE(res.speed_stat.mean, 45, 1e-9);
    CLOSE(res.speed_stat.se, 15, 1e-9);
    CLOSE(res.estimate, 30 / 0.2, 1e-9);
    cc_division_wave_result_free(&res);
    /* a stall window longer than the quiet time leaves nothing to fit */
    ck_assert_msg(cc_analyze_division_wave(r, 5, NAN, &res, &err) == 0, "%s", err.message);
    ck_assert_int_eq(res.n_fits, 0);
    ck_assert(isnan(res.speed_stat.mean));
    cc_division_wave_result_free(&res);
    cc_h5r_close(r);
    unlink(path);
}
END_TEST

/* ring: four cells 19 um apart (springs +1 nN), closed at t = 2; polarities
 * [-1 1 1 1] until t = 4, then all +1 (reversal 2 min after closure); the
 * centre of mass moves at 3 um/min; tensions 0.5 nN; three flips after the
 * closure, one before. */
START_TEST(test_ring)
{
    char path[64];
    synth_path(path, sizeof path, "ring");
    synth_file s;
    synth_open(&s, path, small_model);
    synth_begin(&s);
    for (long n = 0; n <= 100; n++) {
        double t = 0.1 * (double)n;
        synth_frame f;
        synth_row(&f, n, t, 4, 3 * t, 19, 1);
        if (t < 4 - 1e-9) f.polarity[0] = -1;
        for (int i = 0; i < 4; i++)
            f.tension[i] = 0.5;
        synth_frame_write(&s, &f);
    }
    synth_event(&s, 10, 1.0, 1, 0);
    synth_event(&s, 20, 2.0, 4, -1);
    for (int i = 0; i < 3; i++)
        synth_event(&s, 30, 3.0, 1, i);
    synth_end(&s);
    synth_close(&s);
    cc_h5r *r = reopen(path);
    cc_ring_result res;
    cc_error err = {{0}};
    ck_assert_msg(cc_analyze_ring(r, &res, &err) == 0, "%s", err.message);
    CLOSE(res.close_time[0], 2, 1e-12);
    CLOSE(res.order[0], 1, 1e-12);
    CLOSE(res.speed[0], 3, 1e-9);
    CLOSE(res.reversal[0], 2, 1e-9);
    CLOSE(res.spring[0], 1, 1e-9);
    CLOSE(res.tension[0], 0.5, 1e-12);
    ck_assert_int_eq(res.flips[0], 3);
    ck_assert_int_eq(res.n_agree, 1);
    cc_ring_result_free(&res);
    cc_h5r_close(r);
    unlink(path);
    /* without a closure the analysis refuses, naming the cause */
    synth_open(&s, path, small_model);
    synth_begin(&s);
    synth_frame f;
    synth_row(&f, 0, 0, 4, 0, 15, 1);
    synth_frame_write(&s, &f);
    synth_end(&s);
    synth_close(&s);
    r = reopen(path);
    ck_assert_int_ne(cc_analyze_ring(r, &res, &err), 0);
    ck_assert_msg(strstr(err.message, "ring closure") != NULL, "%s", err.message);
    cc_h5r_close(r);
    unlink(path);
}
END_TEST

static Suite *analyze_suite(void)
{
    Suite *s = suite_create("analyze");
    TCase *tc = tcase_create("observables");
    tcase_add_test(tc, test_stat);
    tcase_add_test(tc, test_speed);
    tcase_add_test(tc, test_com);
    tcase_add_test(tc, test_traction_profile);
    tcase_add_test(tc, test_release_wave);
    tcase_add_test(tc, test_domains);
    tcase_add_test(tc, test_tension_profile);
    tcase_add_test(tc, test_division_wave);
    tcase_add_test(tc, test_ring);
    tcase_add_test(tc, test_reader_refuses);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(analyze_suite)
