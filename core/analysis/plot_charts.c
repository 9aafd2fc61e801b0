/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Profiles and cross-run charts of `cellclutch plot` (plot.h): the per-cell
 * traction and tension profiles from the edges of one output file, and
 * charts (scatter, error bars, histogram) of a small CSV file that
 * models/reproduce_report.py writes from the analyses of many runs. */
#include <ctype.h>
#include <errno.h>
#include <fcntl.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "analyze.h"
#include "csv.h"
#include "plot.h"

/* a + b kept finite */
static double clamped_sum(double a, double b)
{
    return fmin(fmax(a + b, -DBL_MAX), DBL_MAX);
}

/* widen [lo, hi] to the finite y ± e (kept finite) */
static void y_range(const double *y, const double *e, size_t n, double *lo, double *hi)
{
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(y[i])) continue;
        double d = e && isfinite(e[i]) ? fabs(e[i]) : 0;
        *lo = fmin(*lo, clamped_sum(y[i], -d));
        *hi = fmax(*hi, clamped_sum(y[i], d));
    }
}

/* widen [lo, hi] to the positive y ± e (y - e only where it is positive) */
static void y_range_log(const double *y, const double *e, size_t n, double *lo, double *hi)
{
    for (size_t i = 0; i < n; i++) {
        if (!(y[i] > 0) || !isfinite(y[i])) continue;
        double d = e && isfinite(e[i]) ? fabs(e[i]) : 0;
        double low = y[i] - d > 0 ? y[i] - d : y[i];
        *lo = fmin(*lo, low);
        *hi = fmax(*hi, clamped_sum(y[i], d));
    }
}

static void pad_range(double *lo, double *hi, int zero)
{
    cc_plot_range(lo, hi, 0.06, zero);
}

/* The y range of an area: linear (from lo, hi) or, with the style's logy,
 * of the positive values (from llo, lhi). */
static void area_y(const cc_plot *p, cc_plot_area *a, double lo, double hi, double llo, double lhi,
                   int zero)
{
    a->logy = p->style.logy;
    if (a->logy) {
        cc_plot_log_range(&llo, &lhi, 0.04);
        a->ymin = llo;
        a->ymax = lhi;
    } else {
        pad_range(&lo, &hi, zero);
        a->ymin = lo;
        a->ymax = hi;
    }
}

/* line: 0 none, 1 solid, 2 dashed; markers: shape, or -1 for none */
static void draw_series(cc_plot *p, const cc_plot_area *a, const double *x, const double *y,
                        const double *e, size_t n, const double rgb[3], int line, int shape)
{
    cairo_t *cr = p->cr;
    cairo_save(cr);
    cairo_rectangle(cr, a->x0, a->y0, a->x1 - a->x0, a->y1 - a->y0);
    cairo_clip(cr);
    if (line) {
        cairo_new_path(cr);
        int pen = 0;
        for (size_t i = 0; i < n; i++) {
            if (!isfinite(x[i]) || !cc_plot_y_shown(a, y[i])) {
                pen = 0;
                continue;
            }
            double px = cc_plot_px(a, x[i]), py = cc_plot_py(a, y[i]);
            if (pen)
                cairo_line_to(cr, px, py);
            else
                cairo_move_to(cr, px, py);
            pen = 1;
        }
        cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
        cairo_set_line_width(cr, line == 2 ? 2 : 1.5);
        cc_plot_set_line_style(p, line);
        cairo_stroke(cr);
        cairo_set_dash(cr, NULL, 0, 0);
    }
    for (size_t i = 0; e && i < n; i++)
        if (isfinite(x[i]) && cc_plot_y_shown(a, y[i]) && isfinite(e[i]) && e[i] > 0)
            cc_plot_error_bar(p, cc_plot_px(a, x[i]), cc_plot_py(a, clamped_sum(y[i], -e[i])),
                              cc_plot_py(a, clamped_sum(y[i], e[i])), rgb);
    for (size_t i = 0; shape >= 0 && i < n; i++)
        if (isfinite(x[i]) && cc_plot_y_shown(a, y[i]))
            cc_plot_marker(p, cc_plot_px(a, x[i]), cc_plot_py(a, y[i]), shape, rgb);
    cairo_restore(cr);
}

