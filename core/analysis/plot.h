/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Drawing with cairo for `cellclutch plot`: a page in PNG, SVG or PDF
 * (chosen by the file's extension), a plot area mapping data to the page,
 * axes with ticks and labels, colour maps and a colour bar (plot_axes.c),
 * and the figures themselves (plot_kymo.c: kymographs, centre of mass;
 * plot_charts.c: profiles and cross-run charts). */
#ifndef CC_PLOT_H
#define CC_PLOT_H

#include <cairo.h>
#include <math.h>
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

/* How a figure is laid out on its page (all zero: the defaults). The page
 * is width x height inches; a PNG has width * dpi x height * dpi pixels
 * (the PNG records the dpi). Every length of the layout (margins, lines,
 * markers) scales with font_size, the size of the tick labels in points
 * (axis labels are 7/6 of it, the title 5/4). */
typedef struct cc_plot_style {
    double width, height; /* inches; 0: CC_PLOT_DEFAULT_WIDTH x _HEIGHT */
    double dpi;           /* pixels per inch of a PNG; 0: CC_PLOT_DEFAULT_DPI */
    double font_size;     /* points; 0: CC_PLOT_DEFAULT_FONT */
    int no_title;         /* draw no title */
    const char *title;    /* the title instead of the figure's own (NULL: its own) */
    int logy;             /* a logarithmic y axis, for the figures that have one */
} cc_plot_style;

#define CC_PLOT_DEFAULT_DPI    96.0
#define CC_PLOT_DEFAULT_WIDTH  10.0 /* inches: 960 x 640 px at 96 dpi */
#define CC_PLOT_DEFAULT_HEIGHT (640.0 / 96.0)
#define CC_PLOT_DEFAULT_FONT   9.0
/* Bounds of a page (inches), dpi and font size that --size, --dpi and
 * --font-size accept (cc_plot_style_check). */
#define CC_PLOT_MIN_INCHES 1.0
#define CC_PLOT_MAX_INCHES 100.0
#define CC_PLOT_MIN_DPI    10.0
#define CC_PLOT_MAX_DPI    2400.0
#define CC_PLOT_MAX_PIXELS 16384 /* per side of a PNG */
#define CC_PLOT_MIN_FONT   4.0
#define CC_PLOT_MAX_FONT   72.0

/* The style with its defaults filled in; 0, or -1 with err set when a value
 * is out of the bounds above or the PNG would exceed CC_PLOT_MAX_PIXELS. */
int cc_plot_style_check(const cc_plot_style *in, cc_plot_style *out, cc_error *err);
/* Parse --size: "WxH" followed by "in", "cm" or "px" (pixels at `dpi`, 0
 * for the default), e.g. "6x4in", "1200x800px"; into inches. 0, or -1 with
 * err saying what was expected. */
int cc_plot_parse_size(const char *text, double dpi, double *width, double *height, cc_error *err);

/* A text item of an SVG page: cairo's SVG surface draws glyphs as paths, so
 * SVG text is kept and written as <text> elements when the page closes. */
typedef struct cc_plot_svg_text {
    double x, y, size; /* device units (pt) */
    double rgb[3];
    int anchor; /* 0 start, 1 middle, 2 end */
    int vertical, bold;
    char *text; /* UTF-8, malloc'd */
} cc_plot_svg_text;

typedef struct cc_plot {
    cairo_surface_t *surface;
    cairo_t *cr;
    double width, height; /* the page in layout units (the user space drawn in) */
    double unit;          /* device units (px of a PNG, pt of SVG and PDF) per layout unit */
    cc_plot_format format;
    cc_plot_style style; /* as checked, defaults filled in */
    char path[4096];
    int to_file;     /* 0: an image in memory only (cc_plot_open_image) */
    cc_temp temp;    /* the file being written, renamed to path on success */
    int write_errno; /* errno of the first failed write, 0 when none */
    int n_captions;  /* caption lines drawn (cc_plot_caption) */
    /* PNG: the pHYs chunk (dpi) goes after the header, so bytes are counted */
    size_t png_bytes;
    /* SVG: cairo's document, held until the text is added */
    unsigned char *svg;
    size_t svg_len, svg_cap;
    cc_plot_svg_text *texts;
    size_t n_texts, cap_texts;
    int text_failed; /* out of memory while keeping a text */
} cc_plot;

/* The format named by path's extension (.png, .svg, .pdf, any case);
 * -1 for another. */
int cc_plot_format_of(const char *path);
/* A white page of the style's size (NULL: the defaults) drawn into a
 * temporary file beside path (temp_file.h), so an existing picture stays
 * as it is until the new one is complete; 0, or -1 with err set (a device,
 * a FIFO or a folder as path is refused there, so is a style out of
 * bounds). The layout's units are chosen so that text of size 12 is the
 * style's font size. */
int cc_plot_open_style(cc_plot *p, const char *path, const cc_plot_style *style, cc_error *err);
/* The same for a page of width x height layout units at the default dpi and
 * font (960 x 640 is the default page). */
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
    int logy; /* y on a logarithmic scale (ymin > 0): values <= 0 are off the page */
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
    if (a->logy)
        return cc_plot_scale_to(
            cc_plot_fraction(y > 0 ? log10(y) : -INFINITY, log10(a->ymin), log10(a->ymax)), a->y1,
            a->y0);
    return cc_plot_scale_to(cc_plot_fraction(y, a->ymin, a->ymax), a->y1, a->y0);
}
/* Whether y can be drawn on a's y axis (finite, and > 0 on a log axis). */
static inline int cc_plot_y_shown(const cc_plot_area *a, double y)
{
    return isfinite(y) && (!a->logy || y > 0);
}

