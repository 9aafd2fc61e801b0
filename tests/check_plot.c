/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of `plot` (plot.h): every kind writes a valid PNG, SVG and PDF
 * (signature bytes; PNG size from its IHDR chunk), on a synthetic file with
 * a wall release, and so do the profiles and the CSV charts; bad names,
 * samples and chart files are refused without leaving a file. Ticks, ranges
 * and colour scales of extreme finite data (constants, 1e-300, ±1.7e308,
 * 1e17 and its next double, subnormals) are bounded and drawn; data that is
 * not finite is refused naming the dataset; hostile chart files are
 * refused naming the line; a failed plot keeps an existing picture. */
#include <float.h>
#include <stddef.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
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
                f.substrate_u[i] = 0.02 * (2.5 - i) * (1 + 0.1 * t); /* the edges pulled in */
                f.strain_energy[i] = 0.001 * (2.5 - i) * (2.5 - i);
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

static const char *const kinds[] = {"polarity",       "half-length",
                                    "tension",        "traction",
                                    "spring-tension", "substrate-displacement",
                                    "strain-energy",  "com",
                                    "speed"};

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
                /* the default page, 10 in wide: 720 pt */
                ck_assert_msg(strstr((char *)head, "width=\"720pt") != NULL, "%s: width", out);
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

/* ---- extreme and hostile data ------------------------------------------------- */

static const double extreme_ranges[][2] = {
    {3, 3},
    {0, 0},
    {-0.0, 0},
    {0, 1e-300},
    {1, 1 + 1e-300},
    {-DBL_MAX, DBL_MAX},
    {DBL_MAX, DBL_MAX},
    {-DBL_MAX, -DBL_MAX / 2},
    {1e17, 1.0000000000000002e17},
    {1e17 - 16, 1e17 + 16},
    {4.9e-324, 1e-323},
    {-4.9e-324, 4.9e-324},
    {0, DBL_MIN},
    {1e300, 1e300 + 1e285},
    {-1e-12, 1e-12},
};

START_TEST(test_ticks_bounded)
{
    for (size_t k = 0; k < sizeof extreme_ranges / sizeof extreme_ranges[0]; k++) {
        double lo = extreme_ranges[k][0], hi = extreme_ranges[k][1];
        cc_plot_range(&lo, &hi, 0.06, 0);
        ck_assert_msg(isfinite(lo) && isfinite(hi) && hi > lo, "range %zu: [%g, %g]", k, lo, hi);
        ck_assert_msg(cc_plot_fraction(lo, lo, hi) == 0, "range %zu: fraction at lo", k);
        double f_hi = cc_plot_fraction(hi, lo, hi);
        ck_assert_msg(fabs(f_hi - 1) < 1e-12, "range %zu: fraction at hi %g", k, f_hi);
        double ticks[CC_PLOT_MAX_TICKS + 1], step;
        for (int target = 1; target <= 12; target++) {
            int n = cc_plot_ticks(lo, hi, target, ticks, CC_PLOT_MAX_TICKS, &step);
            ck_assert_msg(n >= 1 && n <= CC_PLOT_MAX_TICKS, "range %zu: %d ticks", k, n);
            for (int i = 0; i < n; i++) {
                ck_assert(isfinite(ticks[i]));
                if (i) ck_assert_msg(ticks[i] > ticks[i - 1], "range %zu: ticks not increasing", k);
                char label[64];
                cc_plot_tick_label(label, sizeof label, ticks[i], step, fmax(fabs(lo), fabs(hi)));
                ck_assert(label[0] != 0);
            }
        }
    }
    /* no step where the range is too small for one: ends only */
    ck_assert_double_eq(cc_plot_tick_step(0, 4.9e-324, 5), 0);
    ck_assert_double_eq(cc_plot_tick_step(1, 1, 5), 0);
    ck_assert_double_eq(cc_plot_tick_step(0, INFINITY, 5), 0);
    double ticks[CC_PLOT_MAX_TICKS], step;
    ck_assert_int_eq(cc_plot_ticks(1e17, 1.0000000000000002e17, 8, ticks, 50, &step), 2);
    ck_assert_double_eq(step, 0);
    ck_assert_int_eq(cc_plot_ticks(0, NAN, 8, ticks, 50, &step), 0);
    /* the whole range of doubles: nice steps, none lost to an overflowing k * step */
    ck_assert_int_eq(cc_plot_ticks(-DBL_MAX, DBL_MAX, 9, ticks, 50, &step), 7);
    ck_assert_double_eq(step, 5e307);
    ck_assert_double_eq(ticks[6], 1.5e308);
    /* 1e-300 ticks are labelled with their significant digits, not 0.000000 */
    char label[64];
    cc_plot_tick_label(label, sizeof label, 2e-301, 2e-301, 1e-300);
    ck_assert_str_eq(label, "2e-301");
    cc_plot_tick_label(label, sizeof label, -2.5, 0.5, 5);
    ck_assert_str_eq(label, "\xe2\x88\x92"
                            "2.5");
}
END_TEST

/* A sample of 8 frames of 8 cells from x_lo to x_hi (each a quarter of the
 * spacing long), forces of +-value and 0. */
typedef struct test_sample {
    cc_h5r_sample s;
    int64_t cell_off[9], spring_off[9];
    double time[8], x[64], half_length[64], tension[64], traction[64], springs[64], ev_time[1];
    double substrate_u[64], strain_energy[64];
    int polarity[64], ev_kind[1];
} test_sample;