/* a horizontal reference line at y, grey, dotted when dotted */
static void hline(cc_plot *p, const cc_plot_area *a, double y, int dotted)
{
    if (!(y >= a->ymin && y <= a->ymax) || !cc_plot_y_shown(a, y)) return;
    cairo_t *cr = p->cr;
    cairo_save(cr);
    cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
    cairo_set_line_width(cr, 1);
    if (dotted) {
        const double dash[] = {2, 3};
        cairo_set_dash(cr, dash, 2, 0);
    }
    double py = floor(cc_plot_py(a, y)) + 0.5;
    cairo_move_to(cr, a->x0, py);
    cairo_line_to(cr, a->x1, py);
    cairo_stroke(cr);
    cairo_restore(cr);
}

/* ---- profiles
 * ------------------------------------------------------------------ */

int cc_plot_is_profile(const char *what)
{
    return !strcmp(what, "traction-profile") || !strcmp(what, "tension-profile");
}

int cc_plot_traction_profile(cc_plot *p, const cc_traction_result *t, const char *model_name,
                             cc_error *err)
{
    if (t->n == 0) return cc_plot_bad(err, "no traction profile: fewer than 2 cells");
    size_t n = t->n;
    double *buf = malloc(7 * n * sizeof *buf);
    if (!buf) return cc_error_set(err, "out of memory");
    /* traction towards the cluster's outside: -tau on the left, +tau on the right
     */
    double *x = buf, *l = buf + n, *rt = buf + 2 * n, *lth = buf + 3 * n, *rth = buf + 4 * n;
    double *rx = buf + 5 * n, *lx = buf + 6 * n;
    for (size_t i = 0; i < n; i++) {
        x[i] = (double)i;
        lx[i] = (double)i - 0.12;
        rx[i] = (double)i + 0.12;
        l[i] = -t->left[i];
        rt[i] = t->right[i];
        lth[i] = -t->left_theory[i];
        rth[i] = t->right_theory[i];
    }
    double lo = INFINITY, hi = -INFINITY;
    y_range(l, t->left_se, n, &lo, &hi);
    y_range(rt, t->right_se, n, &lo, &hi);
    y_range(lth, NULL, n, &lo, &hi);
    y_range(rth, NULL, n, &lo, &hi);
    double llo = INFINITY, lhi = -INFINITY;
    y_range_log(l, t->left_se, n, &llo, &lhi);
    y_range_log(rt, t->right_se, n, &llo, &lhi);
    y_range_log(lth, NULL, n, &llo, &lhi);
    y_range_log(rth, NULL, n, &llo, &lhi);
    cc_plot_area a = {90, 56, p->width - 40, p->height - 66, -0.5, (double)n - 0.5, 0, 1, 0};
    area_y(p, &a, lo, hi, llo, lhi, 1);
    double c[4][3];
    for (int k = 0; k < 2; k++)
        cc_plot_series_colour(k, c[k]);
    hline(p, &a, 0, 0);
    draw_series(p, &a, x, lth, NULL, n, c[0], 2, -1);
    draw_series(p, &a, x, rth, NULL, n, c[1], 2, -1);
    draw_series(p, &a, lx, l, t->left_se, n, c[0], 1, 0);
    draw_series(p, &a, rx, rt, t->right_se, n, c[1], 1, 1);
    char title[256];
    snprintf(title, sizeof title,
             "%s \xe2\x80\x94 traction from the edge, second half, mean \xc2\xb1 "
             "SE over %ld "
             "sample%s",
             model_name ? model_name : "", t->n_samples, t->n_samples == 1 ? "" : "s");
    cairo_set_source_rgb(p->cr, 0, 0, 0);
    cc_plot_axes(p, &a, "cell counted from the edge (0 = outermost)",
                 "traction towards the edge (nN)", title);
    const char *names[] = {"left edge", "right edge",
                           "dashed: theory c f(\xce\xa3 \xcf\x84) per edge (Fig 2g)"};
    double grey[3] = {0.5, 0.5, 0.5};
    const double rgb[3][3] = {
        {c[0][0], c[0][1], c[0][2]}, {c[1][0], c[1][1], c[1][2]}, {grey[0], grey[1], grey[2]}};
    const cc_plot_glyph glyph[3] = {
        {CC_GLYPH_LINE_MARKER, 0}, {CC_GLYPH_LINE_MARKER, 1}, {CC_GLYPH_DASHED, 0}};
    cc_plot_legend(p, &a, 3, names, rgb, glyph, 330, 0);
    cc_plot_few_samples(p, t->n_samples, "mean \xc2\xb1 SE");
    free(buf);
    return 0;
}

