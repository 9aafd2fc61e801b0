/* Drawing with cairo for `cellclutch plot`: a page in PNG, SVG or PDF
 * (chosen by the file's extension), a plot area mapping data to the page,
 * axes with ticks and labels, colour maps and a colour bar (plot_axes.c),
 * and the figures themselves (plot_kymo.c: kymographs, centre of mass;
 * plot_charts.c: profiles and cross-run charts). */
#ifndef CC_PLOT_H
#define CC_PLOT_H

#include <cairo.h>

#include "cellclutch/error.h"
#include "h5_read.h"

typedef enum { CC_PLOT_PNG, CC_PLOT_SVG, CC_PLOT_PDF } cc_plot_format;

typedef struct cc_plot {
    cairo_surface_t *surface;
    cairo_t *cr;
    double width, height; /* page, px (PNG) or pt (SVG, PDF) */
    cc_plot_format format;
    char path[4096];
} cc_plot;

/* The format named by path's extension (.png, .svg, .pdf, any case);
 * -1 for another. */
int cc_plot_format_of(const char *path);
/* A white page of width x height; 0, or -1 with err set. */
int cc_plot_open(cc_plot *p, const char *path, double width, double height, cc_error *err);
/* Finish and write the file (PNG: now; SVG, PDF: on finish); frees p's
 * objects in every case. */
int cc_plot_close(cc_plot *p, cc_error *err);

/* A rectangle of the page (x0, y0 top left; x1, y1 bottom right) showing
 * data [xmin, xmax] x [ymin, ymax], y upwards. */
typedef struct cc_plot_area {
    double x0, y0, x1, y1;
    double xmin, xmax, ymin, ymax;
} cc_plot_area;

static inline double cc_plot_px(const cc_plot_area *a, double x)
{
    return a->x0 + (x - a->xmin) / (a->xmax - a->xmin) * (a->x1 - a->x0);
}
static inline double cc_plot_py(const cc_plot_area *a, double y)
{
    return a->y1 - (y - a->ymin) / (a->ymax - a->ymin) * (a->y1 - a->y0);
}

/* Text at (x, y): ha 0 left, 0.5 centred, 1 right; va likewise 0 top, 0.5
 * middle, 1 baseline-bottom; rotated a quarter turn anticlockwise when
 * vertical. */
void cc_plot_text(cc_plot *p, double x, double y, double size, double ha, double va, int vertical,
                  int bold, const char *text);

/* A tick step near (hi - lo) / target from 1, 2, 5 x 10^k. */
double cc_plot_tick_step(double lo, double hi, int target);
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
/* Finish a figure drawn with result rc (0 or -1 with err set): close the
 * page, and remove the file when drawing or writing failed; 0 or -1. */
int cc_plot_end(cc_plot *p, int rc, cc_error *err);

/* Release cairo's and fontconfig's caches (fonts); call when no cairo
 * object is alive, e.g. at the end of a command, so leak checkers see only
 * our own allocations. */
void cc_plot_release_caches(void);

/* The figures (plot_kymo.c). `what` is one of polarity, half-length,
 * tension, traction, spring-tension (a kymograph of sample `sample`) or com
 * (every sample). */
int cc_plot_figure(cc_h5r *r, const char *what, long sample, const char *path, cc_error *err);

/* Per-cell profiles from the edges (plot_charts.c), over every sample:
 * traction-profile (Fig 2g, with the theory curve) and tension-profile
 * (Fig 4h, SI Fig 4: midpoint and spring tension, T_s marked). */
int cc_plot_is_profile(const char *what);
int cc_plot_profile(cc_h5r *r, const char *what, const char *path, cc_error *err);

/* Cross-run charts from a CSV file (plot_charts.c): '# title: ...',
 * '# x: ...', '# y: ...' and optional '# diagonal: yes' lines, a header
 * 'series,x,y,yerr', then one row per point (yerr may be nan). `what`:
 * scatter (markers with error bars, the line y = x when diagonal), errorbar
 * (markers joined per series) or histogram (bars, grouped by series).
 * -1 with err set for a file that cannot be read or parsed. */
int cc_plot_is_chart(const char *what);
int cc_plot_chart(const char *csv, const char *what, const char *path, cc_error *err);

#endif