static void make_sample(test_sample *t, double x_lo, double x_hi, double value)
{
    memset(t, 0, sizeof *t);
    cc_h5r_sample *s = &t->s;
    s->n_frames = 8;
    for (int f = 0; f <= 8; f++) {
        t->cell_off[f] = 8 * f;
        t->spring_off[f] = 7 * f;
    }
    for (int f = 0; f < 8; f++)
        t->time[f] = 0.5 * f;
    for (int i = 0; i < 64; i++) {
        double f = (i % 8) / 7.0;
        t->x[i] = x_lo * (1 - f) + x_hi * f;
        t->half_length[i] = 0.25 * (x_hi / 7 - x_lo / 7);
        t->tension[i] = t->traction[i] = t->springs[i] = value * (i % 3 - 1);
        t->substrate_u[i] = t->strain_energy[i] = value * (i % 3 - 1);
        t->polarity[i] = i % 2 ? 1 : -1;
    }
    t->ev_kind[0] = 3;
    t->ev_time[0] = 1;
    s->n_rows = 64;
    s->n_spring_rows = 56;
    s->time = t->time;
    s->cell_offset = t->cell_off;
    s->spring_offset = t->spring_off;
    s->x = t->x;
    s->half_length = t->half_length;
    s->tension = t->tension;
    s->traction = t->traction;
    s->polarity = t->polarity;
    s->spring_tension = t->springs;
    s->substrate_u = t->substrate_u;
    s->strain_energy = t->strain_energy;
    s->n_events = 1;
    s->ev_kind = t->ev_kind;
    s->ev_time = t->ev_time;
}

static const cc_plot_kymo_info kymo_info = {"mem.h5", "extreme", 0.5, 5, 0.2};
static const char *const kymo_kinds[] = {"polarity",     "half-length",    "tension",
                                         "traction",     "spring-tension", "substrate-displacement",
                                         "strain-energy"};
#define N_KYMO_KINDS (sizeof kymo_kinds / sizeof kymo_kinds[0])

/* draw every kymograph of t: all 0 (with cairo without error), or all `want` */
static void draw_all(const test_sample *t, int want, const char *says)
{
    for (size_t k = 0; k < N_KYMO_KINDS; k++) {
        cc_plot p;
        cc_error err = {{0}};
        ck_assert_int_eq(cc_plot_open_image(&p, 960, 640, 0.25, &err), 0);
        int rc = cc_plot_kymograph(&p, &t->s, kymo_kinds[k], &kymo_info, &err);
        if (want == 0) {
            ck_assert_msg(rc == 0, "%s: %s", kymo_kinds[k], err.message);
            ck_assert_int_eq(cairo_status(p.cr), CAIRO_STATUS_SUCCESS);
        } else if (says) {
            ck_assert_msg(rc == want, "%s: rc %d, want %d", kymo_kinds[k], rc, want);
            ck_assert_msg(strstr(err.message, says) && strstr(err.message, "mem.h5"), "%s: %s",
                          kymo_kinds[k], err.message);
        }
        ck_assert_int_eq(cc_plot_end(&p, rc, &err), rc);
    }
}

START_TEST(test_extreme_kymographs)
{
    test_sample t;
    make_sample(&t, 5, 5, 0); /* constant positions, zero cells, zero forces */
    draw_all(&t, 0, NULL);
    make_sample(&t, 1e17, 1e17 + 128, 1e17); /* huge values with a tiny range */
    draw_all(&t, 0, NULL);
    make_sample(&t, -DBL_MAX, DBL_MAX, DBL_MAX); /* the range overflows */
    draw_all(&t, 0, NULL);
    make_sample(&t, 0, 7 * 4.9e-324, 4.9e-324); /* subnormals */
    draw_all(&t, 0, NULL);
    make_sample(&t, 0, 7e-300, 1e-300);
    draw_all(&t, 0, NULL);
    make_sample(&t, 0, 70, 2);
    for (int f = 0; f < 8; f++) /* times spanning every double */
        t.time[f] = -DBL_MAX * (1 - f / 7.0) + DBL_MAX * (f / 7.0);
    draw_all(&t, 0, NULL);
    make_sample(&t, 0, 70, 2);
    for (int f = 0; f < 8; f++)
        t.time[f] = 7; /* all frames at one time */
    draw_all(&t, 0, NULL);
    cc_plot_release_caches();
}
END_TEST

/* Along the middle row of p's image: its red and blue pixels, the last
 * red one's column and the first blue one's. */
typedef struct colours {
    int red, blue, last_red, first_blue;
} colours;

static colours count_colours(cc_plot *p)
{
    cairo_surface_t *img = p->surface;
    cairo_surface_flush(img);
    const unsigned char *data = cairo_image_surface_get_data(img);
    int w = cairo_image_surface_get_width(img), h = cairo_image_surface_get_height(img);
    const unsigned char *row = data + (size_t)(h / 2) * (size_t)cairo_image_surface_get_stride(img);
    colours c = {0, 0, -1, w};
    for (int x = 0; x < w; x++) {
        uint32_t px;
        memcpy(&px, row + 4 * x, sizeof px);
        int r = (px >> 16) & 0xff, b = px & 0xff;
        if (r > b + 60) {
            c.red++;
            c.last_red = x;
        }
        if (b > r + 60) {
            c.blue++;
            if (x < c.first_blue) c.first_blue = x;
        }
    }
    return c;
}

