/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer harness for `plot`: hostile data -> a picture or a refusal,
 * never a crash, a hang, undefined behaviour or a cairo error. Drawn on a
 * small image in memory through the functions the command uses.
 *
 * Input: the first byte picks the figure, the rest is its data.
 *   0-2   a chart CSV file (scatter, errorbar, histogram): the bytes as text
 *   3-7   a kymograph (polarity, half-length, tension, traction,
 *         spring-tension) of a sample decoded from the bytes
 *   8     the centre of mass, 9 the traction profile, 10 the tension profile
 * Numbers are decoded one tag byte at a time: a tag below 24 is a special
 * value (0, ±inf, nan, ±DBL_MAX, subnormals, 1e17 and its next double ...),
 * one below 224 an ordinary value (tag - 124) / 4, else the next 8 bytes
 * are a double's bits. Whatever the data, a figure drawn must leave cairo
 * without error, and data holding a value that is not finite must be
 * refused as CC_PLOT_BAD_DATA. */
#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

typedef struct bytes {
    const uint8_t *d;
    size_t n, at;
} bytes;

static unsigned next_byte(bytes *b)
{
    return b->at < b->n ? b->d[b->at++] : 0;
}

static const double special[24] = {
    0,       -0.0,     1,        -1,       INFINITY,  -INFINITY, NAN,
    DBL_MAX, -DBL_MAX, DBL_MIN,  4.9e-324, -4.9e-324, 1e17,      1.0000000000000002e17,
    1e-300,  -1e-300,  1e300,    -1e300,   0.5,       1e-12,     1e308,
    -1e308,  8.9e307,  -8.9e307,
};

static double next_value(bytes *b)
{
    unsigned tag = next_byte(b);
    if (tag < 24) return special[tag];
    if (tag < 224) return ((double)tag - 124) / 4;
    double v = 0;
    uint8_t raw[8] = {0};
    for (int k = 0; k < 8; k++)
        raw[k] = (uint8_t)next_byte(b);
    memcpy(&v, raw, sizeof v);
    return v;
}

static double *values(bytes *b, size_t n, int *non_finite)
{
    double *v = malloc((n ? n : 1) * sizeof *v);
    if (!v) abort();
    for (size_t i = 0; i < n; i++) {
        v[i] = next_value(b);
        if (!isfinite(v[i])) *non_finite = 1;
    }
    return v;
}

/* a model name of up to 15 raw bytes (any encoding) */
static void name_of(bytes *b, char name[16])
{
    size_t len = next_byte(b) % 16;
    for (size_t i = 0; i < len; i++) {
        unsigned c = next_byte(b);
        name[i] = (char)(c ? c : 'x');
    }
    name[len] = 0;
}

/* Finish page p after drawing with result rc: a drawing that succeeded left
 * cairo without error; a refusal says why. */
static void finish(cc_plot *p, int rc, const cc_error *err)
{
    if (rc == 0 && cairo_status(p->cr) != CAIRO_STATUS_SUCCESS) abort();
    if (rc != 0 && !err->message[0]) abort();
    cc_error close_err = {{0}};
    if (cc_plot_end(p, rc, &close_err) != rc) abort();
}

static void fuzz_chart(const uint8_t *data, size_t size, const char *what)
{
    if (size == 0) return;
    FILE *f = fmemopen((void *)data, size, "r");
    if (!f) return;
    cc_plot p;
    cc_error err = {{0}};
    if (cc_plot_open_image(&p, 960, 640, 0.125, &err) != 0) abort();
    int rc = cc_plot_chart_stream(&p, f, "fuzz.csv", what, &err);
    fclose(f);
    if (rc != 0 && rc != CC_PLOT_BAD_DATA) abort();
    finish(&p, rc, &err);
}

static const char *const kymographs[5] = {"polarity", "half-length", "tension", "traction",
                                          "spring-tension"};

