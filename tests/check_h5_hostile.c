/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Hostile HDF5 inputs that h5py cannot write easily, through the HDF5 C
 * API: NULL variable-length strings, fixed-length strings without a
 * terminator and longer than the reader's buffer, strings in odd
 * dataspaces; the reader opening a file image; and the JSON writer's
 * replacement of ill-formed UTF-8. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <hdf5.h>

#include "h5_check.h"
#include "h5_read.h"
#include "json_writer.h"
#include "synth_h5.h"
#include "test_util.h"

static const char small_model[] = "name: synth\n"
                                  "cells: {count: 3, spacing: 15}\n"
                                  "run: {steps: 10, dt: 0.1}\n"
                                  "output: {every: 1}\n";

/* A valid one-sample file at path. */
static void write_valid(const char *path)
{
    synth_file s;
    synth_open(&s, path, small_model);
    synth_begin(&s);
    synth_frame f;
    synth_row(&f, 0, 0, 3, 0, 15, 1);
    synth_frame_write(&s, &f);
    synth_row(&f, 1, 0.1, 3, 1, 15, 1);
    synth_frame_write(&s, &f);
    synth_end(&s);
    synth_close(&s);
}

/* Replace the root attribute `name` of path by a string of type t in space sp. */
static void put_string(const char *path, const char *name, hid_t t, hid_t sp, const void *value)
{
    hid_t f = H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
    ck_assert(f >= 0);
    if (H5Aexists(f, name) > 0) H5Adelete(f, name);
    hid_t a = H5Acreate2(f, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
    ck_assert(a >= 0);
    if (value) ck_assert(H5Awrite(a, t, value) >= 0);
    H5Aclose(a);
    H5Fclose(f);
}

static hid_t vl_string(void)
{
    hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, H5T_VARIABLE);
    H5Tset_cset(t, H5T_CSET_UTF8);
    return t;
}

START_TEST(test_null_vl_string)
{
    char path[64];
    synth_path(path, sizeof path, "nullvl");
    write_valid(path);
    hid_t t = vl_string(), sp = H5Screate(H5S_SCALAR);
    const char *null = NULL;
    put_string(path, "model_name", t, sp, &null);
    cc_error err = {{0}};
    cc_h5r *r = cc_h5r_open(path, &err);
    ck_assert_msg(r != NULL, "%s", err.message);
    ck_assert_str_eq(cc_h5r_get_info(r)->model_name, "");
    cc_h5r_close(r);
    H5Sclose(sp);
    H5Tclose(t);
    unlink(path);
}
END_TEST

START_TEST(test_long_fixed_string_unterminated)
{
    char path[64];
    synth_path(path, sizeof path, "fixed");
    write_valid(path);
    enum { N = 5000 };
    char *text = malloc(N);
    ck_assert(text != NULL);
    memset(text, 'q', N); /* no NUL anywhere */
    hid_t t = H5Tcopy(H5T_C_S1), sp = H5Screate(H5S_SCALAR);
    H5Tset_size(t, N);
    H5Tset_strpad(t, H5T_STR_NULLPAD);
    put_string(path, "model_name", t, sp, text);
    cc_error err = {{0}};
    cc_h5r *r = cc_h5r_open(path, &err);
    ck_assert_msg(r != NULL, "%s", err.message);
    const char *name = cc_h5r_get_info(r)->model_name;
    ck_assert_uint_eq(strlen(name), sizeof cc_h5r_get_info(r)->model_name - 1);
    ck_assert(strspn(name, "q") == strlen(name));
    cc_h5r_close(r);
    H5Sclose(sp);
    H5Tclose(t);
    free(text);
    unlink(path);
}
END_TEST