/* [*lo, *hi] of positive values as a logarithmic axis shows it: padded by
 * `pad` of its decades at each end, at least a factor 10 wide, 1 ... 10 when
 * there is no positive value (*hi <= 0). */
void cc_plot_log_range(double *lo, double *hi, double pad);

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
/* Frame, ticks with labels and axis labels of area a; the title above
 * (the style's title instead when it has one, none with no_title). A log
 * axis has its ticks at 1, 2, 5 x 10^k or at decades. */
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
/* The same with a triangle at the bottom (extend_low) or the top
 * (extend_high) in the end colour: data beyond the range shown, drawn in
 * that colour. */
void cc_plot_colorbar_extend(cc_plot *p, double x, double y, double w, double h, cc_cmap map,
                             double vmin, double vmax, const char *label, int extend_low,
                             int extend_high);
/* A legend row: a filled swatch and its text. */
void cc_plot_swatch(cc_plot *p, double x, double y, const double rgb[3], const char *text);

/* What a legend row shows before its text: a filled swatch (bars), a
 * line, a dashed or dotted line, a marker, or a line through a marker. */
typedef enum {
    CC_GLYPH_SWATCH,
    CC_GLYPH_LINE,
    CC_GLYPH_DASHED,
    CC_GLYPH_DOTTED,
    CC_GLYPH_MARKER,
    CC_GLYPH_LINE_MARKER,
} cc_glyph_kind;
typedef struct cc_plot_glyph {
    cc_glyph_kind kind;
    int shape; /* of the marker (cc_plot_marker) */
} cc_plot_glyph;
/* A legend row at (x, y): glyph g in rgb, then text. */
void cc_plot_legend_row(cc_plot *p, double x, double y, const double rgb[3], cc_plot_glyph g,
                        const char *text);
/* The dash pattern of a dashed (2) or dotted (3) line in layout units, as
 * figures and legends draw them (1: solid, no dashes). */
void cc_plot_set_line_style(cc_plot *p, int style);
/* A legend box of n rows at the right of area a (at its top, or its bottom
 * when bottom is set), `width` wide. */
void cc_plot_legend(cc_plot *p, const cc_plot_area *a, int n, const char *const *text,
                    const double (*rgb)[3], const cc_plot_glyph *glyph, double width, int bottom);

/* A caption line under the plot at the page's bottom left, the first at the
 * bottom and each further one above it; a warning in orange-red. */
