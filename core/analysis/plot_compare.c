/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Profiles of several runs overlaid (plot.h): for each run the profile
 * from the edge averaged over its two edges, mean with error bars, in its
 * own colour and marker; the traction profile with its theory dashed, the
 * tension profile with its springs dashed and T_s dotted when the runs
 * share it. One run keeps the figure with both edges (plot_charts.c). */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analyze.h"
#include "plot.h"

/* One run's edge-averaged profile. */
typedef struct profile {
    size_t n, n_springs;
    long n_samples;
    double *x, *y, *e, *dashed, *dashed_x; /* n (dashed: n_springs) */
} profile;

static void profile_free(profile *p)
{
    free(p->x);
    memset(p, 0, sizeof *p);
}

static int profile_alloc(profile *p, size_t n)
{
    memset(p, 0, sizeof *p);
    p->n = n;
    p->x = malloc(5 * (n ? n : 1) * sizeof *p->x);
    if (!p->x) return -1;
    p->y = p->x + n;
    p->e = p->y + n;
    p->dashed = p->e + n;
    p->dashed_x = p->dashed + n;
    return 0;
}

/* The mean of a and b, or the one that is finite. */
static double mean2(double a, double b)
{
    if (isfinite(a) && isfinite(b)) return 0.5 * a + 0.5 * b;
    return isfinite(a) ? a : b;
}

/* The SE of the mean of two edges: at most the mean of their SEs (equal
 * only when the edges are perfectly correlated), drawn as that bound. */
static double se2(double a, double b)
{
    return mean2(fabs(a), fabs(b));
}

static int traction_of(const cc_plot_source *src, profile *p, cc_error *err)
{
    cc_traction_result t;
    if (cc_analyze_traction(src->r, 1000, &t, err) != 0) return cc_plot_refused(src->file, err);
    int rc = profile_alloc(p, t.n) == 0 ? 0 : cc_error_set(err, "out of memory");
    for (size_t i = 0; rc == 0 && i < t.n; i++) {
        p->x[i] = p->dashed_x[i] = (double)i;
        p->y[i] = mean2(-t.left[i], t.right[i]); /* towards the edge */
        p->e[i] = se2(t.left_se[i], t.right_se[i]);
        p->dashed[i] = mean2(-t.left_theory[i], t.right_theory[i]);
    }
    p->n_springs = t.n;
    p->n_samples = t.n_samples;
    cc_traction_result_free(&t);
    return rc;
}

static int tension_of(const cc_plot_source *src, profile *p, double *t_s, cc_error *err)
{
    cc_tension_result t;
    if (cc_analyze_tension_profile(src->r, 1000, &t, err) != 0)
        return cc_plot_refused(src->file, err);
    int rc = profile_alloc(p, t.n) == 0 ? 0 : cc_error_set(err, "out of memory");
    for (size_t i = 0; rc == 0 && i < t.n; i++) {
        p->x[i] = (double)i;
        p->y[i] = mean2(t.left[i], t.right[i]);
        p->e[i] = se2(t.left_se[i], t.right_se[i]);
        p->dashed_x[i] = (double)i + 0.5;
        p->dashed[i] = i + 1 < t.n ? mean2(t.spring_left[i], t.spring_right[i]) : NAN;
    }
    p->n_springs = t.n > 0 ? t.n - 1 : 0;
    p->n_samples = t.n_samples;
    *t_s = NAN;
    cc_h5r_param(src->r, "T_s", t_s);
    cc_tension_result_free(&t);
    return rc;
}

/* a path through the shown points of x, y (broken at the others) */
static void path_of(cairo_t *cr, const cc_plot_area *a, const double *x, const double *y, size_t n)
{
    int pen = 0;
    cairo_new_path(cr);
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(x[i]) || !cc_plot_y_shown(a, y[i])) {
            pen = 0;
            continue;
        }
        if (pen)
            cairo_line_to(cr, cc_plot_px(a, x[i]), cc_plot_py(a, y[i]));
        else
            cairo_move_to(cr, cc_plot_px(a, x[i]), cc_plot_py(a, y[i]));
        pen = 1;
    }
}

