/* Tests of `plot` (plot.h): every kind writes a valid PNG, SVG and PDF
 * (signature bytes; PNG size from its IHDR chunk), on a synthetic file with
 * a wall release, and so do the profiles and the CSV charts; bad names,
 * samples and chart files are refused without leaving a file. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "h5_read.h"
#include "plot.h"
#include "synth_h5.h"
#include "test_util.h"

static const char model[] = "name: synth_plot\n"
                            "cells: {count: 6}\n"
                            "run: {steps: 40, dt: 0.1}\n"
                            "output: {every: 1}\n";

static char h5_path[64];

static void make_file(void)
{
    synth_path(h5_path, sizeof h5_path, "plot");
    synth_file s;
    synth_open(&s, h5_path, model);
    for (int k = 0; k < 2; k++) {
        synth_begin(&s);
        for (long n = 0; n <= 40; n++) {
            double t = 0.1 * (double)n;
            synth_frame f;
            synth_row(&f, n, t, 6, -37.5 - t * (k + 1), 15 + 0.5 * t, 1);
            for (int i = 0; i < 6; i++) {
                f.polarity[i] = i < 3 ? -1 : 1;
                f.half_length[i] = 4 + 0.1 * (double)((n + i) % 10);
                f.tension[i] = 9 * (1 - (i - 2.5) * (i - 2.5) / 6.25) - 1;
                f.traction[i] = i < 3 ? -2 + 0.5 * i : 0.5 * i - 0.5;
                f.head_force[i] = t < 2 ? -3 : 0;
            }
            synth_frame_write(&s, &f);
        }
        synth_event(&s, 20, 2.0, 3, -1);
        synth_end(&s);
    }
    synth_close(&s);
}

static size_t read_head(const char *path, unsigned char *buf, size_t n)
{
    FILE *f = fopen(path, "rb");
    ck_assert_msg(f != NULL, "%s was not written", path);
    size_t got = fread(buf, 1, n, f);
    fclose(f);
    return got;
}

static uint32_t be32(const unsigned char *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

static const char *const kinds[] = {"polarity", "half-length",    "tension",
                                    "traction", "spring-tension", "com"};

/* a PNG of 960 x 640: signature and IHDR size */
static void check_png(const char *path)
{
    static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    unsigned char head[64];
    size_t n = read_head(path, head, sizeof head);
    ck_assert_uint_ge(n, 24);
    ck_assert_msg(!memcmp(head, sig, 8), "%s: no PNG signature", path);
    ck_assert_msg(!memcmp(head + 12, "IHDR", 4), "%s: no IHDR", path);
    ck_assert_uint_eq(be32(head + 16), 960);
    ck_assert_uint_eq(be32(head + 20), 640);
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    ck_assert_msg(f != NULL, "cannot write %s", path);
    fputs(text, f);
    fclose(f);
}

START_TEST(test_every_kind_every_format)
{
    make_file();
    cc_error err = {{0}};
    cc_h5r *r = cc_h5r_open(h5_path, &err);
    ck_assert_msg(r != NULL, "%s", err.message);
    const char *ext[3] = {"png", "svg", "pdf"};
    for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++)
        for (int e = 0; e < 3; e++) {
            char out[128];
            snprintf(out, sizeof out, "plot-%ld-%s.%s", (long)getpid(), kinds[k], ext[e]);
            ck_assert_msg(cc_plot_figure(r, h5_path, kinds[k], 1, out, &err) == 0, "%s %s: %s",
                          kinds[k], ext[e], err.message);
            unsigned char head[512];
            size_t n = read_head(out, head, sizeof head);
            if (e == 0) {
                check_png(out);
            } else if (e == 1) {
                head[n < sizeof head ? n : sizeof head - 1] = 0;
                ck_assert_msg(!memcmp(head, "<?xml", 5) && strstr((char *)head, "<svg"),
                              "%s: not SVG", out);
                ck_assert_msg(strstr((char *)head, "width=\"960") != NULL, "%s: width", out);
            } else {
                ck_assert_msg(n > 5 && !memcmp(head, "%PDF-", 5), "%s: not PDF", out);
            }
            unlink(out);
        }
    cc_h5r_close(r);
    unlink(h5_path);
    cc_plot_release_caches();
}
END_TEST

START_TEST(test_profiles)
{
    make_file();
    cc_error err = {{0}};
    cc_h5r *r = cc_h5r_open(h5_path, &err);
    ck_assert_msg(r != NULL, "%s", err.message);
    const char *what[2] = {"traction-profile", "tension-profile"};
    for (int k = 0; k < 2; k++) {
        ck_assert(cc_plot_is_profile(what[k]));
        char out[128];
        snprintf(out, sizeof out, "profile-%ld-%s.png", (long)getpid(), what[k]);
        ck_assert_msg(cc_plot_profile(r, h5_path, what[k], out, &err) == 0, "%s: %s", what[k],
                      err.message);
        check_png(out);
        unlink(out);
    }
    char out[64];
    snprintf(out, sizeof out, "profile-%ld-x.png", (long)getpid());
    ck_assert_int_ne(cc_plot_profile(r, h5_path, "tension", out, &err), 0);
    ck_assert_msg(strstr(err.message, "tension-profile") != NULL, "%s", err.message);
    ck_assert_int_ne(access(out, F_OK), 0);
    cc_h5r_close(r);
    unlink(h5_path);
    cc_plot_release_caches();
}
END_TEST

