/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The points of a sweep file read through the output reader
 * (cc_h5r_points, cc_h5r_open_point): each point reads as the run it is
 * (the same frames as `run --set` of its values), its label names its
 * swept values, and a hostile /points group (a wrong count, a point
 * without its index, a soft link, a shard of several) is refused with a
 * message naming the object. */
#include <hdf5.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "h5_read.h"
#include "scratch_folder.h"
#include "test_util.h"

static const char sweep_model[] = "name: pts\n"
                                  "cells: {count: 3, polarity: random}\n"
                                  "run: {steps: 200, samples: 2, seed: 5}\n"
                                  "output: {every: 20}\n"
                                  "sweep:\n"
                                  "  product:\n"
                                  "    params.k: [0.5, 2, 4]\n";

static void sh(const char *fmt, const char *arg)
{
    char cmd[4096], inner[3072];
    snprintf(inner, sizeof inner, fmt, arg);
    snprintf(cmd, sizeof cmd, "cd %s && %s", dir, inner);
    int rc = system(cmd);
    ck_assert_msg(rc == 0, "command failed (%d): %s", rc, cmd);
}

static void write_text(const char *name, const char *text)
{
    FILE *f = fopen(at(name), "w");
    ck_assert_ptr_nonnull(f);
    fputs(text, f);
    fclose(f);
}

static void make_sweep(void)
{
    make_dir("cc_points");
    write_text("pts.yaml", sweep_model);
    sh("%s sweep pts.yaml -q -o sw.h5", CC_EXE);
}

START_TEST(test_points_read_as_runs)
{
    make_sweep();
    sh("%s run pts.yaml -q --set params.k=2 -o k2.h5", CC_EXE);
    cc_error err = {{0}};
    ck_assert_int_eq(cc_h5r_points(at("sw.h5"), &err), 3);
    ck_assert_int_eq(cc_h5r_points(at("k2.h5"), &err), 0);
    ck_assert_ptr_null(cc_h5r_open(at("sw.h5"), &err));
    ck_assert_msg(strstr(err.message, "a sweep file") != NULL, "%s", err.message);
    ck_assert_ptr_null(cc_h5r_open_point(at("k2.h5"), 0, 0, &err));
    ck_assert_msg(strstr(err.message, "has no points") != NULL, "%s", err.message);
    ck_assert_ptr_null(cc_h5r_open_point(at("sw.h5"), 3, 0, &err));
    ck_assert_msg(strstr(err.message, "sw.h5:/points/000003: no such point (the file holds 3") !=
                      NULL,
                  "%s", err.message);
    ck_assert_ptr_null(cc_h5r_open_point(at("sw.h5"), -1, 0, &err));

    const char *labels[3] = {"params.k=0.5", "params.k=2", "params.k=4"};
    for (long p = 0; p < 3; p++) {
        cc_h5r *r = cc_h5r_open_point(at("sw.h5"), p, 0, &err);
        ck_assert_msg(r != NULL, "%s", err.message);
        const cc_h5r_info *in = cc_h5r_get_info(r);
        ck_assert_int_eq(in->point, p);
        ck_assert_int_eq(in->points, 3);
        ck_assert_str_eq(in->sweep, labels[p]);
        ck_assert_int_eq(in->samples, 2);
        ck_assert_str_eq(in->model_name, "pts");
        ck_assert_int_eq(in->exact_probability, 0); /* the paper's linear form, held steps */
        ck_assert_int_eq(in->midstep, 0);
        double k = 0;
        ck_assert_int_eq(cc_h5r_param(r, "k", &k), 0);
        ck_assert_double_eq(k, p == 0 ? 0.5 : p == 1 ? 2 : 4);
        cc_h5r_sample s;
        ck_assert_msg(cc_h5r_read_sample(r, 1, &s, &err) == 0, "%s", err.message);
        ck_assert_uint_eq(s.n_frames, 11);
        cc_h5r_sample_free(&s);
        ck_assert_int_ne(cc_h5r_read_sample(r, 2, &s, &err), 0);
        ck_assert_msg(strstr(err.message, "/points/00000") &&
                          strstr(err.message, "/samples/000002"),
                      "%s", err.message);
        cc_h5r_close(r);
    }

    /* point 1 is the run of its values: the same frames */
    cc_h5r *a = cc_h5r_open_point(at("sw.h5"), 1, 0, &err);
    cc_h5r *b = cc_h5r_open(at("k2.h5"), &err);
    ck_assert_msg(a && b, "%s", err.message);
    cc_h5r_sample sa, sb;
    ck_assert_int_eq(cc_h5r_read_sample(a, 1, &sa, &err), 0);
    ck_assert_int_eq(cc_h5r_read_sample(b, 1, &sb, &err), 0);
    ck_assert_uint_eq(sa.n_rows, sb.n_rows);
    ck_assert(sa.n_rows > 0);
    ck_assert_int_eq(memcmp(sa.x, sb.x, sa.n_rows * sizeof *sa.x), 0);
    cc_h5r_sample_free(&sa);
    cc_h5r_sample_free(&sb);
    cc_h5r_close(a);
    cc_h5r_close(b);
    remove_dir();
}
END_TEST

