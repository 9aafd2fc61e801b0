/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Drawing with cairo for `cellclutch plot`: a page in PNG, SVG or PDF
 * (chosen by the file's extension), a plot area mapping data to the page,
 * axes with ticks and labels, colour maps and a colour bar (plot_axes.c),
 * and the figures themselves (plot_kymo.c: kymographs, centre of mass;
 * plot_charts.c: profiles and cross-run charts). */
#ifndef CC_PLOT_H
#define CC_PLOT_H

#include <cairo.h>
#include <stdarg.h>
#include <stdio.h>

#include "analyze.h"
#include "cellclutch/error.h"
#include "h5_read.h"
#include "temp_file.h"

/* What a drawing function returns when the data cannot be drawn (a value
 * that is not finite, inconsistent offsets, a malformed chart file): bad
 * input, exit status 2. -1 is a failure to draw or to write (exit 1). */
#define CC_PLOT_BAD_DATA (-2)

/* Set err as cc_error_set does; returns CC_PLOT_BAD_DATA. */
static inline int cc_plot_bad(cc_error *err, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static inline int cc_plot_bad(cc_error *err, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->message, sizeof err->message, fmt, ap);
        va_end(ap);
    }
    return CC_PLOT_BAD_DATA;
}

typedef enum { CC_PLOT_PNG, CC_PLOT_SVG, CC_PLOT_PDF } cc_plot_format;

typedef struct cc_plot {
    cairo_surface_t *surface;
    cairo_t *cr;
    double width, height; /* page, px (PNG) or pt (SVG, PDF) */
    cc_plot_format format;
    char path[4096];
    int to_file;     /* 0: an image in memory only (cc_plot_open_image) */
    cc_temp temp;    /* the file being written, renamed to path on success */
    int write_errno; /* errno of the first failed write, 0 when none */
} cc_plot;

/* The format named by path's extension (.png, .svg, .pdf, any case);
 * -1 for another. */
int cc_plot_format_of(const char *path);
/* A white page of width x height drawn into a temporary file beside path
 * (temp_file.h), so an existing picture stays as it is until the new one is
 * complete; 0, or -1 with err set (a device, a FIFO or a folder as path is
 * refused there). */
int cc_plot_open(cc_plot *p, const char *path, double width, double height, cc_error *err);
/* A white page of width x height (the layout's units) in memory only, as
 * an image of width * scale x height * scale pixels: for drawing without a
 * file (tests, fuzzing). 0, or -1 with err set. */
int cc_plot_open_image(cc_plot *p, double width, double height, double scale, cc_error *err);
/* Finish and write the file (PNG: now; SVG, PDF: on finish) and rename it
 * to its name when every step succeeded, else remove it; frees p's objects
 * in every case. */
int cc_plot_close(cc_plot *p, cc_error *err);

/* A rectangle of the page (x0, y0 top left; x1, y1 bottom right) showing
 * data [xmin, xmax] x [ymin, ymax], y upwards. */
typedef struct cc_plot_area {
    double x0, y0, x1, y1;
    double xmin, xmax, ymin, ymax;
} cc_plot_area;

/* Where v lies between lo and hi (0 at lo, 1 at hi, not clamped), computed
 * without overflow when hi - lo overflows (±inf for v = ±inf or far
 * outside); NaN for v = NaN or a range that is empty or not finite. */
double cc_plot_fraction(double v, double lo, double hi);
/* A page coordinate from c0 (fraction 0) to c1 (fraction 1), kept within a
 * thousand area widths of it so cairo always gets a finite number (NaN
 * goes to the far side of c0). */
double cc_plot_scale_to(double fraction, double c0, double c1);

static inline double cc_plot_px(const cc_plot_area *a, double x)
{
    return cc_plot_scale_to(cc_plot_fraction(x, a->xmin, a->xmax), a->x0, a->x1);
}
static inline double cc_plot_py(const cc_plot_area *a, double y)
{
    return cc_plot_scale_to(cc_plot_fraction(y, a->ymin, a->ymax), a->y1, a->y0);
}

