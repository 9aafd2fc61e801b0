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
#include <sys/wait.h>
#include <unistd.h>

#include "analyze.h"
#include "analyze_files.h"
#include "h5_read.h"
#include "observables.h"
#include "substrate.h"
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

/* ---- substrate --------------------------------------------------------------- */

/* Two substrate profiles of 5 cells (u in um, strain energy in nN um) that
 * alternate over the frames t = 5, 6, ... 10 of the second half (3 frames
 * each), scaled by the sample's factor; every value of the first half is
 * 1000 times it (which must not count; a factor 0 is a rigid substrate). */
static const double sub_u[2][5] = {{0.3, 0.1, -0.05, -0.2, -0.4}, {0.5, 0.2, 0.1, -0.1, -0.6}};
static const double sub_e[2][5] = {{0.02, 0.01, 0.005, 0.01, 0.03}, {0.04, 0.02, 0.01, 0.02, 0.05}};
/* Their time means at factor 1, by hand: mean |u| (1.05/5 + 1.5/5)/2, the
 * largest |u| (0.4 + 0.6)/2, the energy (0.075 + 0.14)/2, the left edge
 * cell (0.3 + 0.5)/2, the right (-0.4 - 0.6)/2, the middle (-0.05 + 0.1)/2. */
static const double sub_base[CC_SUB_CELL_COUNT] = {0.255, 0.5, 0.1075, 0.4, -0.5, 0.025};

static void substrate_file(const char *path, const double *factor, int n_samples)
{
    synth_file s;
    synth_open(&s, path, small_model);
    for (int k = 0; k < n_samples; k++) {
        synth_begin(&s);
        for (long n = 0; n <= 10; n++) {
            synth_frame f;
            synth_row(&f, n, (double)n, 5, 0, 15, 1);
            for (int i = 0; i < 5; i++) {
                f.substrate_u[i] = factor[k] * (n < 5 ? 1000 : sub_u[n % 2][i]);
                f.strain_energy[i] = factor[k] * (n < 5 ? 1000 : sub_e[n % 2][i]);
            }
            synth_frame_write(&s, &f);
        }
        synth_end(&s);
    }
    synth_close(&s);
}

/* The document of `what` for the file at path (a run's file), as text or JSON. */
static char *analyze_text(const char *path, const char *what, int json, int *rc)
{
    char *text = NULL;
    size_t size = 0;
    FILE *out = open_memstream(&text, &size);
    ck_assert_ptr_nonnull(out);
    cc_analyze_options o;
    cc_analyze_options_init(&o);
    cc_error err = {{0}};
    *rc = cc_analyze_path(path, CC_ANALYZE_EVERY_POINT, cc_observable_find(what), &o, json, out,
                          NULL, &err);
    fclose(out);
    if (*rc != 0) {
        free(text);
        return strdup(err.message);
    }
    return text;
}

/* The number after `key` in the row of a comparison named `name`. */
static double row_number(const char *json, const char *name, const char *key)
{
    char want[96];
    snprintf(want, sizeof want, "\"name\": \"%s\"", name);
    const char *row = strstr(json, want);
    ck_assert_msg(row != NULL, "no row %s in %s", name, json);
    snprintf(want, sizeof want, "\"%s\": ", key);
    const char *at = strstr(row, want);
    ck_assert_msg(at != NULL, "no %s in the row %s", key, name);
    return strtod(at + strlen(want), NULL);
}

/* substrate: 3 samples with factors 1, 2, 4: each number is the factor
 * times its time mean, so its mean over samples is 7/3 of it and its SE
 * (SD sqrt(7/3) over sqrt 3) sqrt(7)/3 of it. */
