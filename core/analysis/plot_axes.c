/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Drawing helpers (plot.h): the page, text, axes with nice ticks, colour
 * maps and the colour bar. The colour maps are piecewise linear through a
 * few anchor colours: a diverging blue-white-red (ColorBrewer RdBu) and a
 * viridis-like sequential map. */
#include "plot.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include <cairo-pdf.h>
#include <fontconfig/fontconfig.h>
#include <cairo-svg.h>

#define CC_PLOT_FONT "DejaVu Sans"

int cc_plot_format_of(const char *path)
{
    const char *dot = strrchr(path, '.');
    if (!dot || strchr(dot, '/')) return -1;
    char ext[8] = {0};
    for (size_t i = 0; i + 1 < sizeof ext && dot[i + 1]; i++)
        ext[i] = (char)tolower((unsigned char)dot[i + 1]);
    if (!strcmp(ext, "png")) return CC_PLOT_PNG;
    if (!strcmp(ext, "svg")) return CC_PLOT_SVG;
    if (!strcmp(ext, "pdf")) return CC_PLOT_PDF;
    return -1;
}

/* cairo's output callback: the bytes go to the temporary file; the first
 * failure (e.g. EFBIG under a file-size limit, ENOSPC) is kept for the
 * message. */
static cairo_status_t write_to_temp(void *closure, const unsigned char *data, unsigned int length)
{
    cc_plot *p = closure;
    while (length > 0) {
        ssize_t n = write(p->temp.fd, data, length);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            if (!p->write_errno) p->write_errno = n < 0 ? errno : EIO;
            return CAIRO_STATUS_WRITE_ERROR;
        }
        data += n;
        length -= (unsigned int)n;
    }
    return CAIRO_STATUS_SUCCESS;
}

/* A white page on p->surface; 0, or -1 with err set (p->surface freed). */
static int start_page(cc_plot *p, cc_error *err)
{
    if (cairo_surface_status(p->surface) != CAIRO_STATUS_SUCCESS) {
        cc_error_set(err, "%s: cannot create the picture: %s", p->path,
                     cairo_status_to_string(cairo_surface_status(p->surface)));
        cairo_surface_destroy(p->surface);
        p->surface = NULL;
        return -1;
    }
    p->cr = cairo_create(p->surface);
    cairo_set_source_rgb(p->cr, 1, 1, 1);
    cairo_paint(p->cr);
    cairo_select_font_face(p->cr, CC_PLOT_FONT, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    return 0;
}

int cc_plot_open(cc_plot *p, const char *path, double width, double height, cc_error *err)
{
    memset(p, 0, sizeof *p);
    p->temp.fd = -1;
    int format = cc_plot_format_of(path);
    if (format < 0)
        return cc_error_set(err, "%s: the picture's name must end in .png, .svg or .pdf", path);
    p->format = (cc_plot_format)format;
    p->width = width;
    p->height = height;
    snprintf(p->path, sizeof p->path, "%s", path);
    if (cc_temp_open(&p->temp, "picture", path, err) != 0) return -1;
    p->to_file = 1;
    switch (p->format) {
    case CC_PLOT_PNG:
        p->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)width, (int)height);
        break;
    case CC_PLOT_SVG:
        p->surface = cairo_svg_surface_create_for_stream(write_to_temp, p, width, height);
        break;
    case CC_PLOT_PDF:
        p->surface = cairo_pdf_surface_create_for_stream(write_to_temp, p, width, height);
        break;
    }
    if (start_page(p, err) != 0) {
        cc_temp_discard(&p->temp);
        p->to_file = 0;
        return -1;
    }
    return 0;
}

int cc_plot_open_image(cc_plot *p, double width, double height, double scale, cc_error *err)
{
    memset(p, 0, sizeof *p);
    p->temp.fd = -1;
    p->format = CC_PLOT_PNG;
    p->width = width;
    p->height = height;
    snprintf(p->path, sizeof p->path, "(image in memory)");
    int w = (int)ceil(width * scale), h = (int)ceil(height * scale);
    p->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w > 0 ? w : 1, h > 0 ? h : 1);
    if (start_page(p, err) != 0) return -1;
    cairo_scale(p->cr, scale, scale);
    return 0;
}