/* substrate-displacement draws grid/u where the file has it: a field
 * pulled towards +x left of 0 and towards -x right of it is red on the
 * left and blue on the right, across the whole grid, where the cells
 * (tiny, near 0, with u = 0 under them) cover almost nothing; without the
 * grid it is the cells' column, white. */
START_TEST(test_substrate_grid_kymograph)
{
    test_sample t;
    make_sample(&t, -0.7, 0.7, 0);
    int64_t grid_off[9];
    double gx[8 * 41], gu[8 * 41];
    for (int f = 0; f <= 8; f++)
        grid_off[f] = 41 * f;
    for (int i = 0; i < 8 * 41; i++) {
        gx[i] = -20 + (i % 41);
        gu[i] = gx[i] < 0 ? 1 : gx[i] > 0 ? -1 : 0;
    }
    for (int with_grid = 1; with_grid >= 0; with_grid--) {
        t.s.grid_offset = with_grid ? grid_off : NULL;
        t.s.grid_x = with_grid ? gx : NULL;
        t.s.grid_u = with_grid ? gu : NULL;
        t.s.n_grid_rows = with_grid ? 8 * 41 : 0;
        cc_plot p;
        cc_error err = {{0}};
        ck_assert_int_eq(cc_plot_open_image(&p, 960, 640, 1, &err), 0);
        ck_assert_msg(cc_plot_kymograph(&p, &t.s, "substrate-displacement", &kymo_info, &err) == 0,
                      "%s", err.message);
        colours c = count_colours(&p);
        if (with_grid)
            ck_assert_msg(c.red > 250 && c.blue > 250 && c.last_red < c.first_blue,
                          "the field: %d red pixels up to column %d, %d blue from %d", c.red,
                          c.last_red, c.blue, c.first_blue);
        else
            ck_assert_msg(c.red + c.blue < 5, "the cells' column (0): %d coloured pixels",
                          c.red + c.blue);
        ck_assert_int_eq(cc_plot_end(&p, 0, &err), 0);
    }
    /* a grid with a non-finite u is refused, naming the dataset */
    gu[5] = NAN;
    t.s.grid_offset = grid_off;
    t.s.grid_x = gx;
    t.s.grid_u = gu;
    t.s.n_grid_rows = 8 * 41;
    cc_plot p;
    cc_error err = {{0}};
    ck_assert_int_eq(cc_plot_open_image(&p, 960, 640, 1, &err), 0);
    int rc = cc_plot_kymograph(&p, &t.s, "substrate-displacement", &kymo_info, &err);
    ck_assert_int_ne(rc, 0);
    ck_assert_msg(strstr(err.message, "grid/u[5]") != NULL, "%s", err.message);
    cc_plot_end(&p, rc, &err);
    cc_plot_release_caches();
}
END_TEST

START_TEST(test_non_finite_refused)
{
    test_sample t;
    make_sample(&t, 0, 70, 2);
    t.x[17] = INFINITY;
    draw_all(&t, CC_PLOT_BAD_DATA, "cells/x[17] = inf");
    make_sample(&t, 0, 70, 2);
    t.time[0] = -INFINITY;
    draw_all(&t, CC_PLOT_BAD_DATA, "frames/time[0] = -inf");
    make_sample(&t, 0, 70, 2);
    t.half_length[3] = NAN;
    draw_all(&t, CC_PLOT_BAD_DATA, "cells/half_length[3]");
    make_sample(&t, 0, 70, 2);
    t.time[5] = 0;
    draw_all(&t, CC_PLOT_BAD_DATA, "must not decrease");
    make_sample(&t, 0, 70, 2);
    t.cell_off[4] = 100;
    draw_all(&t, CC_PLOT_BAD_DATA, "frames/cell_offset[4]");
    make_sample(&t, 0, 70, 2);
    t.ev_time[0] = NAN;
    draw_all(&t, CC_PLOT_BAD_DATA, "events/time[0]");
    /* a quantity that is not finite: refused for its own kymograph only */
    static const struct {
        const char *kind, *dataset;
        size_t offset;
    } q[] = {{"tension", "cells/tension[9]", offsetof(test_sample, tension)},
             {"traction", "cells/traction[9]", offsetof(test_sample, traction)},
             {"spring-tension", "springs/tension[9]", offsetof(test_sample, springs)},
             {"substrate-displacement", "cells/substrate_u[9]", offsetof(test_sample, substrate_u)},
             {"strain-energy", "cells/strain_energy[9]", offsetof(test_sample, strain_energy)}};
    for (size_t k = 0; k < sizeof q / sizeof q[0]; k++) {
        make_sample(&t, 0, 70, 2);
        ((double *)((char *)&t + q[k].offset))[9] = -INFINITY;
        cc_plot p;
        cc_error err = {{0}};
        ck_assert_int_eq(cc_plot_open_image(&p, 960, 640, 0.25, &err), 0);
        int rc = cc_plot_kymograph(&p, &t.s, q[k].kind, &kymo_info, &err);
        ck_assert_int_eq(rc, CC_PLOT_BAD_DATA);
        ck_assert_msg(strstr(err.message, q[k].dataset), "%s", err.message);
        cc_plot_end(&p, rc, &err);
        ck_assert_int_eq(cc_plot_open_image(&p, 960, 640, 0.25, &err), 0);
        rc = cc_plot_kymograph(&p, &t.s, "polarity", &kymo_info, &err);
        ck_assert_msg(rc == 0, "%s", err.message);
        cc_plot_end(&p, rc, &err);
    }
    /* the centre of mass: points that are not finite left out, none refused */
    double time[4] = {0, 1, 2, 3}, mean[4] = {0, INFINITY, 1, NAN}, sd[4] = {1, 1, NAN, 1};
    cc_com_result c = {.n_samples = 2, .n_frames = 4, .time = time, .mean = mean, .sd = sd};
    cc_plot p;
    cc_error err = {{0}};
    ck_assert_int_eq(cc_plot_open_image(&p, 960, 640, 0.25, &err), 0);
    ck_assert_int_eq(cc_plot_com(&p, &c, NULL, "mem.h5", "m", &err), 0);
    ck_assert_int_eq(cairo_status(p.cr), CAIRO_STATUS_SUCCESS);
    cc_plot_end(&p, 0, &err);
    mean[0] = mean[2] = NAN;
    ck_assert_int_eq(cc_plot_open_image(&p, 960, 640, 0.25, &err), 0);
    ck_assert_int_eq(cc_plot_com(&p, &c, NULL, "mem.h5", "m", &err), CC_PLOT_BAD_DATA);
    ck_assert_msg(strstr(err.message, "mem.h5") != NULL, "%s", err.message);
    cc_plot_end(&p, CC_PLOT_BAD_DATA, &err);
    cc_plot_release_caches();
}
END_TEST