START_TEST(test_substrate)
{
    char path[64];
    synth_path(path, sizeof path, "substrate");
    const double factor[3] = {1, 2, 4};
    substrate_file(path, factor, 3);
    cc_h5r *r = reopen(path);
    cc_substrate_result res;
    cc_error err = {{0}};
    ck_assert_msg(cc_analyze_substrate(r, &res, &err) == 0, "%s", err.message);
    ck_assert_int_eq(res.n_samples, 3);
    ck_assert_int_eq(res.rigid, 0);
    for (int k = 0; k < 3; k++) {
        CLOSE(res.window_start[k], 5, 0);
        ck_assert_int_eq(res.window_frames[k], 6);
        for (int q = 0; q < CC_SUB_CELL_COUNT; q++)
            CLOSE(res.value[q][k], factor[k] * sub_base[q], 1e-12);
    }
    for (int q = CC_SUB_CELL_COUNT; q < CC_SUB_COUNT; q++) /* a file without anchors */
        ck_assert_int_eq(res.stat[q].n, 0);
    for (int q = 0; q < CC_SUB_CELL_COUNT; q++) {
        ck_assert_int_eq(res.stat[q].n, 3);
        CLOSE(res.stat[q].mean, 7.0 / 3 * sub_base[q], 1e-12);
        CLOSE(res.stat[q].sd, sqrt(7.0 / 3) * fabs(sub_base[q]), 1e-12);
        CLOSE(res.stat[q].se, sqrt(7.0) / 3 * fabs(sub_base[q]), 1e-12);
    }
    cc_substrate_result_free(&res);
    cc_h5r_close(r);
    /* the table: the window, the rows, no rigid note; the JSON: the same numbers */
    int rc;
    char *text = analyze_text(path, "substrate", 0, &rc);
    ck_assert_msg(rc == 0, "%s", text);
    ck_assert_msg(strstr(text, "second half of the recorded frames (from t = 5 min") != NULL, "%s",
                  text);
    ck_assert_msg(strstr(text, "elastic energy (nN um)") != NULL, "%s", text);
    ck_assert_msg(strstr(text, "u, left edge cell (um)") != NULL, "%s", text);
    ck_assert_msg(strstr(text, "rigid") == NULL, "%s", text);
    free(text);
    text = analyze_text(path, "substrate", 1, &rc);
    ck_assert_msg(rc == 0, "%s", text);
    ck_assert_msg(strstr(text, "\"rigid\": false") != NULL, "%s", text);
    ck_assert_msg(strstr(text, "\"note\": null") != NULL, "%s", text);
    const char *e = strstr(text, "\"energy\": {");
    ck_assert_msg(e != NULL, "%s", text);
    CLOSE(strtod(strstr(e, "\"mean\": ") + 8, NULL), 7.0 / 3 * 0.1075, 1e-12);
    const char *m = strstr(text, "\"middle_u_per_sample\": [");
    ck_assert_msg(m != NULL, "%s", text);
    CLOSE(strtod(m + strlen("\"middle_u_per_sample\": ["), NULL), 0.025, 1e-12);
    free(text);
    unlink(path);
}
END_TEST

/* substrate, an even count of cells: the middle cell is the mean of the two
 * middle ones; 1 frame's cells u = 1, 2, 4, 8 throughout, energies 1 each. */
START_TEST(test_substrate_even)
{
    char path[64];
    synth_path(path, sizeof path, "substrate-even");
    synth_file s;
    synth_open(&s, path, small_model);
    synth_begin(&s);
    for (long n = 0; n <= 4; n++) {
        synth_frame f;
        synth_row(&f, n, 0.5 * (double)n, 4, 0, 15, 1);
        for (int i = 0; i < 4; i++) {
            f.substrate_u[i] = -(double)(1 << i); /* signed: -1, -2, -4, -8 */
            f.strain_energy[i] = 1;
        }
        synth_frame_write(&s, &f);
    }
    synth_end(&s);
    synth_close(&s);
    cc_h5r *r = reopen(path);
    cc_substrate_result res;
    cc_error err = {{0}};
    ck_assert_msg(cc_analyze_substrate(r, &res, &err) == 0, "%s", err.message);
    CLOSE(res.value[CC_SUB_MIDDLE_U][0], -3, 1e-12);
    CLOSE(res.value[CC_SUB_MEAN_ABS_U][0], 3.75, 1e-12);
    CLOSE(res.value[CC_SUB_MAX_ABS_U][0], 8, 0);
    CLOSE(res.value[CC_SUB_ENERGY][0], 4, 0);
    CLOSE(res.value[CC_SUB_LEFT_EDGE_U][0], -1, 0);
    CLOSE(res.value[CC_SUB_RIGHT_EDGE_U][0], -8, 0);
    CLOSE(res.window_start[0], 1, 0); /* frames 1, 1.5, 2 of 0 ... 2 min */
    ck_assert_int_eq(res.window_frames[0], 3);
    ck_assert(isnan(res.stat[CC_SUB_ENERGY].se)); /* one sample: no SE */
    cc_substrate_result_free(&res);
    cc_h5r_close(r);
    unlink(path);
}
END_TEST

/* A rigid substrate (both columns 0 everywhere) gives the note, in the
 * table instead of the numbers and in the JSON; one value that is not 0,
 * even of the energy and outside the window, makes it elastic. */