static void fuzz_kymograph(bytes *b, int q)
{
    unsigned flags = next_byte(b);
    cc_h5r_sample s;
    memset(&s, 0, sizeof s);
    s.index = (long)(next_byte(b) % 4);
    s.n_frames = 1 + next_byte(b) % 40;
    s.cell_offset = calloc(s.n_frames + 1, sizeof *s.cell_offset);
    s.spring_offset = calloc(s.n_frames + 1, sizeof *s.spring_offset);
    if (!s.cell_offset || !s.spring_offset) abort();
    for (size_t f = 0; f < s.n_frames; f++) {
        unsigned cells = next_byte(b) % 9;
        s.cell_offset[f + 1] = s.cell_offset[f] + cells;
        s.spring_offset[f + 1] = s.spring_offset[f] + (cells ? cells - 1 + (flags & 1) : 0);
    }
    s.n_rows = (size_t)s.cell_offset[s.n_frames];
    s.n_spring_rows = (size_t)s.spring_offset[s.n_frames];
    int corrupt = (flags & 2) != 0; /* offsets the reader would have refused */
    if (corrupt) {
        size_t f = next_byte(b) % (s.n_frames + 1);
        s.cell_offset[f] += (int64_t)next_byte(b) - 128;
    }
    int bad = 0, unchecked = 0;
    /* times: increasing from a start by a step, or any values */
    if (flags & 4) {
        s.time = values(b, s.n_frames, &bad);
    } else {
        double t0 = next_value(b), dt = next_value(b);
        s.time = malloc(s.n_frames * sizeof *s.time);
        if (!s.time) abort();
        for (size_t f = 0; f < s.n_frames; f++) {
            s.time[f] = t0 + (double)f * fabs(dt);
            if (!isfinite(s.time[f])) bad = 1;
        }
    }
    for (size_t f = 1; f < s.n_frames; f++)
        if (s.time[f] < s.time[f - 1]) unchecked = 1; /* refused, but not for a value */
    s.x = values(b, s.n_rows, &bad);
    s.half_length = values(b, s.n_rows, &bad);
    int bad_tension = 0, bad_traction = 0, bad_spring = 0;
    if (!(flags & 8)) s.tension = values(b, s.n_rows, &bad_tension);
    if (!(flags & 16)) s.traction = values(b, s.n_rows, &bad_traction);
    if (!(flags & 32)) s.spring_tension = values(b, s.n_spring_rows, &bad_spring);
    if (!(flags & 64)) {
        s.polarity = malloc((s.n_rows ? s.n_rows : 1) * sizeof *s.polarity);
        if (!s.polarity) abort();
        for (size_t i = 0; i < s.n_rows; i++)
            s.polarity[i] = next_byte(b) & 1 ? 1 : -1;
    }
    s.n_events = next_byte(b) % 4;
    s.ev_kind = malloc((s.n_events ? s.n_events : 1) * sizeof *s.ev_kind);
    s.ev_time = malloc((s.n_events ? s.n_events : 1) * sizeof *s.ev_time);
    if (!s.ev_kind || !s.ev_time) abort();
    for (size_t e = 0; e < s.n_events; e++) {
        s.ev_kind[e] = (int)(next_byte(b) % 5);
        s.ev_time[e] = next_value(b);
        if ((s.ev_kind[e] == 3 || s.ev_kind[e] == 4) && !isfinite(s.ev_time[e])) bad = 1;
    }
    if (q == 2) bad |= bad_tension;
    if (q == 3) bad |= bad_traction;
    if (q == 4) bad |= bad_spring;
    char name[16];
    name_of(b, name);
    cc_plot_kymo_info info = {"fuzz.h5", name, next_value(b), next_value(b), next_value(b)};

    cc_plot p;
    cc_error err = {{0}};
    if (cc_plot_open_image(&p, 960, 640, 0.125, &err) != 0) abort();
    int rc = cc_plot_kymograph(&p, &s, kymographs[q], &info, &err);
    if (rc != 0 && rc != CC_PLOT_BAD_DATA) abort();
    if (bad && !corrupt && rc != CC_PLOT_BAD_DATA) abort(); /* a value not finite was drawn */
    if (!bad && !corrupt && !unchecked && s.n_rows > 0 && rc != 0) {
        /* finite, consistent data is drawn unless a quantity is missing */
        int missing = (q == 0 && !s.polarity) || (q == 2 && !s.tension) ||
                      (q == 3 && !s.traction) || (q == 4 && !s.spring_tension);
        if (!missing) abort();
    }
    finish(&p, rc, &err);
    free(s.cell_offset);
    free(s.spring_offset);
    free(s.time);
    free(s.x);
    free(s.half_length);
    free(s.tension);
    free(s.traction);
    free(s.spring_tension);
    free(s.polarity);
    free(s.ev_kind);
    free(s.ev_time);
}