static void write_bytes(const char *path, const char *data, size_t n)
{
    FILE *f = fopen(path, "wb");
    ck_assert_msg(f != NULL, "cannot write %s", path);
    ck_assert_uint_eq(fwrite(data, 1, n, f), n);
    fclose(f);
}

static size_t read_all(const char *path, char *buf, size_t size)
{
    FILE *f = fopen(path, "rb");
    if (!f) return 0;
    size_t n = fread(buf, 1, size, f);
    fclose(f);
    return n;
}

START_TEST(test_hostile_csv)
{
    char csv[64], out[64];
    snprintf(csv, sizeof csv, "hostile-%ld.csv", (long)getpid());
    snprintf(out, sizeof out, "hostile-%ld.png", (long)getpid());
    /* an existing picture that every failed plot must leave as it is */
    static const char old[] = "an old picture, not to be touched";
    write_bytes(out, old, sizeof old);
    static const struct {
        const char *text;
        size_t len; /* 0: strlen */
        const char *message;
    } bad[] = {
        {"series,x,y,yerr\na,1,2\0,3\n", 24, ":2: a NUL byte"},
        {"series,x,y,yerr\n\xff\xfe,1,2,3\n", 0, ":2: byte 1 (0xff) is not UTF-8"},
        {"series,x,y,yerr\n\xc0\xaf,1,2,3\n", 0, ":2: byte 1 (0xc0) is not UTF-8"},
        {"series,x,y,yerr\na,1,2\n", 0, ":2: expected 'series,x,y,yerr'"},
        {"series,x,y,yerr\na,1,2,3\nb,x1,2,3\n", 0, ":3: 'x1' is not a number (column x"},
        {"series,x,y,yerr\na,1,INF,nan\n", 0, ":2: 'INF' is not finite (column y"},
        {"series,x,y,yerr\na,-Infinity,1,nan\n", 0, ":2: '-Infinity' is not finite (column x"},
        {"series,x,y,yerr\na,1,2,iNf\n", 0, ":2: 'iNf' is not finite (column yerr"},
        {"series,x,y,yerr\na,1e400,2,0\n", 0, ":2: '1e400' is beyond the range"},
        {"series,x,y,yerr\na,1,,0\n", 0, ":2: '' is not a number (column y"},
        {"", 0, "no header"},
        {"series,x,y,yerr\n", 0, "no data rows"},
        {"\n\n# title: t\n", 0, "no header"},
    };
    cc_error err = {{0}};
    char buf[256];
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        write_bytes(csv, bad[k].text, bad[k].len ? bad[k].len : strlen(bad[k].text));
        int rc = cc_plot_chart(csv, "scatter", out, &err);
        ck_assert_msg(rc == CC_PLOT_BAD_DATA, "case %zu: rc %d (%s)", k, rc, err.message);
        ck_assert_msg(strstr(err.message, bad[k].message) && strstr(err.message, csv),
                      "case %zu: %s", k, err.message);
        ck_assert_uint_eq(read_all(out, buf, sizeof buf), sizeof old);
        ck_assert_msg(!memcmp(buf, old, sizeof old), "case %zu: the old picture changed", k);
    }
    /* a line too long, more points or series than a chart holds */
    static char big[64 * 1024];
    size_t n = (size_t)snprintf(big, sizeof big, "series,x,y,yerr\n");
    memset(big + n, 'a', 5000);
    snprintf(big + n + 5000, sizeof big - n - 5000, ",1,2,3\n");
    write_bytes(csv, big, strlen(big));
    ck_assert_int_eq(cc_plot_chart(csv, "histogram", out, &err), CC_PLOT_BAD_DATA);
    ck_assert_msg(strstr(err.message, ":2: line longer than 4096 bytes"), "%s", err.message);
    FILE *f = fopen(csv, "w");
    ck_assert(f != NULL);
    fputs("series,x,y,yerr\n", f);
    for (int i = 0; i < 5000; i++)
        fprintf(f, "a,%d,1,nan\n", i);
    fclose(f);
    ck_assert_int_eq(cc_plot_chart(csv, "histogram", out, &err), CC_PLOT_BAD_DATA);
    ck_assert_msg(strstr(err.message, ":4098: more than 4096 points"), "%s", err.message);
    f = fopen(csv, "w");
    ck_assert(f != NULL);
    fputs("series,x,y,yerr\n", f);
    for (int i = 0; i < 17; i++)
        fprintf(f, "s%d,%d,1,nan\n", i, i);
    fclose(f);
    ck_assert_int_eq(cc_plot_chart(csv, "errorbar", out, &err), CC_PLOT_BAD_DATA);
    ck_assert_msg(strstr(err.message, ":18: more than 16 series"), "%s", err.message);
    ck_assert_uint_eq(read_all(out, buf, sizeof buf), sizeof old);
    /* nan in any case, quotes, CRLF, subnormals and extremes: drawn */
    static const char *const good[] = {
        "series,x,y,yerr\r\n\"a, \"\"q\"\"\",1,NaN,NAN\r\na,\"2\",3,nan\r\n",
        "series,x,y,yerr\na,1,1e17,nan\na,2,100000000000000016,nan\n",
        "series,x,y,yerr\na,-1.7e308,1.7e308,1e308\nb,1.7e308,-1.7e308,nan\n",
        "series,x,y,yerr\na,4.9e-324,1e-400,nan\na,1e-323,0,nan\n",
        "series,x,y,yerr\na,5,5,0\na,5,5,0\n",
        "series,x,y,yerr\na,nan,nan,nan\n",
        "# diagonal: yes\nseries,x,y,yerr\na,1e308,-1e308,1e308\nb,0,0,0\n",
        "# title: \xe2\x80\x94 ok\nseries,x,y,yerr\n\xc2\xb5,1e-300,2e-300,1e-301\n",
    };
    const char *what[3] = {"scatter", "errorbar", "histogram"};
    for (size_t k = 0; k < sizeof good / sizeof good[0]; k++) {
        write_bytes(csv, good[k], strlen(good[k]));
        for (int w = 0; w < 3; w++) {
            ck_assert_msg(cc_plot_chart(csv, what[w], out, &err) == 0, "good %zu %s: %s", k,
                          what[w], err.message);
            check_png(out);
        }
    }
    unlink(out);
    unlink(csv);
    cc_plot_release_caches();
}
END_TEST