/* The message of a failed write: the error the output callback saw, else
 * cairo's status. */
static int write_failed(cc_plot *p, cairo_status_t st, cc_error *err)
{
    if (p->write_errno)
        return cc_error_set(err, "cannot write the picture '%s': %s", p->path,
                            strerror(p->write_errno));
    return cc_error_set(err, "cannot write the picture '%s': %s", p->path,
                        cairo_status_to_string(st));
}

/* Free p's cairo objects and its temporary file without writing. */
static void abandon(cc_plot *p)
{
    if (p->cr) cairo_destroy(p->cr);
    if (p->surface) cairo_surface_destroy(p->surface);
    p->cr = NULL;
    p->surface = NULL;
    if (p->to_file) cc_temp_discard(&p->temp);
    p->to_file = 0;
}

int cc_plot_close(cc_plot *p, cc_error *err)
{
    int rc = 0;
    if (!p->surface) return 0;
    cairo_status_t st = cairo_status(p->cr);
    if (st != CAIRO_STATUS_SUCCESS)
        rc = cc_error_set(err, "%s: drawing failed: %s", p->path, cairo_status_to_string(st));
    cairo_destroy(p->cr);
    p->cr = NULL;
    if (rc == 0 && p->to_file && p->format == CC_PLOT_PNG) {
        st = cairo_surface_write_to_png_stream(p->surface, write_to_temp, p);
        if (st != CAIRO_STATUS_SUCCESS) rc = write_failed(p, st, err);
    }
    cairo_surface_finish(p->surface);
    st = cairo_surface_status(p->surface);
    if (rc == 0 && st != CAIRO_STATUS_SUCCESS) rc = write_failed(p, st, err);
    if (rc == 0 && p->write_errno) rc = write_failed(p, st, err);
    cairo_surface_destroy(p->surface);
    p->surface = NULL;
    if (p->to_file) {
        if (rc == 0)
            rc = cc_temp_publish(&p->temp, err);
        else
            cc_temp_discard(&p->temp);
        p->to_file = 0;
    }
    return rc;
}

size_t cc_plot_utf8_char(const unsigned char *s, size_t n)
{
    if (n == 0) return 0;
    unsigned c = s[0];
    if (c < 0x80) return 1;
    size_t len = c >= 0xc2 && c <= 0xdf   ? 2
                 : c >= 0xe0 && c <= 0xef ? 3
                 : c >= 0xf0 && c <= 0xf4 ? 4
                                          : 0;
    if (len == 0 || len > n) return 0;
    for (size_t i = 1; i < len; i++)
        if ((s[i] & 0xc0) != 0x80) return 0;
    /* overlong forms, surrogates, beyond U+10FFFF */
    if (c == 0xe0 && s[1] < 0xa0) return 0;
    if (c == 0xed && s[1] > 0x9f) return 0;
    if (c == 0xf0 && s[1] < 0x90) return 0;
    if (c == 0xf4 && s[1] > 0x8f) return 0;
    return len;
}

/* text as cairo accepts it: valid UTF-8 (any other byte shown as '?'),
 * cut at a character to fit out */
static void displayable(char *out, size_t size, const char *text)
{
    size_t o = 0, n = strlen(text);
    const unsigned char *s = (const unsigned char *)text;
    for (size_t i = 0; i < n;) {
        size_t len = cc_plot_utf8_char(s + i, n - i);
        size_t take = len ? len : 1;
        if (o + take >= size) break;
        if (len)
            memcpy(out + o, s + i, len);
        else
            out[o] = '?';
        o += take;
        i += take;
    }
    out[o] = 0;
}