int cc_plot_tension_profile(cc_plot *p, const cc_tension_result *t, double t_s,
                            const char *model_name, cc_error *err)
{
    if (t->n == 0) return cc_plot_bad(err, "no tension profile: fewer than 2 cells");
    size_t n = t->n;
    double *buf = malloc(3 * n * sizeof *buf);
    if (!buf) return cc_error_set(err, "out of memory");
    double *lx = buf, *rx = buf + n, *sx = buf + 2 * n;
    for (size_t i = 0; i < n; i++) {
        lx[i] = (double)i - 0.12;
        rx[i] = (double)i + 0.12;
        sx[i] = (double)i + 0.5;
    }
    double lo = INFINITY, hi = -INFINITY;
    y_range(t->left, t->left_se, n, &lo, &hi);
    y_range(t->right, t->right_se, n, &lo, &hi);
    y_range(t->spring_left, NULL, n - 1, &lo, &hi);
    y_range(t->spring_right, NULL, n - 1, &lo, &hi);
    if (isfinite(t_s) && t_s > hi) hi = t_s;
    double llo = INFINITY, lhi = -INFINITY;
    y_range_log(t->left, t->left_se, n, &llo, &lhi);
    y_range_log(t->right, t->right_se, n, &llo, &lhi);
    y_range_log(t->spring_left, NULL, n - 1, &llo, &lhi);
    y_range_log(t->spring_right, NULL, n - 1, &llo, &lhi);
    if (isfinite(t_s) && t_s > lhi) lhi = t_s;
    cc_plot_area a = {90, 56, p->width - 40, p->height - 66, -0.5, (double)n - 0.5, 0, 1, 0};
    area_y(p, &a, lo, hi, llo, lhi, 1);
    double c[2][3];
    for (int k = 0; k < 2; k++)
        cc_plot_series_colour(k, c[k]);
    hline(p, &a, 0, 0);
    if (isfinite(t_s)) {
        hline(p, &a, t_s, 1);
        cairo_set_source_rgb(p->cr, 0.4, 0.4, 0.4);
        cc_plot_text(p, a.x0 + 6, cc_plot_py(&a, t_s) - 4, 12, 0, 1, 0, 0, "T_s (stall tension)");
    }
    if (n > 1) {
        draw_series(p, &a, sx, t->spring_left, NULL, n - 1, c[0], 2, -1);
        draw_series(p, &a, sx, t->spring_right, NULL, n - 1, c[1], 2, -1);
    }
    draw_series(p, &a, lx, t->left, t->left_se, n, c[0], 1, 0);
    draw_series(p, &a, rx, t->right, t->right_se, n, c[1], 1, 1);
    char title[256];
    snprintf(title, sizeof title,
             "%s \xe2\x80\x94 tension from the edge, second half, mean \xc2\xb1 "
             "SE over %ld "
             "sample%s",
             model_name ? model_name : "", t->n_samples, t->n_samples == 1 ? "" : "s");
    cairo_set_source_rgb(p->cr, 0, 0, 0);
    cc_plot_axes(p, &a, "cell counted from the edge (0 = outermost)", "tension (nN)", title);
    const char *names[] = {"left edge, midpoint T", "right edge, midpoint T",
                           "dashed: springs between cells, per edge"};
    const double rgb[3][3] = {
        {c[0][0], c[0][1], c[0][2]}, {c[1][0], c[1][1], c[1][2]}, {0.5, 0.5, 0.5}};
    const cc_plot_glyph glyph[3] = {
        {CC_GLYPH_LINE_MARKER, 0}, {CC_GLYPH_LINE_MARKER, 1}, {CC_GLYPH_DASHED, 0}};
    cc_plot_legend(p, &a, 3, names, rgb, glyph, 310, 1);
    cc_plot_few_samples(p, t->n_samples, "mean \xc2\xb1 SE");
    free(buf);
    return 0;
}

