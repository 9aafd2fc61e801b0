/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Curves against time of `cellclutch plot` (plot.h): the centre-of-mass
 * shift, mean over samples with a ±1 SD band, and the centre-of-mass speed,
 * of one source or of several overlaid (a base and its ablations, the
 * points of a sweep), each a colour (and past six colours a dash pattern)
 * with its label in a legend. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analyze.h"
#include "plot.h"

/* a + b kept finite */
static double clamped_sum(double a, double b)
{
    return fmin(fmax(a + b, -DBL_MAX), DBL_MAX);
}

/* The speed at every frame of c: the slope of the mean shift between the
 * frames a window (CC_PLOT_SPEED_WINDOW of the frames, at least one) before
 * and after, NaN where that is not finite. */
static void speed_of(const cc_com_result *c, double *v)
{
    size_t n = c->n_frames;
    size_t w = (size_t)floor(CC_PLOT_SPEED_WINDOW * (double)n / 2);
    if (w < 1) w = 1;
    for (size_t f = 0; f < n; f++) {
        size_t lo = f > w ? f - w : 0, hi = f + w < n ? f + w : n - 1;
        double dt = c->time[hi] - c->time[lo];
        double s = hi > lo && dt > 0 ? (c->mean[hi] - c->mean[lo]) / dt : NAN;
        v[f] = isfinite(s) ? s : NAN;
    }
}

/* a polyline through the shown points (page coordinates), broken at the
 * others; continues the current path when join is set (for a band, whose
 * edges are clamped to the axis' range on a log axis) */
static void polyline(cairo_t *cr, const cc_plot_area *a, const double *t, const double *y,
                     const double *dy, double sign, size_t n, int backwards, int join)
{
    int pen = join;
    for (size_t k = 0; k < n; k++) {
        size_t f = backwards ? n - 1 - k : k;
        double v = dy ? clamped_sum(y[f], sign * (isfinite(dy[f]) ? dy[f] : 0)) : y[f];
        if (join && a->logy) v = fmax(v, a->ymin);
        if (!isfinite(t[f]) || !cc_plot_y_shown(a, v)) {
            pen = join;
            continue;
        }
        if (pen)
            cairo_line_to(cr, cc_plot_px(a, t[f]), cc_plot_py(a, v));
        else
            cairo_move_to(cr, cc_plot_px(a, t[f]), cc_plot_py(a, v));
        pen = 1;
    }
}

/* The widest of the labels at the legend's size (layout units). */
static double widest(cc_plot *p, const char *const *labels, int n)
{
    double w = 0;
    cairo_save(p->cr);
    cairo_set_font_size(p->cr, 12);
    for (int i = 0; i < n; i++) {
        cairo_text_extents_t te;
        cairo_text_extents(p->cr, labels[i], &te);
        w = fmax(w, te.x_advance);
    }
    cairo_restore(p->cr);
    return w;
}

/* Whether the legend box (its width and n rows at the right) would hide
 * fewer points at the bottom of area a than at its top. */
static int legend_at_bottom(const cc_plot_area *a, double **y, const cc_com_result *c, int n,
                            double width, int rows)
{
    double lx = a->x1 - width - 8, h = 22.0 * rows + 18;
    long top = 0, bottom = 0;
    for (int i = 0; i < n; i++)
        for (size_t f = 0; f < c[i].n_frames; f++) {
            if (!isfinite(c[i].time[f]) || !cc_plot_y_shown(a, y[i][f])) continue;
            if (cc_plot_px(a, c[i].time[f]) < lx) continue;
            double py = cc_plot_py(a, y[i][f]);
            top += py < a->y0 + h;
            bottom += py > a->y1 - h;
        }
    return bottom < top;
}