static void fuzz_com(bytes *b)
{
    cc_com_result c;
    memset(&c, 0, sizeof c);
    c.n_samples = 1 + (long)(next_byte(b) % 3);
    c.n_frames = next_byte(b) % 64;
    int bad = 0;
    c.time = values(b, c.n_frames, &bad);
    c.mean = values(b, c.n_frames, &bad);
    c.sd = values(b, c.n_frames, &bad);
    cc_h5r_sample ev;
    memset(&ev, 0, sizeof ev);
    ev.n_events = next_byte(b) % 4;
    ev.ev_kind = malloc((ev.n_events ? ev.n_events : 1) * sizeof *ev.ev_kind);
    if (!ev.ev_kind) abort();
    for (size_t e = 0; e < ev.n_events; e++)
        ev.ev_kind[e] = (int)(next_byte(b) % 5);
    ev.ev_time = values(b, ev.n_events, &bad);
    char name[16];
    name_of(b, name);
    cc_plot p;
    cc_error err = {{0}};
    if (cc_plot_open_image(&p, 960, 640, 0.125, &err) != 0) abort();
    int rc = cc_plot_com(&p, &c, &ev, "fuzz.h5", name, &err);
    if (rc != 0 && rc != CC_PLOT_BAD_DATA) abort();
    finish(&p, rc, &err);
    free(c.time);
    free(c.mean);
    free(c.sd);
    free(ev.ev_kind);
    free(ev.ev_time);
}

static void fuzz_profile(bytes *b, int tension)
{
    size_t n = next_byte(b) % 16;
    int bad = 0;
    double *v[6];
    for (int k = 0; k < 6; k++)
        v[k] = values(b, n, &bad);
    double t_s = next_value(b);
    char name[16];
    name_of(b, name);
    cc_plot p;
    cc_error err = {{0}};
    if (cc_plot_open_image(&p, 960, 640, 0.125, &err) != 0) abort();
    int rc;
    if (tension) {
        cc_tension_result t = {.n_samples = 2, .n = n};
        t.left = v[0], t.left_se = v[1], t.right = v[2], t.right_se = v[3];
        t.spring_left = v[4], t.spring_right = v[5];
        rc = cc_plot_tension_profile(&p, &t, t_s, name, &err);
    } else {
        cc_traction_result t = {.n_samples = 1, .n = n};
        t.left = v[0], t.left_se = v[1], t.right = v[2], t.right_se = v[3];
        t.left_theory = v[4], t.right_theory = v[5];
        rc = cc_plot_traction_profile(&p, &t, name, &err);
    }
    if (rc != 0 && rc != CC_PLOT_BAD_DATA) abort();
    if (n > 0 && rc != 0) abort(); /* any numbers make a profile */
    finish(&p, rc, &err);
    for (int k = 0; k < 6; k++)
        free(v[k]);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size == 0) return 0;
    unsigned figure = data[0] % 11;
    static const char *const charts[3] = {"scatter", "errorbar", "histogram"};
    bytes b = {data + 1, size - 1, 0};
    if (figure < 3)
        fuzz_chart(data + 1, size - 1, charts[figure]);
    else if (figure < 8)
        fuzz_kymograph(&b, (int)figure - 3);
    else if (figure == 8)
        fuzz_com(&b);
    else
        fuzz_profile(&b, figure == 10);
    return 0;
}