START_TEST(test_string_shapes_refused)
{
    char path[64];
    synth_path(path, sizeof path, "strshape");
    cc_error err = {{0}};
    /* two VL strings where one is expected */
    write_valid(path);
    hid_t t = vl_string();
    hsize_t two = 2;
    hid_t sp = H5Screate_simple(1, &two, NULL);
    const char *names[2] = {"a", "b"};
    put_string(path, "model_name", t, sp, names);
    ck_assert(cc_h5r_open(path, &err) == NULL);
    ck_assert_msg(strstr(err.message, ":/: attribute 'model_name' holds 2 values where one string "
                                      "was expected"),
                  "%s", err.message);
    H5Sclose(sp);
    /* an empty (null) dataspace */
    write_valid(path);
    sp = H5Screate(H5S_NULL);
    put_string(path, "model_name", t, sp, NULL);
    ck_assert(cc_h5r_open(path, &err) == NULL);
    ck_assert_msg(strstr(err.message, "attribute 'model_name' holds 0 values"), "%s", err.message);
    H5Sclose(sp);
    /* a number where a string is expected, an unsigned 64-bit count */
    write_valid(path);
    sp = H5Screate(H5S_SCALAR);
    uint64_t huge = UINT64_MAX;
    put_string(path, "samples", H5T_NATIVE_UINT64, sp, &huge);
    ck_assert(cc_h5r_open(path, &err) == NULL);
    ck_assert_msg(strstr(err.message, "attribute 'samples' is 18446744073709551615 where one "
                                      "whole number from 0 to 2147483647 was expected"),
                  "%s", err.message);
    H5Sclose(sp);
    H5Tclose(t);
    unlink(path);
}
END_TEST

START_TEST(test_open_image)
{
    char path[64];
    synth_path(path, sizeof path, "image");
    write_valid(path);
    FILE *f = fopen(path, "rb");
    ck_assert(f != NULL);
    static unsigned char buf[1 << 20];
    size_t n = fread(buf, 1, sizeof buf, f);
    fclose(f);
    cc_error err = {{0}};
    cc_h5r *r = cc_h5r_open_image(buf, n, "mem.h5", 0, &err);
    ck_assert_msg(r != NULL, "%s", err.message);
    cc_h5r_sample s;
    ck_assert_msg(cc_h5r_read_sample(r, 0, &s, &err) == 0, "%s", err.message);
    ck_assert_uint_eq(s.n_frames, 2);
    ck_assert_uint_eq(s.n_rows, 6);
    cc_h5r_sample_free(&s);
    cc_h5r_close(r);
    /* a truncated image is refused with the name */
    ck_assert(cc_h5r_open_image(buf, n / 3, "cut.h5", 0, &err) == NULL);
    ck_assert_msg(strstr(err.message, "cut.h5") != NULL, "%s", err.message);
    unlink(path);
}
END_TEST

/* The JSON string cc_json_string writes for s, quotes included. */
static char *json_of(const char *s)
{
    char *out = NULL;
    size_t size = 0;
    FILE *m = open_memstream(&out, &size);
    ck_assert(m != NULL);
    cc_json j;
    cc_json_init(&j, m);
    cc_json_string(&j, s);
    ck_assert(!cc_json_failed(&j));
    fclose(m);
    return out;
}

START_TEST(test_json_utf8)
{
    static const struct {
        const char *in, *out;
    } cases[] = {
        {"plain", "\"plain\""},
        {"caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x99\x82",
         "\"caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x99\x82\""},
        {"a\xff"
         "b",
         "\"a\xef\xbf\xbd"
         "b\""},                                                      /* invalid byte */
        {"\x80", "\"\xef\xbf\xbd\""},                                 /* stray continuation */
        {"\xc0\xaf", "\"\xef\xbf\xbd\xef\xbf\xbd\""},                 /* overlong */
        {"\xed\xa0\x80", "\"\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd\""}, /* surrogate */
        {"\xf4\x90\x80\x80",
         "\"\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd\""},  /* > U+10FFFF */
        {"cut \xe2\x82", "\"cut \xef\xbf\xbd\xef\xbf\xbd\""},      /* cut short at the end */
        {"\x01\x1f\x7f\"\\", "\"\\u0001\\u001f\\u007f\\\"\\\\\""}, /* control characters */
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char *got = json_of(cases[i].in);
        ck_assert_msg(strcmp(got, cases[i].out) == 0, "case %zu: got %s", i, got);
        free(got);
    }
}
END_TEST

static Suite *hostile_suite(void)
{
    Suite *s = suite_create("h5_hostile");
    TCase *tc = tcase_create("reader");
    tcase_add_test(tc, test_null_vl_string);
    tcase_add_test(tc, test_long_fixed_string_unterminated);
    tcase_add_test(tc, test_string_shapes_refused);
    tcase_add_test(tc, test_open_image);
    tcase_add_test(tc, test_json_utf8);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(hostile_suite)