int cc_plot_curves_draw(cc_plot *p, const cc_com_result *c, const char *const *labels, int n,
                        const char *what, const cc_h5r_sample *events, const char *file,
                        const char *name, cc_error *err)
{
    if (!file) file = "(data)";
    if (!name) name = "";
    int speed = !strcmp(what, "speed");
    if (n < 1 || n > CC_PLOT_MAX_CURVES || (!speed && strcmp(what, "com")))
        return cc_error_set(err, "%d curves of '%s': expected 1 ... %d of com or speed", n, what,
                            CC_PLOT_MAX_CURVES);
    double **y = calloc((size_t)n, sizeof *y);
    if (!y) return cc_error_set(err, "out of memory");
    int rc = 0;
    for (int i = 0; rc == 0 && i < n; i++) {
        if (!speed) {
            y[i] = c[i].mean;
            continue;
        }
        y[i] = malloc((c[i].n_frames ? c[i].n_frames : 1) * sizeof **y);
        if (!y[i])
            rc = cc_error_set(err, "out of memory");
        else
            speed_of(&c[i], y[i]);
    }
    int logy = p->style.logy, band_any = 0;
    double tmin = INFINITY, tmax = -INFINITY, ymin = speed ? INFINITY : 0, ymax = -ymin;
    double lmin = INFINITY, lmax = -INFINITY;
    size_t shown = 0, hidden = 0;
    long fewest = -1;
    for (int i = 0; rc == 0 && i < n; i++) {
        int band = !speed && c[i].n_samples > 1;
        band_any |= band;
        if (fewest < 0 || c[i].n_samples < fewest) fewest = c[i].n_samples;
        for (size_t f = 0; f < c[i].n_frames; f++) {
            if (!isfinite(c[i].time[f]) || !isfinite(y[i][f])) continue;
            shown++;
            tmin = fmin(tmin, c[i].time[f]);
            tmax = fmax(tmax, c[i].time[f]);
            double sd = band && isfinite(c[i].sd[f]) ? c[i].sd[f] : 0;
            ymin = fmin(ymin, clamped_sum(y[i][f], -sd));
            ymax = fmax(ymax, clamped_sum(y[i][f], sd));
            if (y[i][f] > 0) {
                lmin = fmin(lmin, y[i][f]);
                lmax = fmax(lmax, clamped_sum(y[i][f], sd));
            } else {
                hidden++;
            }
        }
    }
    if (rc == 0 && shown == 0)
        rc = cc_plot_bad(err,
                         "%s: the centre of mass is not finite at any recorded time "
                         "(frames/time, cells/x)",
                         file);
    if (rc != 0) {
        for (int i = 0; speed && i < n; i++)
            free(y[i]);
        free(y);
        return rc;
    }
    cc_plot_range(&tmin, &tmax, 0, 0);
    cc_plot_area a = {90, 56, p->width - 40, p->height - 66, tmin, tmax, 0, 1, logy};
    if (logy) {
        cc_plot_log_range(&lmin, &lmax, 0.04);
        a.ymin = lmin;
        a.ymax = lmax;
    } else {
        cc_plot_range(&ymin, &ymax, 0.06, 0);
        a.ymin = ymin;
        a.ymax = ymax;
    }
    cairo_t *cr = p->cr;
    cairo_save(cr);
    cairo_rectangle(cr, a.x0, a.y0, a.x1 - a.x0, a.y1 - a.y0);
    cairo_clip(cr);
    if (!logy) { /* zero line */
        cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
        cairo_set_line_width(cr, 1);
        cairo_move_to(cr, a.x0, floor(cc_plot_py(&a, 0)) + 0.5);
        cairo_line_to(cr, a.x1, floor(cc_plot_py(&a, 0)) + 0.5);
        cairo_stroke(cr);
    }
    for (int i = 0; i < n; i++) {
        double rgb[3];
        cc_plot_series_colour(i, rgb);
        if (!speed && c[i].n_samples > 1) {
            cairo_new_path(cr);
            polyline(cr, &a, c[i].time, c[i].mean, c[i].sd, 1, c[i].n_frames, 0, 1);
            polyline(cr, &a, c[i].time, c[i].mean, c[i].sd, -1, c[i].n_frames, 1, 1);
            cairo_close_path(cr);
            if (n == 1)
                cairo_set_source_rgba(cr, 0.26, 0.58, 0.77, 0.35);
            else
                cairo_set_source_rgba(cr, rgb[0], rgb[1], rgb[2], 0.15);
            cairo_fill(cr);
        }
    }
    for (int i = 0; i < n; i++) {
        double rgb[3];
        cc_plot_series_colour(i, rgb);
        cairo_new_path(cr);
        polyline(cr, &a, c[i].time, y[i], NULL, 0, c[i].n_frames, 0, 0);
        if (n == 1)
            cairo_set_source_rgb(cr, 0.02, 0.19, 0.38);
        else
            cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
        cairo_set_line_width(cr, 2);
        cc_plot_set_line_style(p, 1 + (i / 6) % 3);
        cairo_stroke(cr);
        cairo_set_dash(cr, NULL, 0, 0);
    }
    if (events) cc_plot_event_lines(p, &a, events, 0); /* the boundary events of sample 0 */
    cairo_restore(cr);

    char title[512], spread[96] = "";
    if (band_any && n == 1)
        snprintf(spread, sizeof spread, ", mean \xc2\xb1 1 SD over %ld samples", c[0].n_samples);
    else if (band_any)
        snprintf(spread, sizeof spread, ", mean \xc2\xb1 1 SD over samples");
    else if (n == 1 && c[0].n_samples == 1)
        snprintf(spread, sizeof spread, " (1 sample)");
    snprintf(title, sizeof title, "%s%s%s%s", name, *name ? " \xe2\x80\x94 " : "",
             speed ? "centre-of-mass speed" : "centre-of-mass shift", spread);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cc_plot_axes(
        p, &a, "time t (min)",
        speed ? "centre-of-mass speed (\xc2\xb5m/min)" : "centre-of-mass shift (\xc2\xb5m)", title);
    if (labels && n > 1) {
        double rgb[CC_PLOT_MAX_CURVES][3];
        cc_plot_glyph glyph[CC_PLOT_MAX_CURVES];
        for (int i = 0; i < n; i++) {
            cc_plot_series_colour(i, rgb[i]);
            int style = 1 + (i / 6) % 3;
            glyph[i].kind = style == 1   ? CC_GLYPH_LINE
                            : style == 2 ? CC_GLYPH_DASHED
                                         : CC_GLYPH_DOTTED;
            glyph[i].shape = 0;
        }
        double width = fmin(widest(p, labels, n) + 48, a.x1 - a.x0);
        int bottom = legend_at_bottom(&a, y, c, n, width, n);
        cc_plot_legend(p, &a, n, labels, (const double(*)[3])rgb, glyph, width, bottom);
    }
    if (speed)
        cc_plot_caption(p, 0, "speed: slope of the mean shift over a window of %g %% of the frames",
                        100 * CC_PLOT_SPEED_WINDOW);
    if (logy && hidden > 0)
        cc_plot_caption(p, 1, "warning: --logy: %zu point(s) \xe2\x89\xa4 0 left out", hidden);
    cc_plot_few_samples(p, fewest, speed ? "the mean" : "mean \xc2\xb1 1 SD");
    for (int i = 0; speed && i < n; i++)
        free(y[i]);
    free(y);
    return 0;
}