START_TEST(test_failed_plot_keeps_picture)
{
    make_file();
    cc_error err = {{0}};
    cc_h5r *r = cc_h5r_open(h5_path, &err);
    ck_assert_msg(r != NULL, "%s", err.message);
    char out[64];
    snprintf(out, sizeof out, "kept-%ld.png", (long)getpid());
    static const char old[] = "the picture from before";
    write_bytes(out, old, sizeof old);
    /* a sample the file does not hold, a picture in a folder that does not
     * exist, a device as the picture */
    ck_assert_int_ne(cc_plot_figure(r, h5_path, "tension", 7, out, &err), 0);
    ck_assert_int_ne(cc_plot_figure(r, h5_path, "tension", 0, "no-such-folder/x.png", &err), 0);
    ck_assert_int_ne(cc_plot_figure(r, h5_path, "tension", 0, "/dev/null.png", &err), 0);
    ck_assert_msg(strstr(err.message, "/dev") != NULL, "%s", err.message);
    char buf[64];
    ck_assert_uint_eq(read_all(out, buf, sizeof buf), sizeof old);
    ck_assert(!memcmp(buf, old, sizeof old));
    /* a successful plot replaces it */
    ck_assert_msg(cc_plot_figure(r, h5_path, "tension", 0, out, &err) == 0, "%s", err.message);
    check_png(out);
    unlink(out);
    cc_h5r_close(r);
    unlink(h5_path);
    cc_plot_release_caches();
}
END_TEST

START_TEST(test_sizes_parsed)
{
    cc_error err = {{0}};
    double w, h;
    ck_assert_int_eq(cc_plot_parse_size("6x4in", 0, &w, &h, &err), 0);
    ck_assert(w == 6 && h == 4);
    ck_assert_int_eq(cc_plot_parse_size("15x10cm", 0, &w, &h, &err), 0);
    ck_assert(fabs(w - 15 / 2.54) < 1e-12 && fabs(h - 10 / 2.54) < 1e-12);
    ck_assert_int_eq(cc_plot_parse_size("1200x800px", 0, &w, &h, &err), 0);
    ck_assert(fabs(w - 12.5) < 1e-12 && fabs(h - 800 / 96.0) < 1e-12);
    ck_assert_int_eq(cc_plot_parse_size("600x300", 300, &w, &h, &err), 0); /* px at 300 dpi */
    ck_assert(w == 2 && h == 1);
    ck_assert_int_ne(cc_plot_parse_size("6x4", 0, &w, &h, &err), 0);
    ck_assert_msg(strstr(err.message, "did you mean 6x4in?") != NULL, "%s", err.message);
    static const char *const bad[] = {"",          "x",       "6x",     "x4in",
                                      "6x4ft",     "0x4in",   "-6x4in", "6x4inch",
                                      "nanxnanin", "infx4in", "6 x 4in"};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++)
        ck_assert_msg(cc_plot_parse_size(bad[k], 0, &w, &h, &err) != 0, "'%s' accepted", bad[k]);
    cc_plot_style in = {0}, out;
    ck_assert_int_eq(cc_plot_style_check(&in, &out, &err), 0);
    ck_assert(out.width == CC_PLOT_DEFAULT_WIDTH && out.dpi == CC_PLOT_DEFAULT_DPI &&
              out.font_size == CC_PLOT_DEFAULT_FONT);
    in.width = 0.5, in.height = 4;
    ck_assert_int_ne(cc_plot_style_check(&in, &out, &err), 0);
    in.width = 4, in.dpi = 5;
    ck_assert_int_ne(cc_plot_style_check(&in, &out, &err), 0);
    in.dpi = 2400, in.width = 8; /* 19200 px */
    ck_assert_int_ne(cc_plot_style_check(&in, &out, &err), 0);
    in.dpi = 300, in.font_size = 100;
    ck_assert_int_ne(cc_plot_style_check(&in, &out, &err), 0);
}
END_TEST