static void widen(double v, double e, int logy, double *lo, double *hi)
{
    if (!isfinite(v)) return;
    double d = isfinite(e) ? fabs(e) : 0;
    if (logy) {
        if (!(v > 0)) return;
        *lo = fmin(*lo, v - d > 0 ? v - d : v);
        *hi = fmax(*hi, v + d);
        return;
    }
    *lo = fmin(*lo, v - d);
    *hi = fmax(*hi, v + d);
}

static int draw(cc_plot *pl, const profile *p, int n, const char *const *labels, int traction,
                double t_s, const char *name, cc_error *err)
{
    size_t cells = 0;
    long fewest = -1;
    int logy = pl->style.logy;
    double lo = logy ? INFINITY : 0, hi = logy ? -INFINITY : 0;
    for (int k = 0; k < n; k++) {
        cells = p[k].n > cells ? p[k].n : cells;
        if (fewest < 0 || p[k].n_samples < fewest) fewest = p[k].n_samples;
        for (size_t i = 0; i < p[k].n; i++) {
            widen(p[k].y[i], p[k].e[i], logy, &lo, &hi);
            if (i < p[k].n_springs) widen(p[k].dashed[i], 0, logy, &lo, &hi);
        }
    }
    if (cells == 0) return cc_plot_bad(err, "no profile to draw: fewer than 2 cells in every run");
    if (isfinite(t_s) && t_s > hi) hi = t_s;
    cc_plot_area a = {90, 56,  pl->width - 40, pl->height - 66, -0.5, (double)cells - 0.5, 0,
                      1,  logy};
    if (logy)
        cc_plot_log_range(&lo, &hi, 0.04);
    else
        cc_plot_range(&lo, &hi, 0.06, 1);
    a.ymin = lo;
    a.ymax = hi;
    cairo_t *cr = pl->cr;
    cairo_save(cr);
    cairo_rectangle(cr, a.x0, a.y0, a.x1 - a.x0, a.y1 - a.y0);
    cairo_clip(cr);
    for (int dotted_ts = 0; dotted_ts < 1 + isfinite(t_s); dotted_ts++) {
        double v = dotted_ts ? t_s : 0;
        if (!cc_plot_y_shown(&a, v) || v < a.ymin || v > a.ymax) continue;
        cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
        cairo_set_line_width(cr, 1);
        cc_plot_set_line_style(pl, dotted_ts ? 3 : 1);
        cairo_move_to(cr, a.x0, floor(cc_plot_py(&a, v)) + 0.5);
        cairo_line_to(cr, a.x1, floor(cc_plot_py(&a, v)) + 0.5);
        cairo_stroke(cr);
        cairo_set_dash(cr, NULL, 0, 0);
        if (dotted_ts) {
            cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
            cc_plot_text(pl, a.x0 + 6, cc_plot_py(&a, v) - 4, 12, 0, 1, 0, 0,
                         "T_s (stall tension)");
        }
    }
    double offset_step = n > 1 ? fmin(0.3 / (n - 1), 0.1) : 0;
    for (int k = 0; k < n; k++) {
        double rgb[3];
        cc_plot_series_colour(k, rgb);
        double off = (k - 0.5 * (n - 1)) * offset_step; /* side by side: the bars stay apart */
        /* dashed: the theory or the springs */
        path_of(cr, &a, p[k].dashed_x, p[k].dashed, p[k].n_springs);
        cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
        cairo_set_line_width(cr, 1.5);
        cc_plot_set_line_style(pl, 2);
        cairo_stroke(cr);
        cairo_set_dash(cr, NULL, 0, 0);
        double *x = malloc((p[k].n ? p[k].n : 1) * sizeof *x);
        if (!x) {
            cairo_restore(cr);
            return cc_error_set(err, "out of memory");
        }
        for (size_t i = 0; i < p[k].n; i++)
            x[i] = p[k].x[i] + off;
        path_of(cr, &a, x, p[k].y, p[k].n);
        cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
        cairo_set_line_width(cr, 1.5);
        cairo_stroke(cr);
        for (size_t i = 0; i < p[k].n; i++) {
            if (!cc_plot_y_shown(&a, p[k].y[i])) continue;
            double px = cc_plot_px(&a, x[i]);
            if (isfinite(p[k].e[i]) && p[k].e[i] > 0)
                cc_plot_error_bar(pl, px, cc_plot_py(&a, p[k].y[i] - p[k].e[i]),
                                  cc_plot_py(&a, p[k].y[i] + p[k].e[i]), rgb);
            cc_plot_marker(pl, px, cc_plot_py(&a, p[k].y[i]), k, rgb);
        }
        free(x);
    }
    cairo_restore(cr);
    char title[640];
    snprintf(title, sizeof title, "%s%s%s from the edge, mean of both edges, second half",
             name ? name : "", name && *name ? " \xe2\x80\x94 " : "",
             traction ? "traction" : "tension");
    cairo_set_source_rgb(cr, 0, 0, 0);
    cc_plot_axes(pl, &a, "cell counted from the edge (0 = outermost)",
                 traction ? "traction towards the edge (nN)" : "midpoint tension T (nN)", title);
    const char *text[CC_PLOT_MAX_CURVES + 1];
    double rgb[CC_PLOT_MAX_CURVES + 1][3];
    cc_plot_glyph glyph[CC_PLOT_MAX_CURVES + 1];
    double width = 0;
    for (int k = 0; k < n; k++) {
        text[k] = labels[k];
        cc_plot_series_colour(k, rgb[k]);
        glyph[k] = (cc_plot_glyph){CC_GLYPH_LINE_MARKER, k};
        width = fmax(width, 7.0 * (double)strlen(labels[k]));
    }
    text[n] = traction ? "dashed: theory c f(\xce\xa3 \xcf\x84), each run"
                       : "dashed: springs between cells, each run";
    rgb[n][0] = rgb[n][1] = rgb[n][2] = 0.5;
    glyph[n] = (cc_plot_glyph){CC_GLYPH_DASHED, 0};
    width = fmin(fmax(width, 250) + 48, a.x1 - a.x0);
    /* the legend where it hides fewer points: top or bottom right */
    long top = 0, bottom = 0;
    double h = 22.0 * (n + 1) + 18;
    for (int k = 0; k < n; k++)
        for (size_t i = 0; i < p[k].n; i++) {
            if (!cc_plot_y_shown(&a, p[k].y[i]) || cc_plot_px(&a, p[k].x[i]) < a.x1 - width - 8)
                continue;
            double py = cc_plot_py(&a, p[k].y[i]);
            top += py < a.y0 + h;
            bottom += py > a.y1 - h;
        }
    cc_plot_legend(pl, &a, n + 1, text, (const double(*)[3])rgb, glyph, width, bottom < top);
    cc_plot_caption(pl, 0,
                    "mean over samples of the two edges' mean; error bar: the mean of the two "
                    "edges' SE (a bound on the SE of their mean)");
    cc_plot_few_samples(pl, fewest, "mean \xc2\xb1 SE");
    return 0;
}