void cc_plot_text(cc_plot *p, double x, double y, double size, double ha, double va, int vertical,
                  int bold, const char *text)
{
    cairo_t *cr = p->cr;
    cairo_save(cr);
    cairo_select_font_face(cr, CC_PLOT_FONT, CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
    cairo_text_extents_t te;
    cairo_font_extents_t fe;
    char shown[1024];
    displayable(shown, sizeof shown, text);
    text = shown;
    cairo_text_extents(cr, text, &te);
    cairo_font_extents(cr, &fe);
    cairo_translate(cr, x, y);
    if (vertical) cairo_rotate(cr, -2 * atan(1.0));
    /* va: 0 top (ascent below y), 0.5 middle of the capitals, 1 baseline */
    double dy = va <= 0 ? fe.ascent : va >= 1 ? 0 : 0.5 * (fe.ascent - fe.descent) * 0.85;
    cairo_move_to(cr, -ha * te.x_advance, dy);
    cairo_show_text(cr, text);
    cairo_restore(cr);
}

void cc_plot_release_caches(void)
{
    cairo_debug_reset_static_data();
    FcFini();
}

double cc_plot_fraction(double v, double lo, double hi)
{
    if (!isfinite(lo) || !isfinite(hi) || !(hi > lo) || isnan(v)) return NAN;
    if (isinf(v)) return v;            /* off the page on its side */
    double d = v - lo, span = hi - lo; /* span > 0: distinct doubles differ */
    if (isfinite(d) && isfinite(span)) return d / span;
    return (0.5 * v - 0.5 * lo) / (0.5 * hi - 0.5 * lo); /* exact halves of large numbers */
}

double cc_plot_scale_to(double fraction, double c0, double c1)
{
    /* NaN goes far off the page (fmax drops it), like any far-away value */
    double f = fmin(fmax(fraction, -1000.0), 1001.0);
    return c0 + f * (c1 - c0);
}

void cc_plot_range(double *lo, double *hi, double pad, int keep_zero)
{
    if (!isfinite(*lo) || !isfinite(*hi)) *lo = 0, *hi = 1;
    if (*hi < *lo) {
        double t = *lo;
        *lo = *hi;
        *hi = t;
    }
    if (keep_zero) {
        if (*lo > 0) *lo = 0;
        if (*hi < 0) *hi = 0;
    }
    if (!(*hi > *lo)) { /* a constant: widened around itself */
        double c = *lo, d = fmax(0.5, 0.05 * fabs(c));
        *lo = fmax(c - d, -DBL_MAX);
        *hi = fmin(c + d, DBL_MAX);
        if (keep_zero && c == 0) *lo = 0;
    }
    if (!(pad > 0) || pad > 0.5) pad = pad > 0.5 ? 0.5 : 0;
    double w = pad * *hi - pad * *lo; /* each term below DBL_MAX / 2: no overflow */
    if (!(keep_zero && *lo == 0)) *lo = fmax(*lo - w, -DBL_MAX);
    *hi = fmin(*hi + w, DBL_MAX);
}

double cc_plot_tick_step(double lo, double hi, int target)
{
    if (!isfinite(lo) || !isfinite(hi)) return 0;
    if (hi < lo) {
        double t = lo;
        lo = hi;
        hi = t;
    }
    double half = 0.5 * hi - 0.5 * lo; /* half the span, without overflow */
    if (!(half > 0)) return 0;
    double raw = 2 * (half / (target > 0 ? target : 5));
    if (!isfinite(raw)) raw = DBL_MAX;
    if (!(raw >= DBL_MIN)) return 0; /* subnormal: no power of ten to round to */
    double mag = pow(10, floor(log10(raw)));
    if (!(mag > 0) || !isfinite(mag)) return 0;
    double norm = raw / mag;
    double step = (norm < 1.5 ? 1 : norm < 3.5 ? 2 : norm < 7.5 ? 5 : 10) * mag;
    return isfinite(step) ? step : mag;
}

int cc_plot_ticks(double lo, double hi, int target, double *ticks, int max, double *step)
{
    *step = 0;
    if (max > CC_PLOT_MAX_TICKS) max = CC_PLOT_MAX_TICKS;
    if (max < 1 || !isfinite(lo) || !isfinite(hi)) return 0;
    if (hi < lo) {
        double t = lo;
        lo = hi;
        hi = t;
    }
    double s = cc_plot_tick_step(lo, hi, target);
    if (s > 0) {
        double first = ceil(lo / s) * s, end = fmin(hi + s * 1e-9, DBL_MAX);
        int n = 0, ok = isfinite(first);
        /* at most max + 1 rounds: the last one only to see the end */
        for (int k = 0; ok && k <= max; k++) {
            double v = first + k * s;
            if (!isfinite(k * s)) v = 2 * (0.5 * first + k * (0.5 * s)); /* near DBL_MAX */
            if (v > end) break;
            if (n == max || !isfinite(v) || (n > 0 && !(v > ticks[n - 1])))
                ok = 0;
            else
                ticks[n++] = v;
        }
        if (ok && n >= 2) {
            *step = s;
            return n;
        }
    }
    ticks[0] = lo; /* no step advances through the range: its ends */
    if (!(hi > lo) || max < 2) return 1;
    ticks[1] = hi;
    return 2;
}

void cc_plot_tick_label(char *buf, size_t size, double v, double step, double scale)
{
    if (step > 0 && fabs(v) < step * 1e-6) v = 0;
    if (step > 0 && step >= 1e-4 && scale < 1e7) {
        int decimals = step >= 1 ? 0 : (int)ceil(-log10(step) - 1e-9);
        if (decimals > 6) decimals = 6;
        snprintf(buf, size, "%.*f", decimals, v);
    } else {
        /* significant digits down to the step (all of them for the ends) */
        int digits = 17;
        if (step > 0 && scale > 0 && isfinite(scale))
            digits = (int)(floor(log10(scale)) - floor(log10(step))) + 1;
        if (digits < 1) digits = 1;
        if (digits > 17) digits = 17;
        snprintf(buf, size, "%.*g", digits, v);
    }
    if (buf[0] == '-') { /* a proper minus sign */
        char tmp[64];
        snprintf(tmp, sizeof tmp, "\xe2\x88\x92%s", buf + 1);
        snprintf(buf, size, "%s", tmp);
    }
}

/* The ticks of [lo, hi] for about `target` (see cc_plot_ticks), with what
 * their labels need: the step and the magnitude of the range. */
typedef struct tick_set {
    double v[CC_PLOT_MAX_TICKS];
    int n;
    double step, scale; /* for the labels */
    int ends;           /* only the ends of the range */
} tick_set;

static void tick_set_of(tick_set *t, double lo, double hi, int target)
{
    t->n = cc_plot_ticks(lo, hi, target, t->v, CC_PLOT_MAX_TICKS, &t->step);
    t->scale = fmax(fabs(lo), fabs(hi));
    /* the ends alone: labelled to a tenth of the range */
    t->ends = !(t->step > 0);
    if (t->ends) t->step = fmax((0.5 * hi - 0.5 * lo) / 5, 0);
}

void cc_plot_axes(cc_plot *p, const cc_plot_area *a, const char *xlabel, const char *ylabel,
                  const char *title)
{
    cairo_t *cr = p->cr;
    char buf[64];
    cairo_save(cr);
    cairo_set_line_width(cr, 1);
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    cairo_rectangle(cr, a->x0 + 0.5, a->y0 + 0.5, a->x1 - a->x0 - 1, a->y1 - a->y0 - 1);
    cairo_stroke(cr);
    tick_set t;
    tick_set_of(&t, a->xmin, a->xmax, (int)((a->x1 - a->x0) / 90));
    for (int k = 0; k < t.n; k++) {
        double x = floor(cc_plot_px(a, t.v[k])) + 0.5;
        cairo_move_to(cr, x, a->y1);
        cairo_line_to(cr, x, a->y1 + 5);
        cairo_stroke(cr);
        cc_plot_tick_label(buf, sizeof buf, t.v[k], t.step, t.scale);
        cc_plot_text(p, x, a->y1 + 8, 12, !t.ends ? 0.5 : k == 0 ? 0 : 1, 0, 0, 0, buf);
    }
    tick_set_of(&t, a->ymin, a->ymax, (int)((a->y1 - a->y0) / 60));
    for (int k = 0; k < t.n; k++) {
        double y = floor(cc_plot_py(a, t.v[k])) + 0.5;
        cairo_move_to(cr, a->x0, y);
        cairo_line_to(cr, a->x0 - 5, y);
        cairo_stroke(cr);
        cc_plot_tick_label(buf, sizeof buf, t.v[k], t.step, t.scale);
        cc_plot_text(p, a->x0 - 8, y, 12, 1, 0.5, 0, 0, buf);
    }
    cairo_restore(cr);
    if (xlabel) cc_plot_text(p, 0.5 * (a->x0 + a->x1), a->y1 + 30, 14, 0.5, 0, 0, 0, xlabel);
    if (ylabel) cc_plot_text(p, a->x0 - 62, 0.5 * (a->y0 + a->y1), 14, 0.5, 0, 1, 0, ylabel);
    if (title) cc_plot_text(p, a->x0, a->y0 - 14, 15, 0, 1, 0, 1, title);
}

static const double diverging[][3] = {
    {0.020, 0.188, 0.380}, {0.129, 0.400, 0.675}, {0.263, 0.576, 0.765}, {0.573, 0.773, 0.871},
    {0.820, 0.898, 0.941}, {0.969, 0.969, 0.969}, {0.992, 0.859, 0.780}, {0.957, 0.647, 0.510},
    {0.839, 0.376, 0.302}, {0.698, 0.094, 0.169}, {0.404, 0.000, 0.122},
};
static const double sequential[][3] = {
    {0.267, 0.005, 0.329}, {0.283, 0.141, 0.458}, {0.254, 0.265, 0.530}, {0.207, 0.372, 0.553},
    {0.164, 0.471, 0.558}, {0.128, 0.567, 0.551}, {0.135, 0.659, 0.518}, {0.267, 0.749, 0.441},
    {0.478, 0.821, 0.318}, {0.741, 0.873, 0.150}, {0.993, 0.906, 0.144},
};

void cc_plot_cmap(cc_cmap map, double t, double rgb[3])
{
    const double(*c)[3] = map == CC_CMAP_DIVERGING ? diverging : sequential;
    const int n = 11;
    if (!(t > 0)) t = 0;
    if (t > 1) t = 1;
    double u = t * (n - 1);
    int i = (int)floor(u);
    if (i >= n - 1) i = n - 2;
    double w = u - i;
    for (int k = 0; k < 3; k++)
        rgb[k] = c[i][k] * (1 - w) + c[i + 1][k] * w;
}

void cc_plot_colorbar(cc_plot *p, double x, double y, double w, double h, cc_cmap map, double vmin,
                      double vmax, const char *label)
{
    cairo_t *cr = p->cr;
    cairo_save(cr);
    int steps = h >= 1 && h <= 4096 ? (int)h : 1;
    for (int i = 0; i < steps; i++) {
        double rgb[3];
        cc_plot_cmap(map, (i + 0.5) / steps, rgb);
        cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
        double y0 = y + h - (i + 1) * h / steps;
        cairo_rectangle(cr, x, y0, w, h / steps + 0.6);
        cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    cairo_set_line_width(cr, 1);
    cairo_rectangle(cr, floor(x) + 0.5, floor(y) + 0.5, w, h);
    cairo_stroke(cr);
    if (!(vmax > vmin) || !isfinite(vmin) || !isfinite(vmax)) cc_plot_range(&vmin, &vmax, 0, 0);
    tick_set t;
    tick_set_of(&t, vmin, vmax, (int)(h / 45));
    char buf[64];
    for (int k = 0; k < t.n; k++) {
        double yy = floor(cc_plot_scale_to(cc_plot_fraction(t.v[k], vmin, vmax), y + h, y)) + 0.5;
        cairo_move_to(cr, x + w, yy);
        cairo_line_to(cr, x + w + 4, yy);
        cairo_stroke(cr);
        cc_plot_tick_label(buf, sizeof buf, t.v[k], t.step, t.scale);
        cc_plot_text(p, x + w + 7, yy, 11, 0, 0.5, 0, 0, buf);
    }
    cairo_restore(cr);
    if (label) cc_plot_text(p, x + w + 48, y + h / 2, 13, 0.5, 0, 1, 0, label);
}

void cc_plot_swatch(cc_plot *p, double x, double y, const double rgb[3], const char *text)
{
    cairo_t *cr = p->cr;
    cairo_save(cr);
    cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    cairo_rectangle(cr, x, y - 8, 18, 16);
    cairo_fill(cr);
    cairo_restore(cr);
    cc_plot_text(p, x + 24, y, 12, 0, 0.5, 0, 0, text);
}

/* Okabe-Ito, readable by the colour-blind */
static const double palette[][3] = {
    {0.000, 0.447, 0.698}, {0.835, 0.369, 0.000}, {0.000, 0.620, 0.451},
    {0.800, 0.475, 0.655}, {0.337, 0.706, 0.914}, {0.902, 0.624, 0.000},
};

void cc_plot_series_colour(int i, double rgb[3])
{
    const int n = (int)(sizeof palette / sizeof palette[0]);
    int k = ((i % n) + n) % n;
    for (int c = 0; c < 3; c++)
        rgb[c] = palette[k][c];
}

void cc_plot_marker(cc_plot *p, double x, double y, int shape, const double rgb[3])
{
    cairo_t *cr = p->cr;
    const double r = 5;
    cairo_save(cr);
    cairo_new_path(cr);
    switch (((shape % 4) + 4) % 4) {
    case 0:
        cairo_arc(cr, x, y, r, 0, 8 * atan(1.0));
        break;
    case 1:
        cairo_rectangle(cr, x - 0.85 * r, y - 0.85 * r, 1.7 * r, 1.7 * r);
        break;
    case 2:
        cairo_move_to(cr, x, y - 1.15 * r);
        cairo_line_to(cr, x + r, y + 0.75 * r);
        cairo_line_to(cr, x - r, y + 0.75 * r);
        cairo_close_path(cr);
        break;
    default:
        cairo_move_to(cr, x, y - 1.2 * r);
        cairo_line_to(cr, x + r, y);
        cairo_line_to(cr, x, y + 1.2 * r);
        cairo_line_to(cr, x - r, y);
        cairo_close_path(cr);
        break;
    }
    cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.8);
    cairo_stroke(cr);
    cairo_restore(cr);
}

void cc_plot_error_bar(cc_plot *p, double x, double y_lo, double y_hi, const double rgb[3])
{
    if (!isfinite(y_lo) || !isfinite(y_hi)) return;
    cairo_t *cr = p->cr;
    cairo_save(cr);
    cairo_set_source_rgb(cr, 0.6 * rgb[0], 0.6 * rgb[1], 0.6 * rgb[2]);
    cairo_set_line_width(cr, 1.2);
    cairo_move_to(cr, x, y_lo);
    cairo_line_to(cr, x, y_hi);
    cairo_move_to(cr, x - 3, y_lo);
    cairo_line_to(cr, x + 3, y_lo);
    cairo_move_to(cr, x - 3, y_hi);
    cairo_line_to(cr, x + 3, y_hi);
    cairo_stroke(cr);
    cairo_restore(cr);
}

int cc_plot_refused(const char *file, cc_error *err)
{
    size_t n = strlen(file);
    if (strncmp(err->message, file, n) != 0) {
        char msg[sizeof err->message];
        snprintf(msg, sizeof msg, "%s", err->message);
        cc_error_set(err, "%s: %s", file, msg);
    }
    return CC_PLOT_BAD_DATA;
}

int cc_plot_end(cc_plot *p, int rc, cc_error *err)
{
    if (rc != 0) {
        abandon(p);
        return rc < 0 ? rc : -1;
    }
    return cc_plot_close(p, err);
}