START_TEST(test_substrate_rigid)
{
    char path[64];
    synth_path(path, sizeof path, "substrate-rigid");
    for (int elastic = 0; elastic < 2; elastic++) {
        synth_file s;
        synth_open(&s, path, small_model);
        for (int k = 0; k < 2; k++) {
            synth_begin(&s);
            for (long n = 0; n <= 10; n++) {
                synth_frame f;
                synth_row(&f, n, (double)n, 3, 0, 15, 1);
                if (elastic && k == 1 && n == 1) f.strain_energy[2] = 1e-300;
                synth_frame_write(&s, &f);
            }
            synth_end(&s);
        }
        synth_close(&s);
        cc_h5r *r = reopen(path);
        cc_substrate_result res;
        cc_error err = {{0}};
        ck_assert_msg(cc_analyze_substrate(r, &res, &err) == 0, "%s", err.message);
        ck_assert_int_eq(res.rigid, !elastic);
        for (int q = 0; q < CC_SUB_CELL_COUNT; q++)
            CLOSE(res.stat[q].mean, 0, 0);
        cc_substrate_result_free(&res);
        cc_h5r_close(r);
        int rc;
        char *text = analyze_text(path, "substrate", 0, &rc);
        ck_assert_msg(rc == 0, "%s", text);
        int noted = strstr(text, "rigid substrate: the substrate is not displaced") != NULL;
        ck_assert_msg(noted == !elastic, "%s", text);
        ck_assert_msg((strstr(text, "mean |u| over the cells") == NULL) == !elastic, "%s", text);
        free(text);
        text = analyze_text(path, "substrate", 1, &rc);
        ck_assert_msg(rc == 0, "%s", text);
        ck_assert_msg(strstr(text, elastic ? "\"rigid\": false" : "\"rigid\": true") != NULL, "%s",
                      text);
        noted =
            strstr(text, "\"note\": \"rigid substrate: the substrate is not displaced\"") != NULL;
        ck_assert_msg(noted == !elastic, "%s", text);
        free(text);
        unlink(path);
    }
}
END_TEST

/* `cellclutch analyze ARGS` (this build's executable), its standard output
 * and error into the file log: its exit status. */
static int analyze_command(const char *args, const char *log)
{
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "'%s' analyze %s >'%s' 2>&1", CC_EXE, args, log);
    int rc = system(cmd);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
}

/* A file written before the substrate was recorded: the substrate analysis
 * names the file and the missing dataset, and leaves nothing on its output;
 * the other analyses still read it. Values that are not finite are refused. */
START_TEST(test_substrate_missing)
{
    char path[64];
    synth_path(path, sizeof path, "substrate-old");
    const double factor[2] = {1, 2};
    const char *const column[2] = {"substrate_u", "strain_energy"};
    for (int c = 0; c < 2; c++) {
        substrate_file(path, factor, 2);
        synth_drop_column(path, column[c]);
        cc_h5r *r = reopen(path);
        cc_substrate_result res;
        cc_error err = {{0}};
        ck_assert_int_ne(cc_analyze_substrate(r, &res, &err), 0);
        char want[128];
        snprintf(want, sizeof want, "%s:/samples/000000/cells/%s: no such dataset", path,
                 column[c]);
        ck_assert_msg(strstr(err.message, want) != NULL, "%s", err.message);
        cc_speed_result sp;
        ck_assert_msg(cc_analyze_speed(r, 0, &sp, &err) == 0, "%s", err.message);
        cc_speed_result_free(&sp);
        cc_h5r_sample smp;
        ck_assert_msg(cc_h5r_read_sample(r, 1, &smp, &err) == 0, "%s", err.message);
        ck_assert(c == 0 ? !smp.substrate_u && smp.strain_energy
                         : smp.substrate_u && !smp.strain_energy);
        cc_h5r_sample_free(&smp);
        cc_h5r_close(r);
        int rc;
        char *text = analyze_text(path, "substrate", 0, &rc);
        ck_assert_int_eq(rc, CC_ANALYZE_BAD_INPUT);
        ck_assert_msg(strstr(text, want) != NULL, "%s", text);
        free(text);
        /* the command: bad input, exit 2, the same words */
        char args[160], log[80];
        snprintf(args, sizeof args, "%s --what substrate", path);
        snprintf(log, sizeof log, "%s.log", path);
        ck_assert_int_eq(analyze_command(args, log), 2);
        text = cc_test_slurp(log);
        ck_assert_msg(text && strstr(text, want), "%s", text ? text : "(no log)");
        free(text);
        unlink(log);
        unlink(path);
    }
    /* a displacement or an energy that is not finite */
    for (int c = 0; c < 2; c++) {
        synth_file s;
        synth_open(&s, path, small_model);
        synth_begin(&s);
        synth_frame f;
        synth_row(&f, 0, 0, 3, 0, 15, 1);
        (c ? f.strain_energy : f.substrate_u)[1] = c ? INFINITY : NAN;
        synth_frame_write(&s, &f);
        synth_end(&s);
        synth_close(&s);
        cc_h5r *r = reopen(path);
        cc_h5r_sample smp;
        cc_error err = {{0}};
        ck_assert_int_ne(cc_h5r_read_sample(r, 0, &smp, &err), 0);
        char want[64];
        snprintf(want, sizeof want, "cells/%s: row 1 is", column[c]);
        ck_assert_msg(strstr(err.message, want) != NULL, "%s", err.message);
        cc_h5r_close(r);
        unlink(path);
    }
}
END_TEST