static int traction_figure(const cc_plot_source *src, const char *path, const cc_plot_style *style,
                           cc_error *err)
{
    cc_traction_result t;
    if (cc_analyze_traction(src->r, 1000, &t, err) != 0) return cc_plot_refused(src->file, err);
    cc_plot p;
    int rc = cc_plot_open_style(&p, path, style, err);
    if (rc == 0)
        rc = cc_plot_end(&p, cc_plot_traction_profile(&p, &t, cc_plot_source_name(src), err), err);
    cc_traction_result_free(&t);
    return rc;
}

static int tension_figure(const cc_plot_source *src, const char *path, const cc_plot_style *style,
                          cc_error *err)
{
    cc_tension_result t;
    if (cc_analyze_tension_profile(src->r, 1000, &t, err) != 0)
        return cc_plot_refused(src->file, err);
    double t_s = NAN;
    cc_h5r_param(src->r, "T_s", &t_s);
    cc_plot p;
    int rc = cc_plot_open_style(&p, path, style, err);
    if (rc == 0)
        rc = cc_plot_end(&p, cc_plot_tension_profile(&p, &t, t_s, cc_plot_source_name(src), err),
                         err);
    cc_tension_result_free(&t);
    return rc;
}

int cc_plot_profile_style(const cc_plot_source *src, const char *what, const char *path,
                          const cc_plot_style *style, cc_error *err)
{
    if (!cc_plot_is_profile(what))
        return cc_error_set(err,
                            "unknown profile '%s'; expected traction-profile or "
                            "tension-profile",
                            what);
    cc_plot_source s = *src;
    if (!s.file) s.file = "(file)";
    return !strcmp(what, "traction-profile") ? traction_figure(&s, path, style, err)
                                             : tension_figure(&s, path, style, err);
}

int cc_plot_profile(cc_h5r *r, const char *file, const char *what, const char *path, cc_error *err)
{
    cc_plot_source s = {r, file, NULL, NULL};
    return cc_plot_profile_style(&s, what, path, NULL, err);
}

/* ---- charts from CSV
 * ---------------------------------------------------------- */

#define CHART_MAX_SERIES 16
#define CHART_MAX_POINTS 4096
#define CHART_MAX_LINE   4096

typedef struct chart {
    char title[256], xlabel[256], ylabel[256];
    int diagonal;
    int n_series;
    char series[CHART_MAX_SERIES][128];
    size_t n;
    int s[CHART_MAX_POINTS];
    double x[CHART_MAX_POINTS], y[CHART_MAX_POINTS], e[CHART_MAX_POINTS];
} chart;

int cc_plot_is_chart(const char *what)
{
    return !strcmp(what, "scatter") || !strcmp(what, "errorbar") || !strcmp(what, "histogram");
}

static char *trim(char *s)
{
    while (isspace((unsigned char)*s))
        s++;
    size_t len = strlen(s);
    while (len > 0 && isspace((unsigned char)s[len - 1]))
        s[--len] = 0;
    return s;
}

static int utf8_ok(const char *s, const char *name, long lineno, cc_error *err)
{
    size_t n = strlen(s);
    for (size_t i = 0; i < n;) {
        size_t len = cc_plot_utf8_char((const unsigned char *)s + i, n - i);
        if (!len)
            return cc_plot_bad(err, "%s:%ld: byte %zu (0x%02x) is not UTF-8 text", name, lineno,
                               i + 1, (unsigned char)s[i]);
        i += len;
    }
    return 0;
}