void cc_plot_caption(cc_plot *p, int warning, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* The warning line of a figure averaged over n_samples < 3 (none
 * otherwise): "`what` over N sample(s): ...". */
void cc_plot_few_samples(cc_plot *p, long n_samples, const char *what);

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

/* An HDF5 input of a figure: a run's file or one point of a sweep. */
typedef struct cc_plot_source {
    cc_h5r *r;
    const char *file;  /* names it in messages */
    const char *name;  /* of the title: the model and what --set changed (NULL: the model name) */
    const char *label; /* of its curve in a legend of several (NULL: the name) */
} cc_plot_source;
/* src->name, else the model name the file records. */
const char *cc_plot_source_name(const cc_plot_source *src);

/* What tells the sources of a figure apart (plot_labels.c): the model's
 * name, a sweep point's values, the --set lines the file records (root
 * attribute model_sets) and each mechanism's plugin, as KEY = VALUE. */
#define CC_PLOT_MAX_FACTS 32
typedef struct cc_plot_facts {
    char model[128];
    int n;
    char key[CC_PLOT_MAX_FACTS][128];
    char value[CC_PLOT_MAX_FACTS][512];
    int set_mechanism[CC_PLOT_MAX_FACTS]; /* a mechanism's plugin --set or the sweep chose */
    int raw[CC_PLOT_MAX_FACTS];           /* a swept value that only names a plugin */
    long point;                           /* of a sweep, else -1 */
    int first_mechanism;                  /* the facts from here on are the plugins */
} cc_plot_facts;
/* The facts of the reader r of the file at path (NULL: none from the file
 * itself, e.g. an image in memory): 0, or CC_PLOT_BAD_DATA with err naming
 * the file when its model_sets attribute is not one string (of at most
 * 64 KiB), -1 when out of memory. */
int cc_plot_facts_read(cc_plot_facts *f, const char *path, const cc_h5r *r, cc_error *err);
/* The labels of n sources (at most CC_PLOT_MAX_CURVES): each one's facts
 * that not every source shares ("mechanisms.cil.plugin=none",
 * "params.k=2"); where two labels are the same, or one is empty, the
 * swept values that differ only in how they spell a plugin are added, then
 * the file's name (and point). files[i] names source i's file. */
#define CC_PLOT_LABEL_SIZE 512
void cc_plot_labels(const cc_plot_facts *all, int n, const char *const *files,
                    char (*labels)[CC_PLOT_LABEL_SIZE]);
/* The title's subject of n sources: the model name when they share it, and
 * in brackets the --set lines and sweep values they all share (a
 * mechanism's plugin when --set or the sweep chose it). */
void cc_plot_title_name(const cc_plot_facts *all, int n, char *buf, size_t size);

/* The figures (plot_kymo.c). `what` is one of polarity, half-length,
 * tension, traction, spring-tension, substrate-displacement, strain-energy
 * (a kymograph of sample `sample`) or com, speed (every sample). `file` names the HDF5 file in
 * messages. 0, -1, or CC_PLOT_BAD_DATA for data that cannot be drawn (a value not finite). */
int cc_plot_figure(cc_h5r *r, const char *file, const char *what, long sample, const char *path,
                   cc_error *err);
/* The same of src on a page of the given style (NULL: the defaults). */
int cc_plot_figure_style(const cc_plot_source *src, const char *what, long sample, const char *path,
                         const cc_plot_style *style, cc_error *err);

/* What a kymograph needs besides the sample: names for the title and
 * messages, the time between recorded frames when there is one frame, and
 * L0, r_contr for the half-length colour scale (NaN when unknown). */
typedef struct cc_plot_kymo_info {
    const char *file, *model_name;
    double row_dt, L0, r_contr;
} cc_plot_kymo_info;
/* Whether `what` names a kymograph (polarity ... strain-energy); a curve
 * against time (com, speed). */
int cc_plot_is_curve(const char *what);
int cc_plot_is_kymograph(const char *what);
/* The kymographs of the elastic substrate (substrate-displacement: cells
 * coloured by cells/substrate_u, um, diverging about 0; strain-energy: by
 * cells/strain_energy, nN um, sequential). A file without the dataset is
 * refused; a rigid substrate (every value 0) is drawn with a warning line
 * saying CC_PLOT_RIGID_NOTE. */
int cc_plot_is_substrate(const char *what);
#define CC_PLOT_RIGID_NOTE "rigid substrate: the substrate is not displaced"
/* Whether s records both substrate columns and every value of them is 0. */
int cc_plot_sample_rigid(const cc_h5r_sample *s);
/* The same of sample `sample` of src: 1 or 0, or -1 with err set when it
 * cannot be read. */
int cc_plot_substrate_rigid(const cc_plot_source *src, long sample, cc_error *err);
/* Draw the kymograph `what` of sample s on page p (960 x 640 units),
 * after checking every value it uses (offsets, times, positions, the
 * quantity). 0, -1, or CC_PLOT_BAD_DATA. */
int cc_plot_kymograph(cc_plot *p, const cc_h5r_sample *s, const char *what,
                      const cc_plot_kymo_info *info, cc_error *err);
/* The checks of the frames and cells every figure of a sample uses: times
 * finite and never decreasing, cell offsets consistent, positions and
 * half-lengths finite. 0 or CC_PLOT_BAD_DATA. */
int cc_plot_frames_ok(const cc_h5r_sample *s, const char *file, cc_error *err);
/* The wall releases and ring closures of s as dashed lines across area a
 * (horizontal: at their time on the y axis), each labelled. */
void cc_plot_event_lines(cc_plot *p, const cc_plot_area *a, const cc_h5r_sample *s, int horizontal);

/* Curves against time (plot_curves.c): `what` com (the centre-of-mass
 * shift, mean with a ±1 SD band over samples) or speed (the slope of the
 * mean shift over a window of CC_PLOT_SPEED_WINDOW of the run), one curve
 * per source, labelled in a legend when there are several (each source's
 * label, else its name). A single source also shows its boundary events. */
#define CC_PLOT_SPEED_WINDOW 0.1
/* The most curves (inputs, sweep points) one figure overlays. */
#define CC_PLOT_MAX_CURVES 16
/* name: of the title (NULL: the source's name when there is one, else none). */
int cc_plot_curves(const cc_plot_source *src, int n, const char *name, const char *what,
                   const char *path, const cc_plot_style *style, cc_error *err);
/* Draw curves of `what` from the centre-of-mass results c[0 .. n-1] on
 * page p, labelled by labels (NULL for a single curve), with the boundary
 * events of `events` (may be NULL); points that are not finite are left
 * out, and a figure with none is CC_PLOT_BAD_DATA. */
int cc_plot_curves_draw(cc_plot *p, const cc_com_result *c, const char *const *labels, int n,
                        const char *what, const cc_h5r_sample *events, const char *file,
                        const char *name, cc_error *err);
/* The centre-of-mass shift c of one source (cc_plot_curves_draw, com). */
int cc_plot_com(cc_plot *p, const cc_com_result *c, const cc_h5r_sample *events, const char *file,
                const char *model_name, cc_error *err);

/* Per-cell profiles from the edges (plot_charts.c), over every sample:
 * traction-profile (Fig 2g, with the theory curve) and tension-profile
 * (Fig 4h, SI Fig 4: midpoint and spring tension, T_s marked). */
int cc_plot_is_profile(const char *what);
int cc_plot_profile(cc_h5r *r, const char *file, const char *what, const char *path, cc_error *err);
int cc_plot_profile_style(const cc_plot_source *src, const char *what, const char *path,
                          const cc_plot_style *style, cc_error *err);
/* The profile `what` of n sources (plot_compare.c): one keeps the figure
 * above with both edges; several are overlaid, each the mean of its two
 * edges, labelled by their labels; name: of the title (may be NULL). */
int cc_plot_profiles(const cc_plot_source *src, int n, const char *name, const char *what,
                     const char *path, const cc_plot_style *style, cc_error *err);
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
int cc_plot_chart_style(const char *csv, const char *what, const char *path,
                        const cc_plot_style *style, cc_error *err);
/* The same from an open stream (named `name` in messages) onto page p. */
int cc_plot_chart_stream(cc_plot *p, FILE *f, const char *name, const char *what, cc_error *err);

#endif