int cc_plot_com(cc_plot *p, const cc_com_result *c, const cc_h5r_sample *events, const char *file,
                const char *model_name, cc_error *err)
{
    return cc_plot_curves_draw(p, c, NULL, 1, "com", events, file, model_name, err);
}

/* Why the centre of mass of r is not finite everywhere: the first value of
 * a sample that is not (CC_PLOT_BAD_DATA), or 0 when every value is finite
 * (a sum overflowed). */
static int find_non_finite(cc_h5r *r, const char *file, cc_error *err)
{
    for (long k = 0; k < cc_h5r_get_info(r)->samples; k++) {
        cc_h5r_sample s;
        if (cc_h5r_read_sample(r, k, &s, err) != 0) return cc_plot_refused(file, err);
        int rc = cc_plot_frames_ok(&s, file, err);
        cc_h5r_sample_free(&s);
        if (rc != 0) return rc;
    }
    return 0;
}

int cc_plot_curves(const cc_plot_source *src, int n, const char *name, const char *what,
                   const char *path, const cc_plot_style *style, cc_error *err)
{
    if (n < 1 || n > CC_PLOT_MAX_CURVES)
        return cc_error_set(err, "%d inputs: expected 1 ... %d", n, CC_PLOT_MAX_CURVES);
    cc_com_result *c = calloc((size_t)n, sizeof *c);
    const char **labels = calloc((size_t)n, sizeof *labels);
    if (!c || !labels) {
        free(c);
        free(labels);
        return cc_error_set(err, "out of memory");
    }
    int rc = 0, done = 0;
    for (; rc == 0 && done < n; done++) {
        const char *file = src[done].file ? src[done].file : "(file)";
        if (cc_analyze_com(src[done].r, &c[done], err) != 0) {
            rc = cc_plot_refused(file, err);
            break;
        }
        labels[done] = src[done].label ? src[done].label : cc_plot_source_name(&src[done]);
        for (size_t f = 0; rc == 0 && f < c[done].n_frames; f++)
            if (!isfinite(c[done].time[f]) || !isfinite(c[done].mean[f]))
                rc = find_non_finite(src[done].r, file, err);
    }
    cc_h5r_sample s, *events = NULL;
    if (rc == 0 && n == 1 && cc_h5r_read_sample(src[0].r, 0, &s, err) == 0) events = &s;
    cc_plot p;
    if (rc == 0) rc = cc_plot_open_style(&p, path, style, err);
    if (rc == 0) {
        if (!name && n == 1) name = cc_plot_source_name(&src[0]);
        rc = cc_plot_curves_draw(&p, c, n > 1 ? labels : NULL, n, what, events, src[0].file, name,
                                 err);
        rc = cc_plot_end(&p, rc, err);
    }
    if (events) cc_h5r_sample_free(events);
    for (int i = 0; i < done && i < n; i++)
        cc_com_result_free(&c[i]);
    free(c);
    free(labels);
    return rc;
}