START_TEST(test_charts)
{
    char csv[64], out[64];
    snprintf(csv, sizeof csv, "chart-%ld.csv", (long)getpid());
    snprintf(out, sizeof out, "chart-%ld.png", (long)getpid());
    write_text(csv, "# title: measured against theory\n# x: theory\n# y: measured\n"
                    "# diagonal: yes\nseries,x,y,yerr\nbetter, with a comma,10,11,0.5\n"
                    "better, with a comma,20,19,nan\nnaive,12,11,0.5\nnaive,25,19,1\n");
    const char *what[3] = {"scatter", "errorbar", "histogram"};
    cc_error err = {{0}};
    for (int k = 0; k < 3; k++) {
        ck_assert(cc_plot_is_chart(what[k]));
        ck_assert_msg(cc_plot_chart(csv, what[k], out, &err) == 0, "%s: %s", what[k], err.message);
        check_png(out);
        unlink(out);
    }
    /* one point, one series: still a picture */
    write_text(csv, "series,x,y,yerr\na,1,1,nan\n");
    ck_assert_msg(cc_plot_chart(csv, "histogram", out, &err) == 0, "%s", err.message);
    check_png(out);
    unlink(out);
    unlink(csv);
    cc_plot_release_caches();
}
END_TEST

START_TEST(test_chart_refusals)
{
    char csv[64], out[64];
    snprintf(csv, sizeof csv, "badchart-%ld.csv", (long)getpid());
    snprintf(out, sizeof out, "badchart-%ld.png", (long)getpid());
    static const struct {
        const char *text, *message;
    } bad[] = {
        {"series,x,y\na,1,2\n", "header"},
        {"series,x,y,yerr\na,1,two,0\n", "'two' is not a number"},
        {"series,x,y,yerr\na,1\n", "expected 'series,x,y,yerr'"},
        {"# title: nothing\nseries,x,y,yerr\n", "no data rows"},
        {"", "no header"},
    };
    cc_error err = {{0}};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        write_text(csv, bad[k].text);
        ck_assert_int_ne(cc_plot_chart(csv, "scatter", out, &err), 0);
        ck_assert_msg(strstr(err.message, bad[k].message) != NULL, "case %zu: %s", k, err.message);
        ck_assert_int_ne(access(out, F_OK), 0);
    }
    write_text(csv, "series,x,y,yerr\na,1,1,0\n");
    ck_assert_int_ne(cc_plot_chart(csv, "pie", out, &err), 0);
    ck_assert_msg(strstr(err.message, "scatter") != NULL, "%s", err.message);
    unlink(csv);
    ck_assert_int_ne(cc_plot_chart(csv, "scatter", out, &err), 0);
    ck_assert_msg(strstr(err.message, "cannot open") != NULL, "%s", err.message);
    ck_assert_int_ne(access(out, F_OK), 0);
}
END_TEST

START_TEST(test_refusals)
{
    make_file();
    cc_error err = {{0}};
    cc_h5r *r = cc_h5r_open(h5_path, &err);
    ck_assert_msg(r != NULL, "%s", err.message);
    char out[64];
    snprintf(out, sizeof out, "refused-%ld.png", (long)getpid());
    ck_assert_int_ne(cc_plot_figure(r, h5_path, "velocity", 0, out, &err), 0);
    ck_assert_msg(strstr(err.message, "polarity") != NULL, "%s", err.message);
    ck_assert_int_ne(cc_plot_figure(r, h5_path, "tension", 2, out, &err), 0);
    ck_assert_int_ne(access(out, F_OK), 0);
    ck_assert_int_ne(cc_plot_figure(r, h5_path, "tension", 0, "picture.gif", &err), 0);
    ck_assert_int_eq(cc_plot_format_of("a/b.PNG"), CC_PLOT_PNG);
    ck_assert_int_eq(cc_plot_format_of("a.svg"), CC_PLOT_SVG);
    ck_assert_int_eq(cc_plot_format_of("a.pdf"), CC_PLOT_PDF);
    ck_assert_int_eq(cc_plot_format_of("a.png/x"), -1);
    cc_h5r_close(r);
    unlink(h5_path);
}
END_TEST

START_TEST(test_tick_steps)
{
    ck_assert_double_eq_tol(cc_plot_tick_step(0, 200, 5), 50, 1e-12);
    ck_assert_double_eq_tol(cc_plot_tick_step(-12, 12, 6), 5, 1e-12);
    ck_assert_double_eq_tol(cc_plot_tick_step(4, 5, 10), 0.1, 1e-12);
    double rgb[3];
    cc_plot_cmap(CC_CMAP_DIVERGING, 0.5, rgb); /* zero is white-ish */
    ck_assert(rgb[0] > 0.9 && rgb[1] > 0.9 && rgb[2] > 0.9);
    cc_plot_cmap(CC_CMAP_DIVERGING, 1, rgb); /* positive is red */
    ck_assert(rgb[0] > rgb[2]);
}
END_TEST

static Suite *plot_suite(void)
{
    Suite *s = suite_create("plot");
    TCase *tc = tcase_create("figures");
    tcase_add_test(tc, test_tick_steps);
    tcase_add_test(tc, test_every_kind_every_format);
    tcase_add_test(tc, test_refusals);
    tcase_add_test(tc, test_profiles);
    tcase_add_test(tc, test_charts);
    tcase_add_test(tc, test_chart_refusals);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(plot_suite)