/* ---- hostile /points -------------------------------------------------------- */

static hid_t open_rw(void)
{
    hid_t f = H5Fopen(at("bad.h5"), H5F_ACC_RDWR, H5P_DEFAULT);
    ck_assert(f >= 0);
    return f;
}

static void put_long(hid_t loc, const char *name, long long v)
{
    if (H5Aexists(loc, name) > 0) H5Adelete(loc, name);
    hid_t sp = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(loc, name, H5T_NATIVE_LLONG, sp, H5P_DEFAULT, H5P_DEFAULT);
    ck_assert(a >= 0);
    ck_assert(H5Awrite(a, H5T_NATIVE_LLONG, &v) >= 0);
    H5Aclose(a);
    H5Sclose(sp);
}

/* Open point `point` of bad.h5 and expect a refusal containing `want`. */
static void refused(long point, const char *want)
{
    cc_error err = {{0}};
    cc_h5r *r = cc_h5r_open_point(at("bad.h5"), point, 0, &err);
    if (r) cc_h5r_close(r);
    ck_assert_msg(r == NULL, "accepted, where '%s' was expected", want);
    ck_assert_msg(strstr(err.message, want) != NULL, "'%s' lacks '%s'", err.message, want);
}

static void fresh_copy(void)
{
    sh("cp sw.h5 bad.h5%s", "");
}

START_TEST(test_hostile_points)
{
    make_sweep();
    cc_error err = {{0}};

    fresh_copy(); /* more points claimed than groups */
    hid_t f = open_rw();
    put_long(f, "points", 7);
    H5Fclose(f);
    refused(0, "attribute 'points' is 7 where one whole number from 1 to 3 was expected");
    ck_assert_int_eq(cc_h5r_points(at("bad.h5"), &err), -1);

    fresh_copy(); /* a point whose index attribute is another's */
    f = open_rw();
    hid_t g = H5Gopen2(f, "points/000001", H5P_DEFAULT);
    put_long(g, "point", 2);
    H5Gclose(g);
    H5Fclose(f);
    refused(1, "bad.h5:/points/000001: attribute 'point' is 2 where one whole number from 1 to 1");
    cc_h5r *r = cc_h5r_open_point(at("bad.h5"), 0, 0, &err);
    ck_assert_msg(r != NULL, "%s", err.message); /* the other points still read */
    cc_h5r_close(r);

    fresh_copy(); /* no swept values */
    f = open_rw();
    g = H5Gopen2(f, "points/000002", H5P_DEFAULT);
    H5Adelete(g, "sweep");
    H5Gclose(g);
    H5Fclose(f);
    refused(2, "bad.h5:/points/000002: no attribute 'sweep'");

    fresh_copy(); /* a point that is a soft link to another */
    f = open_rw();
    H5Ldelete(f, "points/000002", H5P_DEFAULT);
    ck_assert(H5Lcreate_soft("/points/000000", f, "points/000002", H5P_DEFAULT, H5P_DEFAULT) >= 0);
    H5Fclose(f);
    refused(2, "bad.h5:/points/000002: a soft link");

    fresh_copy(); /* a point's run attributes wrong */
    f = open_rw();
    g = H5Gopen2(f, "points/000000", H5P_DEFAULT);
    put_long(g, "samples", 9);
    H5Gclose(g);
    H5Fclose(f);
    refused(0, "bad.h5:/points/000000: attribute 'samples' is 9 but /samples holds 2 groups");

    fresh_copy(); /* a point's sample group missing */
    f = open_rw();
    H5Ldelete(f, "points/000001/samples/000001", H5P_DEFAULT);
    H5Fclose(f);
    refused(1, "bad.h5:/points/000001: attribute 'samples' is 2 but /samples holds 1 groups");

    fresh_copy(); /* a detachment form that is neither */
    f = open_rw();
    g = H5Gopen2(f, "points/000001", H5P_DEFAULT);
    H5Adelete(g, "detach_probability");
    hid_t t = H5Tcopy(H5T_C_S1), sp = H5Screate(H5S_SCALAR);
    H5Tset_size(t, 6);
    hid_t a = H5Acreate2(g, "detach_probability", t, sp, H5P_DEFAULT, H5P_DEFAULT);
    ck_assert(a >= 0 && H5Awrite(a, t, "poison") >= 0);
    H5Aclose(a);
    H5Sclose(sp);
    H5Tclose(t);
    H5Gclose(g);
    H5Fclose(f);
    refused(1, "bad.h5:/points/000001: attribute 'detach_probability' is not 'linear' or 'exact'");

    fresh_copy(); /* one shard of two */
    f = open_rw();
    put_long(f, "shard_count", 2);
    put_long(f, "shard_index", 0);
    H5Fclose(f);
    refused(0, "one shard of a sweep run in 2");
    remove_dir();
}
END_TEST

static Suite *points_suite(void)
{
    Suite *s = suite_create("h5_points");
    TCase *tc = tcase_create("points");
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, test_points_read_as_runs);
    tcase_add_test(tc, test_hostile_points);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(points_suite)