/* Two files side by side: A with factors 1, 2, 4 (mean 7/3, SE sqrt(7)/3
 * of each time mean), B with 3, 3, 6 (mean 4, SE 1 of it): B - A is 5/3 of
 * it, its SE sqrt(1 + 7/9) = 4/3 of its size. */
START_TEST(test_substrate_compare)
{
    char a[64], b[64];
    synth_path(a, sizeof a, "substrate-a");
    synth_path(b, sizeof b, "substrate-b");
    const double fa[3] = {1, 2, 4}, fb[3] = {3, 3, 6};
    substrate_file(a, fa, 3);
    substrate_file(b, fb, 3);
    char *text = NULL;
    size_t size = 0;
    FILE *out = open_memstream(&text, &size);
    ck_assert_ptr_nonnull(out);
    cc_analyze_options o;
    cc_analyze_options_init(&o);
    cc_error err = {{0}};
    int rc =
        cc_analyze_compare(a, -1, b, -1, cc_observable_find("substrate"), &o, 1, out, NULL, &err);
    fclose(out);
    ck_assert_msg(rc == 0, "%s", err.message);
    for (int q = 0; q < CC_SUB_CELL_COUNT; q++) { /* the files have no anchors */
        const char *name = cc_substrate_headlines[q];
        double base = sub_base[q];
        CLOSE(row_number(text, name, "mean"), 7.0 / 3 * base, 1e-12); /* A's, first */
        CLOSE(row_number(text, name, "se"), sqrt(7.0) / 3 * fabs(base), 1e-12);
        CLOSE(row_number(text, name, "difference"), 5.0 / 3 * base, 1e-12);
        CLOSE(row_number(text, name, "difference_se"), 4.0 / 3 * fabs(base), 1e-12);
    }
    const char *brow = strstr(strstr(text, "\"name\": \"elastic energy\""), "\"b\": {");
    ck_assert_ptr_nonnull(brow);
    CLOSE(strtod(strstr(brow, "\"mean\": ") + 8, NULL), 4 * 0.1075, 1e-12);
    CLOSE(strtod(strstr(brow, "\"se\": ") + 6, NULL), 0.1075, 1e-12);
    ck_assert_msg(strstr(text, "\"note\"") == NULL, "%s", text); /* neither is rigid */
    free(text);
    /* a rigid A: said beside the table and in A's JSON, the rows still there */
    const double zero[3] = {0, 0, 0};
    substrate_file(a, zero, 3);
    for (int json = 0; json < 2; json++) {
        out = open_memstream(&text, &size);
        ck_assert_ptr_nonnull(out);
        rc = cc_analyze_compare(a, -1, b, -1, cc_observable_find("substrate"), &o, json, out, NULL,
                                &err);
        fclose(out);
        ck_assert_msg(rc == 0, "%s", err.message);
        const char *note = json ? "\"note\": \"rigid substrate: the substrate is not displaced\""
                                : "  A: rigid substrate: the substrate is not displaced\n";
        const char *first = strstr(text, note);
        ck_assert_msg(first && !strstr(first + 1, note), "%s", text);
        if (json) {
            ck_assert_msg(first < strstr(text, "\"b\": {"), "the note is A's: %s", text);
            CLOSE(row_number(text, "elastic energy", "difference"), 4 * 0.1075, 1e-12);
        } else {
            ck_assert_msg(strstr(text, "B: rigid") == NULL, "%s", text);
        }
        free(text);
    }
    unlink(a);
    unlink(b);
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
    tcase_add_test(tc, test_substrate);
    tcase_add_test(tc, test_substrate_even);
    tcase_add_test(tc, test_substrate_rigid);
    tcase_add_test(tc, test_substrate_missing);
    tcase_add_test(tc, test_substrate_compare);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(analyze_suite)
