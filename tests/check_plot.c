/* Tests of `plot` (plot.h): every kind writes a valid PNG, SVG and PDF
 * (signature bytes; PNG size from its IHDR chunk), on a synthetic file with
 * a wall release; bad names and samples are refused without leaving a file. */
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
            ck_assert_msg(cc_plot_figure(r, kinds[k], 1, out, &err) == 0, "%s %s: %s", kinds[k],
                          ext[e], err.message);
            unsigned char head[512];
            size_t n = read_head(out, head, sizeof head);
            if (e == 0) {
                static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
                ck_assert_uint_ge(n, 24);
                ck_assert_msg(!memcmp(head, sig, 8), "%s: no PNG signature", out);
                ck_assert_msg(!memcmp(head + 12, "IHDR", 4), "%s: no IHDR", out);
                ck_assert_uint_eq(be32(head + 16), 960);
                ck_assert_uint_eq(be32(head + 20), 640);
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

START_TEST(test_refusals)
{
    make_file();
    cc_error err = {{0}};
    cc_h5r *r = cc_h5r_open(h5_path, &err);
    ck_assert_msg(r != NULL, "%s", err.message);
    char out[64];
    snprintf(out, sizeof out, "refused-%ld.png", (long)getpid());
    ck_assert_int_ne(cc_plot_figure(r, "velocity", 0, out, &err), 0);
    ck_assert_msg(strstr(err.message, "polarity") != NULL, "%s", err.message);
    ck_assert_int_ne(cc_plot_figure(r, "tension", 2, out, &err), 0);
    ck_assert_int_ne(access(out, F_OK), 0);
    ck_assert_int_ne(cc_plot_figure(r, "tension", 0, "picture.gif", &err), 0);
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
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(plot_suite)