int cc_plot_profiles(const cc_plot_source *src, int n, const char *name, const char *what,
                     const char *path, const cc_plot_style *style, cc_error *err)
{
    if (!cc_plot_is_profile(what))
        return cc_error_set(err,
                            "unknown profile '%s'; expected traction-profile or "
                            "tension-profile",
                            what);
    if (n < 1 || n > CC_PLOT_MAX_CURVES)
        return cc_error_set(err, "%d inputs: expected 1 ... %d", n, CC_PLOT_MAX_CURVES);
    if (n == 1) return cc_plot_profile_style(&src[0], what, path, style, err);
    int traction = !strcmp(what, "traction-profile");
    profile p[CC_PLOT_MAX_CURVES];
    const char *labels[CC_PLOT_MAX_CURVES];
    int rc = 0, done = 0;
    double t_s = NAN;
    int same_ts = 1;
    for (; rc == 0 && done < n; done++) {
        cc_plot_source s = src[done];
        if (!s.file) s.file = "(file)";
        double ts = NAN;
        rc = traction ? traction_of(&s, &p[done], err) : tension_of(&s, &p[done], &ts, err);
        if (rc != 0) break;
        if (done == 0) t_s = ts;
        if (!(ts == t_s)) same_ts = 0;
        labels[done] = s.label ? s.label : cc_plot_source_name(&s);
    }
    cc_plot pl;
    if (rc == 0) rc = cc_plot_open_style(&pl, path, style, err);
    if (rc == 0)
        rc = cc_plot_end(&pl, draw(&pl, p, n, labels, traction, same_ts ? t_s : NAN, name, err),
                         err);
    for (int k = 0; k < done && k < n; k++)
        profile_free(&p[k]);
    return rc;
}