/* a PNG of --size 2x1.5in at 150 dpi: 300 x 225 pixels, and the pHYs chunk
 * after the header saying 150 dpi (5906 pixels per metre) */
START_TEST(test_png_size_and_dpi)
{
    make_file();
    cc_error err = {{0}};
    cc_h5r *r = cc_h5r_open(h5_path, &err);
    ck_assert_msg(r != NULL, "%s", err.message);
    cc_plot_source src = {r, h5_path, NULL, NULL};
    cc_plot_style style = {.width = 2, .height = 1.5, .dpi = 150, .font_size = 6};
    char out[64];
    snprintf(out, sizeof out, "dpi-%ld.png", (long)getpid());
    const char *const what[] = {"tension", "com", "speed", "tension-profile"};
    for (int k = 0; k < 4; k++) {
        int rc = k == 3 ? cc_plot_profile_style(&src, what[k], out, &style, &err)
                        : cc_plot_figure_style(&src, what[k], 0, out, &style, &err);
        ck_assert_msg(rc == 0, "%s: %s", what[k], err.message);
        unsigned char head[64];
        ck_assert_uint_ge(read_head(out, head, sizeof head), 54);
        ck_assert_uint_eq(be32(head + 16), 300);
        ck_assert_uint_eq(be32(head + 20), 225);
        ck_assert_uint_eq(be32(head + 33), 9);
        ck_assert(!memcmp(head + 37, "pHYs", 4));
        ck_assert_uint_eq(be32(head + 41), 5906);
        ck_assert_uint_eq(be32(head + 45), 5906);
        ck_assert_uint_eq(head[49], 1);
        /* cairo reads it back: the chunk does not break the file */
        cairo_surface_t *img = cairo_image_surface_create_from_png(out);
        ck_assert_int_eq(cairo_surface_status(img), CAIRO_STATUS_SUCCESS);
        ck_assert_int_eq(cairo_image_surface_get_width(img), 300);
        cairo_surface_destroy(img);
    }
    unlink(out);
    cc_h5r_close(r);
    unlink(h5_path);
    cc_plot_release_caches();
}
END_TEST

static size_t count_of(const char *text, const char *word)
{
    size_t n = 0;
    for (const char *s = strstr(text, word); s; s = strstr(s + 1, word))
        n++;
    return n;
}

/* SVG text is <text> elements, XML-escaped, with no glyph outlines; a
 * title's control characters are shown as '?'; several sources give one
 * legend entry each */
START_TEST(test_svg_text)
{
    make_file();
    cc_error err = {{0}};
    cc_h5r *r = cc_h5r_open(h5_path, &err);
    ck_assert_msg(r != NULL, "%s", err.message);
    char out[64];
    snprintf(out, sizeof out, "text-%ld.svg", (long)getpid());
    cc_plot_style style = {.title = "T < 1 & x > \"2\"\x01"};
    cc_plot_source src[3] = {{r, h5_path, NULL, "first run"},
                             {r, h5_path, NULL, "second run"},
                             {r, h5_path, NULL, "third run"}};
    for (int k = 0; k < 3; k++) {
        int rc = k == 0   ? cc_plot_figure_style(&src[0], "traction", 0, out, &style, &err)
                 : k == 1 ? cc_plot_curves(src, 3, "overlay", "com", out, NULL, &err)
                          : cc_plot_profiles(src, 3, NULL, "traction-profile", out, NULL, &err);
        ck_assert_msg(rc == 0, "%d: %s", k, err.message);
        char *svg = cc_test_slurp(out);
        ck_assert_msg(svg != NULL, "%s", out);
        ck_assert_msg(strstr(svg, "glyph") == NULL, "%d: glyph outlines", k);
        ck_assert_uint_ge(count_of(svg, "<text "), 10);
        ck_assert_uint_eq(count_of(svg, "<text "), count_of(svg, "</text>"));
        if (k == 0) {
            ck_assert_msg(strstr(svg, ">T &lt; 1 &amp; x &gt; &quot;2&quot;?</text>") != NULL,
                          "the title as XML text");
            ck_assert(strstr(svg, "colour range") != NULL);
        } else {
            for (int i = 0; i < 3; i++) {
                char entry[64];
                snprintf(entry, sizeof entry, ">%s</text>", src[i].label);
                ck_assert_uint_eq(count_of(svg, entry), 1);
            }
            /* the synthetic file has 2 samples: a warning line */
            ck_assert(strstr(svg, "warning: mean \xc2\xb1 ") != NULL);
        }
        free(svg);
    }
    /* more curves than a figure takes */
    cc_plot_source many[CC_PLOT_MAX_CURVES + 1];
    for (int i = 0; i <= CC_PLOT_MAX_CURVES; i++)
        many[i] = src[0];
    ck_assert_int_ne(cc_plot_curves(many, CC_PLOT_MAX_CURVES + 1, NULL, "com", out, NULL, &err), 0);
    unlink(out);
    cc_h5r_close(r);
    unlink(h5_path);
    cc_plot_release_caches();
}
END_TEST