/* Make [*lo, *hi] a range an axis can show: finite (0 ... 1 when either end
 * is not), of positive width that survives rounding (a constant widened
 * around itself), then widened by `pad` of its width at each end (not below
 * zero when keep_zero and *lo is 0), all without overflow. */
void cc_plot_range(double *lo, double *hi, double pad, int keep_zero);

/* Text at (x, y): ha 0 left, 0.5 centred, 1 right; va likewise 0 top, 0.5
 * middle, 1 baseline-bottom; rotated a quarter turn anticlockwise when
 * vertical. */
void cc_plot_text(cc_plot *p, double x, double y, double size, double ha, double va, int vertical,
                  int bold, const char *text);

/* The length (1 ... 4) of the valid UTF-8 character at s[0 .. n-1], or 0
 * when it is not one (cairo refuses such text; cc_plot_text shows '?'). */
size_t cc_plot_utf8_char(const unsigned char *s, size_t n);

/* A tick step near (hi - lo) / target from 1, 2, 5 x 10^k; 0 when there is
 * none (an empty or non-finite range, or one too small for such a step). */
double cc_plot_tick_step(double lo, double hi, int target);

#define CC_PLOT_MAX_TICKS 50
/* The tick values of [lo, hi] for about `target` ticks, at most `max` (and
 * at most CC_PLOT_MAX_TICKS), increasing: multiples of a nice step, or
 * when no step advances through the range (rounding) just its ends. The
 * count; *step is the step used, or 0 for the ends. */
int cc_plot_ticks(double lo, double hi, int target, double *ticks, int max, double *step);
/* The label of tick v for ticks `step` apart (step 0: ends only) in a
 * range reaching magnitude `scale`: fixed decimals when those are short,
 * else the significant digits the step needs; a proper minus sign. */
void cc_plot_tick_label(char *buf, size_t size, double v, double step, double scale);
/* Frame, ticks with labels and axis labels of area a; the title above. */
void cc_plot_axes(cc_plot *p, const cc_plot_area *a, const char *xlabel, const char *ylabel,
                  const char *title);

typedef enum {
    CC_CMAP_DIVERGING,  /* blue - white - red, for signed values centred on 0 */
    CC_CMAP_SEQUENTIAL, /* dark blue - green - yellow (viridis-like) */
} cc_cmap;

/* Colour of t in [0, 1] (clamped). */
void cc_plot_cmap(cc_cmap map, double t, double rgb[3]);
/* A vertical colour bar in the box (x, y, w, h) for values vmin...vmax
 * (bottom to top) with ticks and a rotated label beside it. */
void cc_plot_colorbar(cc_plot *p, double x, double y, double w, double h, cc_cmap map, double vmin,
                      double vmax, const char *label);
/* A legend row: a filled swatch and its text. */
void cc_plot_swatch(cc_plot *p, double x, double y, const double rgb[3], const char *text);

/* Colour of the i-th series of a chart (a qualitative palette, cycling). */
void cc_plot_series_colour(int i, double rgb[3]);
/* A marker centred at (x, y): shape 0 disc, 1 square, 2 triangle, 3
 * diamond (cycling), filled with rgb and outlined in black. */
void cc_plot_marker(cc_plot *p, double x, double y, int shape, const double rgb[3]);
/* A vertical error bar from y_lo to y_hi (page coordinates) at x, capped. */
void cc_plot_error_bar(cc_plot *p, double x, double y_lo, double y_hi, const double rgb[3]);
/* Finish a figure drawn with result rc (0, or -1 or CC_PLOT_BAD_DATA with
 * err set): close the page, publishing the file only when drawing and
 * writing succeeded (an existing picture is otherwise left as it was);
 * returns rc when it failed, else 0 or -1. */