/* A value of column `column`: a number within the range of a double, or nan
 * (any case) for none; not infinite. */
static int parse_value(const char *s, const char *column, double *v, const char *name, long lineno,
                       cc_error *err)
{
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    int range = errno == ERANGE;
    if (end == s || *end)
        return cc_plot_bad(err, "%s:%ld: '%s' is not a number (column %s; nan for none)", name,
                           lineno, s, column);
    if (range && fabs(*v) > 1)
        return cc_plot_bad(err,
                           "%s:%ld: '%s' is beyond the range of a double, \xc2\xb1%g "
                           "(column %s)",
                           name, lineno, s, DBL_MAX, column);
    if (isinf(*v))
        return cc_plot_bad(err, "%s:%ld: '%s' is not finite (column %s; nan for none)", name,
                           lineno, s, column);
    return 0; /* an underflow reads as the nearest double (0 or subnormal) */
}

/* a '# key: value' line */
static void comment_line(chart *c, char *s)
{
    char *colon = strchr(s, ':');
    if (!colon) return;
    *colon = 0;
    char *key = trim(s + 1), *val = trim(colon + 1);
    if (!strcmp(key, "title"))
        snprintf(c->title, sizeof c->title, "%s", val);
    else if (!strcmp(key, "x"))
        snprintf(c->xlabel, sizeof c->xlabel, "%s", val);
    else if (!strcmp(key, "y"))
        snprintf(c->ylabel, sizeof c->ylabel, "%s", val);
    else if (!strcmp(key, "diagonal"))
        c->diagonal = !strcmp(val, "yes");
}

/* a data row 'series,x,y,yerr' of n fields: the numbers are the last
 * three, so that an unquoted series name may hold commas too (the leading
 * fields joined again); a line break in a quoted name is drawn as a space */
static int data_row(chart *c, char **field, int n, const char *record, const char *name,
                    long lineno, cc_error *err)
{
    static const char *const column[3] = {"x", "y", "yerr"};
    if (n < 4)
        return cc_plot_bad(err, "%s:%ld: expected 'series,x,y,yerr' (4 fields), got '%.200s'", name,
                           lineno, record);
    double v[3];
    for (int k = 0; k < 3; k++) {
        int rc = parse_value(field[n - 3 + k], column[k], &v[k], name, lineno, err);
        if (rc != 0) return rc;
    }
    if (c->n >= CHART_MAX_POINTS)
        return cc_plot_bad(err, "%s:%ld: more than %d points", name, lineno, CHART_MAX_POINTS);
    char key[sizeof c->series[0]];
    size_t len = 0;
    for (int k = 0; k < n - 3 && len + 1 < sizeof key; k++)
        len += (size_t)snprintf(key + len, sizeof key - len, "%s%s", k ? "," : "", field[k]);
    for (char *p = key; *p; p++)
        if (*p == '\n' || *p == '\r') *p = ' ';
    int si = 0;
    while (si < c->n_series && strcmp(c->series[si], key) != 0)
        si++;
    if (si == c->n_series) {
        if (c->n_series >= CHART_MAX_SERIES)
            return cc_plot_bad(err, "%s:%ld: more than %d series", name, lineno, CHART_MAX_SERIES);
        snprintf(c->series[c->n_series++], sizeof c->series[0], "%s", key);
    }
    c->s[c->n] = si;
    c->x[c->n] = v[0];
    c->y[c->n] = v[1];
    c->e[c->n] = v[2];
    c->n++;
    return 0;
}

/* The chart file: '#' comment lines, the header, then the data rows, as
 * RFC 4180 CSV (quoted fields, doubled quotes, CRLF or LF, line breaks in
 * quotes); blank lines are skipped. Errors name the record's first line. */
