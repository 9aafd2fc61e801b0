/* Drawing helpers (plot.h): the page, text, axes with nice ticks, colour
 * maps and the colour bar. The colour maps are piecewise linear through a
 * few anchor colours: a diverging blue-white-red (ColorBrewer RdBu) and a
 * viridis-like sequential map. */
#include "plot.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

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

int cc_plot_open(cc_plot *p, const char *path, double width, double height, cc_error *err)
{
    memset(p, 0, sizeof *p);
    int format = cc_plot_format_of(path);
    if (format < 0)
        return cc_error_set(err, "%s: the picture's name must end in .png, .svg or .pdf", path);
    p->format = (cc_plot_format)format;
    p->width = width;
    p->height = height;
    snprintf(p->path, sizeof p->path, "%s", path);
    switch (p->format) {
    case CC_PLOT_PNG:
        p->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)width, (int)height);
        break;
    case CC_PLOT_SVG:
        p->surface = cairo_svg_surface_create(path, width, height);
        break;
    case CC_PLOT_PDF:
        p->surface = cairo_pdf_surface_create(path, width, height);
        break;
    }
    if (cairo_surface_status(p->surface) != CAIRO_STATUS_SUCCESS) {
        cc_error_set(err, "%s: cannot create the picture: %s", path,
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

int cc_plot_close(cc_plot *p, cc_error *err)
{
    int rc = 0;
    if (!p->surface) return 0;
    cairo_status_t st = cairo_status(p->cr);
    if (st != CAIRO_STATUS_SUCCESS)
        rc = cc_error_set(err, "%s: drawing failed: %s", p->path, cairo_status_to_string(st));
    cairo_destroy(p->cr);
    if (rc == 0 && p->format == CC_PLOT_PNG) {
        st = cairo_surface_write_to_png(p->surface, p->path);
        if (st != CAIRO_STATUS_SUCCESS)
            rc = cc_error_set(err, "%s: cannot write: %s", p->path, cairo_status_to_string(st));
    }
    cairo_surface_finish(p->surface);
    st = cairo_surface_status(p->surface);
    if (rc == 0 && st != CAIRO_STATUS_SUCCESS)
        rc = cc_error_set(err, "%s: cannot write: %s", p->path, cairo_status_to_string(st));
    cairo_surface_destroy(p->surface);
    p->surface = NULL;
    p->cr = NULL;
    return rc;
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

double cc_plot_tick_step(double lo, double hi, int target)
{
    double span = fabs(hi - lo);
    if (!(span > 0) || !isfinite(span)) return 1;
    double raw = span / (target > 0 ? target : 5);
    double mag = pow(10, floor(log10(raw)));
    double norm = raw / mag;
    double step = norm < 1.5 ? 1 : norm < 3.5 ? 2 : norm < 7.5 ? 5 : 10;
    return step * mag;
}

static void tick_label(char *buf, size_t size, double v, double step)
{
    if (fabs(v) < step * 1e-6) v = 0;
    int decimals = step >= 1 ? 0 : (int)ceil(-log10(step) - 1e-9);
    if (decimals > 6) decimals = 6;
    snprintf(buf, size, "%.*f", decimals, v);
    /* a proper minus sign */
    if (buf[0] == '-') {
        char tmp[64];
        snprintf(tmp, sizeof tmp, "\xe2\x88\x92%s", buf + 1);
        snprintf(buf, size, "%s", tmp);
    }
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
    double sx = cc_plot_tick_step(a->xmin, a->xmax, (int)((a->x1 - a->x0) / 90));
    for (double v = ceil(a->xmin / sx) * sx; v <= a->xmax + sx * 1e-9; v += sx) {
        double x = floor(cc_plot_px(a, v)) + 0.5;
        cairo_move_to(cr, x, a->y1);
        cairo_line_to(cr, x, a->y1 + 5);
        cairo_stroke(cr);
        tick_label(buf, sizeof buf, v, sx);
        cc_plot_text(p, x, a->y1 + 8, 12, 0.5, 0, 0, 0, buf);
    }
    double sy = cc_plot_tick_step(a->ymin, a->ymax, (int)((a->y1 - a->y0) / 60));
    for (double v = ceil(a->ymin / sy) * sy; v <= a->ymax + sy * 1e-9; v += sy) {
        double y = floor(cc_plot_py(a, v)) + 0.5;
        cairo_move_to(cr, a->x0, y);
        cairo_line_to(cr, a->x0 - 5, y);
        cairo_stroke(cr);
        tick_label(buf, sizeof buf, v, sy);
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
    int steps = (int)h;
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
    double step = cc_plot_tick_step(vmin, vmax, (int)(h / 45));
    char buf[64];
    for (double v = ceil(vmin / step) * step; v <= vmax + step * 1e-9; v += step) {
        double yy = floor(y + h - (v - vmin) / (vmax - vmin) * h) + 0.5;
        cairo_move_to(cr, x + w, yy);
        cairo_line_to(cr, x + w + 4, yy);
        cairo_stroke(cr);
        tick_label(buf, sizeof buf, v, step);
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

int cc_plot_end(cc_plot *p, int rc, cc_error *err)
{
    cc_error close_err = {{0}};
    int rc2 = cc_plot_close(p, &close_err);
    if (rc != 0 || rc2 != 0) remove(p->path);
    if (rc != 0) return -1;
    if (rc2 != 0) {
        snprintf(err->message, sizeof err->message, "%s", close_err.message);
        return -1;
    }
    return 0;
}