/* `cellclutch plot ARGS` (this build's executable), its standard error into
 * the file err: its exit status. */
static int plot_command(const char *args, const char *err)
{
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "'%s' plot %s >/dev/null 2>'%s'", CC_EXE, args, err);
    int rc = system(cmd);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
}

/* The substrate's kymographs: the colour bar's label in the SVG text, no
 * rigid warning for an elastic file; a rigid one (every value 0) is drawn
 * with the warning line; a file without the dataset is refused naming it,
 * and no picture is left. */
START_TEST(test_substrate_kymographs)
{
    make_file();
    cc_error err = {{0}};
    cc_h5r *r = cc_h5r_open(h5_path, &err);
    ck_assert_msg(r != NULL, "%s", err.message);
    cc_plot_source src = {r, h5_path, NULL, NULL};
    ck_assert(cc_plot_is_kymograph("substrate-displacement"));
    ck_assert(cc_plot_is_substrate("strain-energy"));
    ck_assert(!cc_plot_is_substrate("traction"));
    char out[64];
    snprintf(out, sizeof out, "substrate-%ld.svg", (long)getpid());
    static const struct {
        const char *what, *label;
    } kind[2] = {{"substrate-displacement", ">substrate displacement (\xc2\xb5m)</text>"},
                 {"strain-energy", ">strain energy (nN\xc2\xb7\xc2\xb5m)</text>"}};
    for (int k = 0; k < 2; k++) {
        ck_assert_msg(cc_plot_figure_style(&src, kind[k].what, 1, out, NULL, &err) == 0, "%s: %s",
                      kind[k].what, err.message);
        char *svg = cc_test_slurp(out);
        ck_assert_ptr_nonnull(svg);
        ck_assert_msg(strstr(svg, kind[k].label) != NULL, "%s: no colour bar label", kind[k].what);
        ck_assert(strstr(svg, "rigid") == NULL);
        free(svg);
    }
    ck_assert_int_eq(cc_plot_substrate_rigid(&src, 0, &err), 0);
    cc_h5r_close(r);
    unlink(h5_path);

    /* a rigid substrate */
    synth_file s;
    synth_open(&s, h5_path, model);
    synth_begin(&s);
    for (long n = 0; n <= 10; n++) {
        synth_frame f;
        synth_row(&f, n, 0.1 * (double)n, 6, -37.5, 15, 1);
        synth_frame_write(&s, &f);
    }
    synth_end(&s);
    synth_close(&s);
    r = cc_h5r_open(h5_path, &err);
    ck_assert_msg(r != NULL, "%s", err.message);
    src.r = r;
    for (int k = 0; k < 2; k++) {
        ck_assert_msg(cc_plot_figure_style(&src, kind[k].what, 0, out, NULL, &err) == 0, "%s: %s",
                      kind[k].what, err.message);
        char *svg = cc_test_slurp(out);
        ck_assert_ptr_nonnull(svg);
        ck_assert_msg(strstr(svg, ">warning: rigid substrate: the substrate is not displaced<") !=
                          NULL,
                      "%s: no rigid warning", kind[k].what);
        ck_assert(strstr(svg, kind[k].label) != NULL);
        free(svg);
    }
    ck_assert_int_eq(cc_plot_substrate_rigid(&src, 0, &err), 1);
    cc_h5r_close(r);
    /* the command says so on standard error, and draws */
    char args[256], log[64], want[256];
    snprintf(log, sizeof log, "substrate-%ld.err", (long)getpid());
    snprintf(args, sizeof args, "%s --what substrate-displacement -o %s", h5_path, out);
    unlink(out);
    ck_assert_int_eq(plot_command(args, log), 0);
    char *text = cc_test_slurp(log);
    snprintf(want, sizeof want,
             "cellclutch plot: warning: %s: rigid substrate: the substrate is not displaced",
             h5_path);
    ck_assert_msg(text && strstr(text, want), "%s", text ? text : "(no log)");
    free(text);
    ck_assert_int_eq(access(out, F_OK), 0);
    unlink(out);

    /* a file written before the substrate was recorded */
    synth_drop_column(h5_path, "substrate_u");
    r = cc_h5r_open(h5_path, &err);
    ck_assert_msg(r != NULL, "%s", err.message);
    src.r = r;
    snprintf(out, sizeof out, "substrate-%ld.png", (long)getpid());
    ck_assert_int_eq(cc_plot_figure_style(&src, "substrate-displacement", 0, out, NULL, &err),
                     CC_PLOT_BAD_DATA);
    ck_assert_msg(strstr(err.message, h5_path) && strstr(err.message, "cells/substrate_u"), "%s",
                  err.message);
    ck_assert_int_ne(access(out, F_OK), 0);
    ck_assert_int_eq(cc_plot_substrate_rigid(&src, 0, &err), 0); /* nothing to say rigid */
    snprintf(args, sizeof args, "%s --what substrate-displacement -o %s", h5_path, out);
    ck_assert_int_eq(plot_command(args, log), 2);
    text = cc_test_slurp(log);
    snprintf(want, sizeof want, "cellclutch plot: %s: sample 0 has no cells/substrate_u", h5_path);
    ck_assert_msg(text && strstr(text, want), "%s", text ? text : "(no log)");
    free(text);
    unlink(log);
    ck_assert_int_ne(access(out, F_OK), 0);
    /* the other kymographs of it still draw, strain-energy among them */
    ck_assert_msg(cc_plot_figure_style(&src, "strain-energy", 0, out, NULL, &err) == 0, "%s",
                  err.message);
    check_png(out);
    ck_assert_msg(cc_plot_figure_style(&src, "tension", 0, out, NULL, &err) == 0, "%s",
                  err.message);
    unlink(out);
    cc_h5r_close(r);
    unlink(h5_path);
    cc_plot_release_caches();
}
END_TEST