static int chart_read(FILE *f, const char *name, chart *c, cc_error *err)
{
    char *line = malloc(CHART_MAX_LINE + 1), *unquoted = malloc(CHART_MAX_LINE + 1);
    char **field = malloc((CHART_MAX_LINE / 2 + 2) * sizeof *field);
    int rc = 0;
    if (!line || !unquoted || !field) rc = cc_error_set(err, "out of memory");
    long lineno = 1, lines = 0;
    int header = 0;
    while (rc == 0) {
        lineno += lines;
        rc = cc_csv_read_record(f, line, CHART_MAX_LINE + 1, name, lineno, &lines, err);
        if (rc <= 0) break;
        rc = utf8_ok(line, name, lineno, err);
        if (rc != 0) break;
        char *s = trim(line);
        if (!*s) continue;
        if (*s == '#') {
            comment_line(c, s);
            continue;
        }
        int n = cc_csv_split(s, unquoted, field, CHART_MAX_LINE / 2 + 2, name, lineno, err);
        if (n < 0) {
            rc = n;
            break;
        }
        if (!header) {
            if (n != 4 || strcmp(field[0], "series") || strcmp(field[1], "x") ||
                strcmp(field[2], "y") || strcmp(field[3], "yerr")) {
                rc = cc_plot_bad(err, "%s:%ld: expected the header 'series,x,y,yerr', got '%.200s'",
                                 name, lineno, s);
                break;
            }
            header = 1;
            continue;
        }
        rc = data_row(c, field, n, s, name, lineno, err);
    }
    free(line);
    free(unquoted);
    free(field);
    if (rc == 0 && !header)
        rc = cc_plot_bad(err, "%s: no header 'series,x,y,yerr' (is it a chart CSV?)", name);
    if (rc == 0 && c->n == 0) rc = cc_plot_bad(err, "%s: no data rows", name);
    return rc;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* A histogram's bin width: the smallest gap between distinct finite x
 * (sorted, so n log n); with none, a width that shows at x's magnitude. */
static double bin_width(const chart *c)
{
    double *v = malloc((c->n ? c->n : 1) * sizeof *v), scale = 0;
    size_t m = 0;
    for (size_t i = 0; i < c->n; i++)
        if (isfinite(c->x[i])) {
            scale = fmax(scale, fabs(c->x[i]));
            if (v) v[m++] = c->x[i];
        }
    double bin = INFINITY;
    if (v) {
        qsort(v, m, sizeof *v, cmp_double);
        for (size_t i = 1; i < m; i++) {
            double d = v[i] - v[i - 1];
            if (d > 0 && d < bin) bin = d;
        }
        free(v);
    }
    return isfinite(bin) ? bin : fmax(1.0, 0.1 * fmin(scale, DBL_MAX / 4));
}

static int chart_draw(cc_plot *p, const chart *c, const char *what)
{
    int hist = !strcmp(what, "histogram"), scatter = !strcmp(what, "scatter");
    double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    for (size_t i = 0; i < c->n; i++) {
        if (isfinite(c->x[i])) {
            if (c->x[i] < xlo) xlo = c->x[i];
            if (c->x[i] > xhi) xhi = c->x[i];
        }
    }
    y_range(c->y, hist ? NULL : c->e, c->n, &ylo, &yhi);
    double bin = 1; /* histogram: the smallest gap between distinct x */
    if (hist) {
        bin = bin_width(c);
        xlo = clamped_sum(xlo, -0.5 * bin);
        xhi = clamped_sum(xhi, 0.5 * bin);
        if (fabs(xlo) < 1e-6 * bin) xlo = 0; /* the tick at 0 survives rounding */
        cc_plot_range(&xlo, &xhi, 0, 0);
    } else if (scatter && c->diagonal) {
        double lo = fmin(xlo, ylo), hi = fmax(xhi, yhi);
        xlo = ylo = lo;
        xhi = yhi = hi;
    }
    pad_range(&ylo, &yhi, hist);
    if (hist && c->n_series > 1) /* room for the legend */
        yhi = clamped_sum(yhi, 0.07 * c->n_series * (0.5 * yhi - 0.5 * ylo) * 2);
    if (!hist) pad_range(&xlo, &xhi, 0);
    if (scatter && c->diagonal) xlo = ylo, xhi = yhi;
    cc_plot_area a = {90, 56, p->width - 40, p->height - 66, xlo, xhi, ylo, yhi, 0};
    int log_ignored = p->style.logy && (hist || (scatter && c->diagonal));
    if (p->style.logy && !log_ignored) {
        double llo = INFINITY, lhi = -INFINITY;
        y_range_log(c->y, c->e, c->n, &llo, &lhi);
        area_y(p, &a, 0, 1, llo, lhi, 0);
    }
    cairo_t *cr = p->cr;
    if (scatter && c->diagonal) {
        cairo_save(cr);
        cairo_rectangle(cr, a.x0, a.y0, a.x1 - a.x0, a.y1 - a.y0);
        cairo_clip(cr);
        cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
        cairo_set_line_width(cr, 1);
        const double dash[] = {6, 4};
        cairo_set_dash(cr, dash, 2, 0);
        cairo_move_to(cr, cc_plot_px(&a, xlo), cc_plot_py(&a, xlo));
        cairo_line_to(cr, cc_plot_px(&a, xhi), cc_plot_py(&a, xhi));
        cairo_stroke(cr);
        cairo_restore(cr);
    }
    double rgb[CHART_MAX_SERIES][3];
    cc_plot_glyph glyph[CHART_MAX_SERIES];
    const char *names[CHART_MAX_SERIES + 1];
    double maxlen = 0;
    for (int s = 0; s < c->n_series; s++) {
        cc_plot_series_colour(s, rgb[s]);
        glyph[s].kind = hist ? CC_GLYPH_SWATCH : scatter ? CC_GLYPH_MARKER : CC_GLYPH_LINE_MARKER;
        glyph[s].shape = s;
        names[s] = c->series[s];
        double len = 7.5 * (double)strlen(c->series[s]);
        if (len > maxlen) maxlen = len;
    }
    size_t m = 0;
    double *x = malloc(3 * c->n * sizeof *x);
    if (!x) return -1;
    double *y = x + c->n, *e = y + c->n;
    for (int s = 0; s < c->n_series; s++) {
        m = 0;
        for (size_t i = 0; i < c->n; i++)
            if (c->s[i] == s) {
                x[m] = c->x[i];
                y[m] = c->y[i];
                e[m] = c->e[i];
                m++;
            }
        if (hist) {
            double w = 0.84 * bin / c->n_series;
            cairo_save(cr);
            cairo_rectangle(cr, a.x0, a.y0, a.x1 - a.x0, a.y1 - a.y0);
            cairo_clip(cr);
            for (size_t i = 0; i < m; i++) {
                if (!isfinite(x[i]) || !isfinite(y[i])) continue;
                double left = clamped_sum(x[i], -0.42 * bin + s * w);
                double px0 = cc_plot_px(&a, left), px1 = cc_plot_px(&a, clamped_sum(left, w));
                if (px1 - px0 < 1) px1 = px0 + 1; /* a bar never narrower than a pixel */
                double py0 = cc_plot_py(&a, y[i]), py1 = cc_plot_py(&a, 0);
                cairo_rectangle(cr, px0, py0, px1 - px0, py1 - py0);
                cairo_set_source_rgb(cr, rgb[s][0], rgb[s][1], rgb[s][2]);
                cairo_fill_preserve(cr);
                cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
                cairo_set_line_width(cr, 0.6);
                cairo_stroke(cr);
            }
            cairo_restore(cr);
        } else {
            draw_series(p, &a, x, y, e, m, rgb[s], scatter ? 0 : 1, s);
        }
    }
    free(x);
    if (hist) hline(p, &a, 0, 0);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cc_plot_axes(p, &a, c->xlabel[0] ? c->xlabel : NULL, c->ylabel[0] ? c->ylabel : NULL,
                 c->title[0] ? c->title : NULL);
    int n_leg = c->n_series;
    if (scatter && c->diagonal) {
        static const double grey[3] = {0.55, 0.55, 0.55};
        names[n_leg] = "measured = theory (dashed)";
        int last = n_leg < CHART_MAX_SERIES ? n_leg : CHART_MAX_SERIES - 1;
        for (int k = 0; k < 3; k++)
            rgb[last][k] = grey[k];
        glyph[last].kind = CC_GLYPH_DASHED;
        if (n_leg < CHART_MAX_SERIES) n_leg++;
        if (maxlen < 200) maxlen = 200;
    }
    if (c->n_series > 1 || (scatter && c->diagonal)) {
        /* the legend goes top left for a rising scatter; otherwise top or
         * bottom right, where fewer points (or bar tops) would hide under it */
        cc_plot_area la = a;
        int bottom = 0;
        if (scatter) {
            la.x1 = a.x0 + maxlen + 50;
        } else {
            double lx = a.x1 - maxlen - 48, h = 22.0 * n_leg + 18;
            long top_hits = 0, bottom_hits = 0;
            for (size_t i = 0; i < c->n; i++) {
                if (!isfinite(c->x[i]) || !isfinite(c->y[i])) continue;
                double px = cc_plot_px(&a, c->x[i]), py = cc_plot_py(&a, c->y[i]);
                if (px < lx || !cc_plot_y_shown(&a, c->y[i])) continue;
                top_hits += py < a.y0 + h;
                bottom_hits += py > a.y1 - h;
            }
            bottom = !hist && bottom_hits < top_hits;
        }
        cc_plot_legend(p, &la, n_leg, names, (const double(*)[3])rgb, glyph, maxlen + 44, bottom);
    }
    if (log_ignored)
        cc_plot_caption(p, 1, "warning: --logy does not apply to %s; the y axis is linear",
                        hist ? "a histogram" : "a scatter with equal axes");
    return 0;
}

int cc_plot_chart_stream(cc_plot *p, FILE *f, const char *name, const char *what, cc_error *err)
{
    if (!cc_plot_is_chart(what))
        return cc_error_set(err, "unknown chart '%s'; expected scatter, errorbar or histogram",
                            what);
    chart *c = calloc(1, sizeof *c);
    if (!c) return cc_error_set(err, "out of memory");
    int rc = chart_read(f, name, c, err);
    if (rc == 0 && chart_draw(p, c, what) != 0) rc = cc_error_set(err, "out of memory");
    free(c);
    return rc;
}

/* Open the chart file for reading into *f: 0; CC_PLOT_BAD_DATA unless it
 * is a regular file (a FIFO or a device would block or never end); -1 when
 * it cannot be opened. Opened without blocking and checked on the
 * descriptor, so it cannot change between the check and the reading. */
static int open_regular(const char *path, FILE **f, cc_error *err)
{
    *f = NULL;
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return cc_error_set(err, "%s: cannot open: %s", path, strerror(errno));
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        close(fd);
        return cc_plot_bad(err, "%s: not a regular file (a folder, FIFO or device)", path);
    }
    *f = fdopen(fd, "r");
    if (!*f) {
        int rc = cc_error_set(err, "%s: cannot open: %s", path, strerror(errno));
        close(fd);
        return rc;
    }
    return 0;
}

int cc_plot_chart(const char *csv, const char *what, const char *path, cc_error *err)
{
    return cc_plot_chart_style(csv, what, path, NULL, err);
}

int cc_plot_chart_style(const char *csv, const char *what, const char *path,
                        const cc_plot_style *style, cc_error *err)
{
    if (!cc_plot_is_chart(what))
        return cc_error_set(err, "unknown chart '%s'; expected scatter, errorbar or histogram",
                            what);
    FILE *f;
    int rc = open_regular(csv, &f, err);
    if (rc != 0) return rc;
    cc_plot p;
    rc = cc_plot_open_style(&p, path, style, err);
    if (rc == 0) rc = cc_plot_end(&p, cc_plot_chart_stream(&p, f, csv, what, err), err);
    fclose(f);
    return rc;
}