int cc_plot_end(cc_plot *p, int rc, cc_error *err);

/* A reader's or an analysis' refusal in err as bad data: its message
 * prefixed with `file` unless it starts with it; CC_PLOT_BAD_DATA. */
int cc_plot_refused(const char *file, cc_error *err);

/* Release cairo's and fontconfig's caches (fonts); call when no cairo
 * object is alive, e.g. at the end of a command, so leak checkers see only
 * our own allocations. */
void cc_plot_release_caches(void);

/* The figures (plot_kymo.c). `what` is one of polarity, half-length,
 * tension, traction, spring-tension (a kymograph of sample `sample`) or com
 * (every sample). `file` names the HDF5 file in messages. 0, -1, or
 * CC_PLOT_BAD_DATA for data that cannot be drawn (a value not finite). */
int cc_plot_figure(cc_h5r *r, const char *file, const char *what, long sample, const char *path,
                   cc_error *err);

/* What a kymograph needs besides the sample: names for the title and
 * messages, the time between recorded frames when there is one frame, and
 * L0, r_contr for the half-length colour scale (NaN when unknown). */
typedef struct cc_plot_kymo_info {
    const char *file, *model_name;
    double row_dt, L0, r_contr;
} cc_plot_kymo_info;
/* Whether `what` names a kymograph (polarity ... spring-tension). */
int cc_plot_is_kymograph(const char *what);
/* Draw the kymograph `what` of sample s on page p (960 x 640 units),
 * after checking every value it uses (offsets, times, positions, the
 * quantity). 0, -1, or CC_PLOT_BAD_DATA. */
int cc_plot_kymograph(cc_plot *p, const cc_h5r_sample *s, const char *what,
                      const cc_plot_kymo_info *info, cc_error *err);
/* Draw the centre-of-mass shift c (with the boundary events of `events`,
 * may be NULL); points that are not finite are left out, and a figure with
 * none is CC_PLOT_BAD_DATA. */
int cc_plot_com(cc_plot *p, const cc_com_result *c, const cc_h5r_sample *events, const char *file,
                const char *model_name, cc_error *err);

/* Per-cell profiles from the edges (plot_charts.c), over every sample:
 * traction-profile (Fig 2g, with the theory curve) and tension-profile
 * (Fig 4h, SI Fig 4: midpoint and spring tension, T_s marked). */
int cc_plot_is_profile(const char *what);
int cc_plot_profile(cc_h5r *r, const char *file, const char *what, const char *path, cc_error *err);
/* The profiles from their analyses, on page p (values that are not finite
 * are left out); t_s the stall tension line (NaN for none). */
int cc_plot_traction_profile(cc_plot *p, const cc_traction_result *t, const char *model_name,
                             cc_error *err);
int cc_plot_tension_profile(cc_plot *p, const cc_tension_result *t, double t_s,
                            const char *model_name, cc_error *err);

/* Cross-run charts from a CSV file (plot_charts.c): '# title: ...',
 * '# x: ...', '# y: ...' and optional '# diagonal: yes' lines, a header
 * 'series,x,y,yerr', then one row per point (yerr may be nan). `what`:
 * scatter (markers with error bars, the line y = x when diagonal), errorbar
 * (markers joined per series) or histogram (bars, grouped by series).
 * A value may be nan (no value: the point is left out) but not infinite or
 * beyond the range of a double. CC_PLOT_BAD_DATA with err naming the file
 * and line for a file that cannot be parsed (a line too long, a NUL byte,
 * text that is not UTF-8, a missing field, a value that is not a number,
 * too many rows or series); -1 when it cannot be read or written. */
int cc_plot_is_chart(const char *what);
int cc_plot_chart(const char *csv, const char *what, const char *path, cc_error *err);
/* The same from an open stream (named `name` in messages) onto page p. */
int cc_plot_chart_stream(cc_plot *p, FILE *f, const char *name, const char *what, cc_error *err);

#endif