static void fact(cc_plot_facts *f, const char *key, const char *value)
{
    snprintf(f->key[f->n], sizeof f->key[0], "%s", key);
    snprintf(f->value[f->n], sizeof f->value[0], "%s", value);
    f->n++;
}

/* labels say what differs, titles what is shared */
START_TEST(test_labels)
{
    static cc_plot_facts f[3];
    static const char *const cil[3] = {"relocate", "head_stop_only", "none"};
    for (int i = 0; i < 3; i++) {
        memset(&f[i], 0, sizeof f[i]);
        f[i].point = -1;
        snprintf(f[i].model, sizeof f[i].model, "cluster50_random");
        fact(&f[i], "model", "cluster50_random");
        fact(&f[i], "run.steps", "5000");
        f[i].first_mechanism = f[i].n;
        f[i].set_mechanism[f[i].n] = i > 0;
        fact(&f[i], "mechanisms.cil.plugin", cil[i]);
        fact(&f[i], "mechanisms.division.plugin", "none");
    }
    static char labels[3][CC_PLOT_LABEL_SIZE];
    const char *files[3] = {"dir/a.h5", "dir/b.h5", "dir/c.h5"};
    cc_plot_labels(f, 3, files, labels);
    for (int i = 0; i < 3; i++) {
        char want[128];
        snprintf(want, sizeof want, "mechanisms.cil.plugin=%s", cil[i]);
        ck_assert_str_eq(labels[i], want);
    }
    char buf[512];
    cc_plot_title_name(f, 3, buf, sizeof buf);
    ck_assert_str_eq(buf, "cluster50_random [run.steps=5000]");
    /* one source: its sets and the plugin --set chose */
    cc_plot_title_name(&f[2], 1, buf, sizeof buf);
    ck_assert_str_eq(buf, "cluster50_random [run.steps=5000, mechanisms.cil.plugin=none]");
    /* nothing differs: the files' names */
    cc_plot_facts same[2] = {f[0], f[0]};
    cc_plot_labels(same, 2, files, labels);
    ck_assert_str_eq(labels[0], "a.h5");
    ck_assert_str_eq(labels[1], "b.h5");
    /* swept values that only name a plugin (raw) tell apart two points
     * whose plugins are the same; a third point differs by its plugin */
    cc_plot_facts pt[3] = {f[0], f[2], f[0]};
    static const char *const spelt[3] = {"{plugin: none}", "none", "none"};
    for (int i = 0; i < 3; i++) {
        pt[i].point = i;
        pt[i].raw[pt[i].n] = 1;
        fact(&pt[i], "mechanisms.division", spelt[i]);
    }
    pt[2].raw[1] = 0; /* run.steps differs at point 2 */
    snprintf(pt[2].value[1], sizeof pt[2].value[1], "100");
    cc_plot_labels(pt, 3, files, labels);
    ck_assert_str_eq(labels[0], "run.steps=5000, mechanisms.cil.plugin=relocate");
    ck_assert_str_eq(labels[1], "run.steps=5000, mechanisms.cil.plugin=none");
    ck_assert_str_eq(labels[2], "run.steps=100, mechanisms.cil.plugin=relocate");
    pt[2] = pt[0];
    pt[2].point = 2;
    snprintf(pt[2].value[pt[2].n - 1], sizeof pt[2].value[0], "none");
    cc_plot_labels(pt, 3, files, labels);
    ck_assert_str_eq(labels[0],
                     "mechanisms.cil.plugin=relocate, mechanisms.division={plugin: none}");
    ck_assert_str_eq(labels[2], "mechanisms.cil.plugin=relocate, mechanisms.division=none");
    /* the same in every way: the file and point */
    pt[2] = pt[0];
    pt[2].point = 2;
    cc_plot_labels(pt, 3, files, labels);
    ck_assert_str_eq(labels[0], "mechanisms.cil.plugin=relocate (a.h5 point 0)");
    ck_assert_str_eq(labels[2], "mechanisms.cil.plugin=relocate (c.h5 point 2)");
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
    tcase_add_test(tc, test_ticks_bounded);
    tcase_add_test(tc, test_extreme_kymographs);
    tcase_add_test(tc, test_non_finite_refused);
    tcase_add_test(tc, test_hostile_csv);
    tcase_add_test(tc, test_failed_plot_keeps_picture);
    tcase_add_test(tc, test_sizes_parsed);
    tcase_add_test(tc, test_png_size_and_dpi);
    tcase_add_test(tc, test_svg_text);
    tcase_add_test(tc, test_substrate_kymographs);
    tcase_add_test(tc, test_substrate_grid_kymograph);
    tcase_add_test(tc, test_labels);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(plot_suite)
