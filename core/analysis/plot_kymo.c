/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The figures of `cellclutch plot` (plot.h): kymographs in position-time,
 * each cell a bar from x - L to x + L in its frame's time row (a spring a
 * bar from one cell's right end to the next one's left end), coloured by a
 * quantity, with a colour bar that shows when values lie beyond its range.
 * Boundary events (wall release, ring closure) are dashed lines. The
 * centre of mass and its speed are curves (plot_curves.c). */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analyze.h"
#include "plot.h"

typedef enum {
    Q_POLARITY,
    Q_HALF_LENGTH,
    Q_TENSION,
    Q_TRACTION,
    Q_SPRING,
    Q_SUBSTRATE_U,
    Q_STRAIN_ENERGY,
    Q_COM,
    Q_SPEED
} quantity;

static const struct {
    const char *name, *title, *bar_label;
} quantities[] = {
    [Q_POLARITY] = {"polarity", "polarity and cell length", NULL},
    [Q_HALF_LENGTH] = {"half-length", "half-length", "half-length L (\xc2\xb5m)"},
    [Q_TENSION] = {"tension", "midpoint tension", "midpoint tension T (nN)"},
    [Q_TRACTION] = {"traction", "traction on the substrate",
                    "traction \xcf\x84 (nN, + towards +x)"},
    [Q_SPRING] = {"spring-tension", "inter-cellular spring tension", "spring tension t (nN)"},
    [Q_SUBSTRATE_U] = {"substrate-displacement", "substrate displacement under the cells",
                       "substrate displacement (\xc2\xb5m)"},
    [Q_STRAIN_ENERGY] = {"strain-energy", "the cells' shares of the substrate's elastic energy",
                         "strain energy (nN\xc2\xb7\xc2\xb5m)"},
    [Q_COM] = {"com", "centre-of-mass shift", NULL},
    [Q_SPEED] = {"speed", "centre-of-mass speed", NULL},
};

/* Device pixels per point of the image of a kymograph's bars in SVG and PDF. */
#define KYMO_RASTER 3.0

static int quantity_of(const char *what)
{
    for (int q = 0; q <= Q_SPEED; q++)
        if (!strcmp(what, quantities[q].name)) return q;
    return -1;
}

int cc_plot_is_kymograph(const char *what)
{
    int q = quantity_of(what);
    return q >= 0 && q < Q_COM;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* The q-quantile of |v| over finite entries (0 when none, or no memory). */
static double abs_quantile(const double *v, size_t n, double q)
{
    double *a = malloc((n ? n : 1) * sizeof *a);
    if (!a) return 0;
    size_t m = 0;
    for (size_t i = 0; i < n; i++)
        if (isfinite(v[i])) a[m++] = fabs(v[i]);
    double r = 0;
    if (m) {
        qsort(a, m, sizeof *a, cmp_double);
        r = a[(size_t)floor(q * (double)(m - 1))];
    }
    free(a);
    return r;
}

/* Round v up to a multiple of a nice tick step, so the colour bar ends on a
 * tick without wasting much of its range; v itself when that overflows or
 * there is no such step. */
static double nice_ceil(double v)
{
    if (!(v > 0) || !isfinite(v)) return 1;
    double step = cc_plot_tick_step(0, v, 5);
    if (!(step > 0)) return v;
    double c = ceil(v / step * (1 - 1e-9)) * step;
    return isfinite(c) && c > 0 ? c : v;
}

/* a + b kept finite (the ends of a bar of huge cells) */
static double clamped_sum(double a, double b)
{
    return fmin(fmax(a + b, -DBL_MAX), DBL_MAX);
}

/* ---- checks of the data drawn ------------------------------------------------- */

static int bad(cc_error *err, const char *file, const cc_h5r_sample *s, const char *dataset,
               size_t row, double v, const char *expected)
{
    return cc_plot_bad(err, "%s: sample %ld: %s[%zu] = %g: %s", file, s->index, dataset, row, v,
                       expected);
}

static int all_finite(cc_error *err, const char *file, const cc_h5r_sample *s, const char *dataset,
                      const double *v, size_t n, const char *expected)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(v[i])) return bad(err, file, s, dataset, i, v[i], expected);
    return 0;
}

/* offsets[0 .. n_frames] start at 0, never decrease and end at n_rows */
static int offsets_ok(cc_error *err, const char *file, const cc_h5r_sample *s, const char *dataset,
                      const int64_t *off, size_t n_rows)
{
    if (!off) return cc_plot_bad(err, "%s: sample %ld: no %s", file, s->index, dataset);
    for (size_t f = 0; f <= s->n_frames; f++) {
        int64_t lo = f ? off[f - 1] : 0;
        if (off[f] < lo || (uint64_t)off[f] > n_rows || (f == 0 && off[0] != 0))
            return cc_plot_bad(err,
                               "%s: sample %ld: %s[%zu] = %lld: offsets must start at 0, "
                               "never decrease and stay within the %zu rows",
                               file, s->index, dataset, f, (long long)off[f], n_rows);
    }
    if ((uint64_t)off[s->n_frames] != n_rows)
        return cc_plot_bad(err, "%s: sample %ld: %s ends at %lld but there are %zu rows", file,
                           s->index, dataset, (long long)off[s->n_frames], n_rows);
    return 0;
}

/* The frames and cells every figure of a sample uses: times finite and
 * never decreasing, cell offsets consistent, positions and half-lengths
 * finite. */
int cc_plot_frames_ok(const cc_h5r_sample *s, const char *file, cc_error *err)
{
    if (s->n_frames == 0 || !s->time || !s->x || !s->half_length || s->n_rows == 0)
        return cc_plot_bad(err,
                           "%s: sample %ld has no per-cell data to draw (record "
                           "output.observables: [cells, ...])",
                           file, s->index);
    int rc = all_finite(err, file, s, "frames/time", s->time, s->n_frames, "times must be finite");
    for (size_t f = 1; rc == 0 && f < s->n_frames; f++)
        if (s->time[f] < s->time[f - 1])
            rc = bad(err, file, s, "frames/time", f, s->time[f],
                     "times must not decrease from frame to frame");
    if (rc == 0) rc = offsets_ok(err, file, s, "frames/cell_offset", s->cell_offset, s->n_rows);
    if (rc == 0)
        rc = all_finite(err, file, s, "cells/x", s->x, s->n_rows, "positions must be finite");
    if (rc == 0)
        rc = all_finite(err, file, s, "cells/half_length", s->half_length, s->n_rows,
                        "half-lengths must be finite");
    return rc;
}

/* The boundary events drawn (wall release, ring closure) at finite times. */
static int events_ok(const cc_h5r_sample *s, const char *file, cc_error *err)
{
    if (s->n_events == 0) return 0;
    if (!s->ev_kind || !s->ev_time)
        return cc_plot_bad(err, "%s: sample %ld: events without kinds or times", file, s->index);
    for (size_t e = 0; e < s->n_events; e++)
        if ((s->ev_kind[e] == 3 || s->ev_kind[e] == 4) && !isfinite(s->ev_time[e]))
            return bad(err, file, s, "events/time", e, s->ev_time[e], "event times must be finite");
    return 0;
}

/* Whether the sample holds the substrate's displacement on its grid (an
 * elastic substrate's, record.h; a file written before it lacks it). */
static int has_field(const cc_h5r_sample *s)
{
    return s->grid_offset && s->grid_x && s->grid_u && s->n_grid_rows > 0;
}

/* What kymograph q needs beyond the frames: the quantity recorded and finite. */
static int quantity_ok(const cc_h5r_sample *s, quantity q, const char *file, cc_error *err)
{
    if (q == Q_POLARITY && !s->polarity)
        return cc_plot_bad(err, "%s: sample %ld has no polarity recorded", file, s->index);
    if (q == Q_TENSION || q == Q_TRACTION) {
        const double *v = q == Q_TENSION ? s->tension : s->traction;
        const char *name = q == Q_TENSION ? "cells/tension" : "cells/traction";
        if (!v)
            return cc_plot_bad(err, "%s: sample %ld has no %s recorded", file, s->index,
                               quantities[q].name);
        return all_finite(err, file, s, name, v, s->n_rows, "forces must be finite");
    }
    if (q == Q_SUBSTRATE_U && has_field(s)) {
        int rc = offsets_ok(err, file, s, "frames/grid_offset", s->grid_offset, s->n_grid_rows);
        if (rc == 0)
            rc = all_finite(err, file, s, "grid/x", s->grid_x, s->n_grid_rows,
                            "positions must be finite");
        if (rc == 0)
            rc = all_finite(err, file, s, "grid/u", s->grid_u, s->n_grid_rows,
                            "displacements must be finite");
        return rc;
    }
    if (q == Q_SUBSTRATE_U || q == Q_STRAIN_ENERGY) {
        const double *v = q == Q_SUBSTRATE_U ? s->substrate_u : s->strain_energy;
        const char *name = q == Q_SUBSTRATE_U ? "cells/substrate_u" : "cells/strain_energy";
        if (!v)
            return cc_plot_bad(err,
                               "%s: sample %ld has no %s (the file was written before the "
                               "elastic substrate was recorded)",
                               file, s->index, name);
        return all_finite(err, file, s, name, v, s->n_rows,
                          q == Q_SUBSTRATE_U ? "displacements must be finite"
                                             : "energies must be finite");
    }
    if (q == Q_SPRING) {
        if (!s->spring_tension && s->n_spring_rows > 0)
            return cc_plot_bad(err, "%s: sample %ld: no springs/tension", file, s->index);
        if (!s->spring_offset || (!s->spring_tension && s->n_frames > 0))
            return cc_plot_bad(err,
                               "%s: sample %ld has no spring tensions (record "
                               "output.observables: [springs, ...])",
                               file, s->index);
        int rc =
            offsets_ok(err, file, s, "frames/spring_offset", s->spring_offset, s->n_spring_rows);
        if (rc == 0)
            rc = all_finite(err, file, s, "springs/tension", s->spring_tension, s->n_spring_rows,
                            "forces must be finite");
        return rc;
    }
    return 0;
}

/* ---- drawing ------------------------------------------------------------------ */

void cc_plot_event_lines(cc_plot *p, const cc_plot_area *a, const cc_h5r_sample *s, int horizontal)
{
    cairo_t *cr = p->cr;
    if (!s->ev_kind || !s->ev_time) return;
    for (size_t e = 0; e < s->n_events; e++) {
        int k = s->ev_kind[e];
        if (k != 3 && k != 4) continue;
        double t = s->ev_time[e];
        if (horizontal ? !(t >= a->ymin && t <= a->ymax) : !(t >= a->xmin && t <= a->xmax))
            continue;
        cairo_save(cr);
        cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
        cairo_set_line_width(cr, 1.5);
        double dash[] = {6, 4};
        cairo_set_dash(cr, dash, 2, 0);
        if (horizontal) {
            double y = cc_plot_py(a, t);
            cairo_move_to(cr, a->x0, y);
            cairo_line_to(cr, a->x1, y);
        } else {
            double x = cc_plot_px(a, t);
            cairo_move_to(cr, x, a->y0);
            cairo_line_to(cr, x, a->y1);
        }
        cairo_stroke(cr);
        cairo_restore(cr);
        char label[64];
        snprintf(label, sizeof label, "%s, t = %g min", k == 3 ? "walls released" : "ring closes",
                 t);
        if (horizontal) {
            /* a white box behind the label keeps it readable over the bars */
            double y = cc_plot_py(a, t);
            cairo_save(cr);
            cairo_set_font_size(cr, 12);
            cairo_text_extents_t te;
            cairo_text_extents(cr, label, &te);
            cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
            cairo_rectangle(cr, a->x1 - te.x_advance - 10, y - 19, te.x_advance + 8, 16);
            cairo_fill(cr);
            cairo_restore(cr);
            cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
            cc_plot_text(p, a->x1 - 6, y - 5, 12, 1, 1, 0, 0, label);
        } else {
            cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
            cc_plot_text(p, cc_plot_px(a, t) + 4, a->y0 + 6, 12, 0, 0, 0, 0, label);
        }
    }
}

/* The time between rows: the last frames' gap, else the recorded interval,
 * else the mean gap, else 1 min. */
static double row_interval(const cc_h5r_sample *s, const cc_plot_kymo_info *info)
{
    size_t n = s->n_frames;
    if (n > 1) {
        double gap = s->time[n - 1] - s->time[n - 2];
        if (gap > 0 && isfinite(gap)) return gap;
    }
    if (info->row_dt > 0 && isfinite(info->row_dt)) return info->row_dt;
    if (n > 1) {
        double mean = (0.5 * s->time[n - 1] - 0.5 * s->time[0]) / (double)(n - 1) * 2;
        if (mean > 0 && isfinite(mean)) return mean;
    }
    return 1;
}

/* The values of v[0 .. n-1] below lo and above hi, by more than rounding
 * (a billionth of the range: a half-length of L0 + 1e-14 is L0). */
static void count_beyond(const double *v, size_t n, double lo, double hi, size_t *below,
                         size_t *above)
{
    double tol = 1e-9 * (0.5 * hi - 0.5 * lo);
    for (size_t i = 0; i < n; i++) {
        *below += v[i] < lo - tol;
        *above += v[i] > hi + tol;
    }
}

/* The colour scale of quantity q: map and range, and how many values lie
 * below and above it (drawn in the end colours). */
static void colour_scale(const cc_h5r_sample *s, quantity q, const cc_plot_kymo_info *info,
                         cc_cmap *map, double *vmin, double *vmax, size_t *below, size_t *above)
{
    *below = *above = 0;
    *map = CC_CMAP_DIVERGING;
    *vmin = 0;
    *vmax = 1;
    if (q == Q_HALF_LENGTH) {
        *map = CC_CMAP_SEQUENTIAL;
        double lo = (1 - info->r_contr) * info->L0, hi = info->L0;
        if (!isfinite(lo) || !isfinite(hi) || !(hi > lo)) /* no usable L0, r_contr: the data's */
            lo = INFINITY, hi = -INFINITY;
        for (size_t i = 0; i < s->n_rows; i++) { /* newborn cells may start shorter */
            lo = fmin(lo, s->half_length[i]);
            if (!isfinite(info->L0)) hi = fmax(hi, s->half_length[i]);
        }
        *vmin = lo;
        *vmax = hi;
    } else if (q == Q_STRAIN_ENERGY) { /* from 0 (or a negative share) to the largest */
        *map = CC_CMAP_SEQUENTIAL;
        double lo = 0, hi = 0;
        for (size_t i = 0; i < s->n_rows; i++) {
            lo = fmin(lo, s->strain_energy[i]);
            hi = fmax(hi, s->strain_energy[i]);
        }
        *vmin = lo;
        *vmax = nice_ceil(hi);
    } else if (q == Q_TENSION || q == Q_TRACTION || q == Q_SPRING || q == Q_SUBSTRATE_U) {
        int field = q == Q_SUBSTRATE_U && has_field(s);
        const double *v = q == Q_SPRING        ? s->spring_tension
                          : q == Q_TENSION     ? s->tension
                          : field              ? s->grid_u
                          : q == Q_SUBSTRATE_U ? s->substrate_u
                                               : s->traction;
        size_t n = q == Q_SPRING ? s->n_spring_rows : field ? s->n_grid_rows : s->n_rows;
        *vmax = nice_ceil(abs_quantile(v, n, q == Q_TRACTION ? 0.995 : 1.0));
        *vmin = -*vmax;
        cc_plot_range(vmin, vmax, 0, 0);
        count_beyond(v, n, *vmin, *vmax, below, above);
        return;
    }
    cc_plot_range(vmin, vmax, 0, 0);
    if (q == Q_HALF_LENGTH) count_beyond(s->half_length, s->n_rows, *vmin, *vmax, below, above);
}

/* a bar from page x xl to xr between rows y_top and y_bot, at least min_w wide */
static void bar(cairo_t *cr, double xl, double xr, double y_top, double y_bot, double min_w,
                const double rgb[3])
{
    if (xr - xl < min_w) {
        double mid = 0.5 * (xl + xr);
        xl = mid - min_w / 2;
        xr = mid + min_w / 2;
    }
    cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    cairo_rectangle(cr, xl, y_top, xr - xl, y_bot - y_top);
    cairo_fill(cr);
}

/* the springs of frame f: each a bar over its gap between neighbours */
static void spring_row(cairo_t *cr, const cc_plot_area *a, const cc_h5r_sample *s, size_t f,
                       double y_top, double y_bot, cc_cmap map, double vmin, double vmax)
{
    size_t c0 = (size_t)s->cell_offset[f], n = cc_h5r_frame_cells(s, f);
    size_t s0 = (size_t)s->spring_offset[f];
    size_t ns = (size_t)(s->spring_offset[f + 1] - s->spring_offset[f]);
    for (size_t j = 0; j < ns && j + 1 < n; j++) { /* a closing spring is not drawn */
        double left = clamped_sum(s->x[c0 + j], s->half_length[c0 + j]);
        double right = clamped_sum(s->x[c0 + j + 1], -s->half_length[c0 + j + 1]);
        double rgb[3];
        cc_plot_cmap(map, cc_plot_fraction(s->spring_tension[s0 + j], vmin, vmax), rgb);
        bar(cr, cc_plot_px(a, left), cc_plot_px(a, right), y_top, y_bot, 1.0, rgb);
    }
}

/* the substrate's displacement on the grid of frame f: each point a bar
 * halfway to its neighbours (its spacing at the ends), its edges on whole
 * pixels, so that neighbours meet with no antialiased seam between them */
static void field_row(cairo_t *cr, const cc_plot_area *a, const cc_h5r_sample *s, size_t f,
                      double y_top, double y_bot, double vmin, double vmax)
{
    size_t g0 = (size_t)s->grid_offset[f], n = cc_h5r_frame_rows(s->grid_offset, f);
    const double *x = s->grid_x + g0, *u = s->grid_u + g0;
    for (size_t i = 0; i < n; i++) {
        double left = i ? 0.5 * x[i - 1] + 0.5 * x[i] : n > 1 ? 1.5 * x[0] - 0.5 * x[1] : x[0];
        double right = i + 1 < n ? 0.5 * x[i] + 0.5 * x[i + 1]
                       : n > 1   ? 1.5 * x[n - 1] - 0.5 * x[n - 2]
                                 : x[0];
        double rgb[3];
        cc_plot_cmap(CC_CMAP_DIVERGING, cc_plot_fraction(u[i], vmin, vmax), rgb);
        bar(cr, round(cc_plot_px(a, left)), round(cc_plot_px(a, right)), y_top, y_bot, 1.0, rgb);
    }
}

/* the cells of frame f, coloured by quantity q */
static void cell_row(cairo_t *cr, const cc_plot_area *a, const cc_h5r_sample *s, size_t f,
                     double y_top, double y_bot, quantity q, cc_cmap map, double vmin, double vmax)
{
    size_t c0 = (size_t)s->cell_offset[f], n = cc_h5r_frame_cells(s, f);
    for (size_t i = 0; i < n; i++) {
        size_t row = c0 + i;
        double rgb[3];
        if (q == Q_POLARITY)
            cc_plot_cmap(CC_CMAP_DIVERGING, s->polarity[row] > 0 ? 0.85 : 0.15, rgb);
        else {
            double v = q == Q_HALF_LENGTH     ? s->half_length[row]
                       : q == Q_TENSION       ? s->tension[row]
                       : q == Q_SUBSTRATE_U   ? s->substrate_u[row]
                       : q == Q_STRAIN_ENERGY ? s->strain_energy[row]
                                              : s->traction[row];
            cc_plot_cmap(map, cc_plot_fraction(v, vmin, vmax), rgb);
        }
        double xl = cc_plot_px(a, clamped_sum(s->x[row], -s->half_length[row]));
        double xr = cc_plot_px(a, clamped_sum(s->x[row], s->half_length[row]));
        if (xr < xl) { /* a negative half-length: the bar still spans its cell */
            double t = xl;
            xl = xr;
            xr = t;
        }
        if (xr - xl < 1.0) xr = xl + 1.0;
        cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
        cairo_rectangle(cr, xl, y_top, xr - xl, y_bot - y_top);
        cairo_fill(cr);
    }
}

/* v in 4 significant digits, with a proper minus sign */
static void value_text(char *buf, size_t size, double v)
{
    snprintf(buf, size, "%s%.4g", v < 0 ? "\xe2\x88\x92" : "", fabs(v));
}

static void kymograph_legend(cc_plot *p, const cc_plot_area *a, quantity q, cc_cmap map,
                             double vmin, double vmax, size_t below, size_t above, size_t n)
{
    cairo_t *cr = p->cr;
    cairo_set_source_rgb(cr, 0, 0, 0);
    if (q != Q_POLARITY) {
        /* room for the extend triangles at the ends */
        cc_plot_colorbar_extend(p, a->x1 + 22, a->y0 + 20, 18, a->y1 - a->y0 - 40, map, vmin, vmax,
                                quantities[q].bar_label, below > 0, above > 0);
        char lo[64], hi[64];
        value_text(lo, sizeof lo, vmin);
        value_text(hi, sizeof hi, vmax);
        if (below + above > 0)
            cc_plot_caption(p, 0,
                            "colour range %s ... %s%s; %zu of %zu values (%.2g %%) beyond it, "
                            "drawn in the end colours (arrows)",
                            lo, hi, q == Q_TRACTION ? " (99.5th percentile of |\xcf\x84|)" : "",
                            below + above, n, 100.0 * (double)(below + above) / (double)n);
        else
            cc_plot_caption(p, 0, "colour range %s ... %s: every value within it", lo, hi);
        return;
    }
    double red[3], blue[3];
    cc_plot_cmap(CC_CMAP_DIVERGING, 0.85, red);
    cc_plot_cmap(CC_CMAP_DIVERGING, 0.15, blue);
    cc_plot_text(p, a->x1 + 20, a->y0 + 4, 13, 0, 0, 0, 1, "polarity");
    cc_plot_swatch(p, a->x1 + 20, a->y0 + 36, red, "+1, front right");
    cc_plot_swatch(p, a->x1 + 20, a->y0 + 60, blue,
                   "\xe2\x88\x92"
                   "1, front left");
    cc_plot_text(p, a->x1 + 20, a->y0 + 92, 11, 0, 0, 0, 0, "bar: x \xe2\x88\x92 L ... x + L");
}

int cc_plot_kymograph(cc_plot *p, const cc_h5r_sample *s, const char *what,
                      const cc_plot_kymo_info *info, cc_error *err)
{
    int qi = quantity_of(what);
    if (qi < 0 || qi >= Q_COM) return cc_error_set(err, "unknown kymograph '%s'", what);
    quantity q = (quantity)qi;
    const char *file = info->file ? info->file : "(data)";
    int rc = cc_plot_frames_ok(s, file, err);
    if (rc == 0) rc = quantity_ok(s, q, file, err);
    if (rc == 0) rc = events_ok(s, file, err);
    if (rc != 0) return rc;

    int field = q == Q_SUBSTRATE_U && has_field(s);
    double xmin = INFINITY, xmax = -INFINITY;
    for (size_t i = 0; i < s->n_rows; i++) {
        xmin = fmin(xmin, clamped_sum(s->x[i], -fabs(s->half_length[i])));
        xmax = fmax(xmax, clamped_sum(s->x[i], fabs(s->half_length[i])));
    }
    for (size_t i = 0; field && i < s->n_grid_rows; i++) {
        xmin = fmin(xmin, s->grid_x[i]);
        xmax = fmax(xmax, s->grid_x[i]);
    }
    cc_plot_range(&xmin, &xmax, 0.02, 0);
    double row_dt = row_interval(s, info);
    double tmin = s->time[0], tmax = clamped_sum(s->time[s->n_frames - 1], row_dt);
    cc_plot_range(&tmin, &tmax, 0, 0);
    cc_plot_area a = {90, 56, p->width - 170, p->height - 66, xmin, xmax, tmin, tmax, 0};
    cc_cmap map;
    double vmin, vmax;
    size_t below, above;
    colour_scale(s, q, info, &map, &vmin, &vmax, &below, &above);

    char title[256];
    snprintf(title, sizeof title, "%s \xe2\x80\x94 %s (sample %ld)",
             info->model_name ? info->model_name : "",
             field ? "substrate displacement u(x, t)" : quantities[q].title, s->index);

    cairo_t *cr = p->cr;
    cairo_save(cr);
    cairo_rectangle(cr, a.x0, a.y0, a.x1 - a.x0, a.y1 - a.y0);
    cairo_clip(cr);
    /* SVG and PDF get the bars as one embedded image, at KYMO_RASTER device
     * pixels per point: thousands of rectangles would make a file of
     * megabytes that editors open slowly */
    cairo_t *bars = cr;
    cairo_surface_t *raster = NULL;
    double ppu = KYMO_RASTER * p->unit; /* raster pixels per layout unit */
    int rw = (int)ceil((a.x1 - a.x0) * ppu), rh = (int)ceil((a.y1 - a.y0) * ppu);
    if (p->format != CC_PLOT_PNG && rw > 0 && rh > 0 && rw <= 8192 && rh <= 8192) {
        raster = cairo_image_surface_create(CAIRO_FORMAT_RGB24, rw, rh);
        bars = cairo_create(raster);
        cairo_set_source_rgb(bars, 1, 1, 1);
        cairo_paint(bars);
        cairo_scale(bars, ppu, ppu);
        cairo_translate(bars, -a.x0, -a.y0);
    }
    cairo_set_antialias(bars, CAIRO_ANTIALIAS_NONE);
    /* at most about one frame per pixel row */
    size_t stride = (size_t)ceil((double)s->n_frames / (a.y1 - a.y0));
    if (stride < 1) stride = 1;
    for (size_t f = 0; f < s->n_frames; f += stride) {
        size_t g = f + stride < s->n_frames ? f + stride : s->n_frames;
        double t_top = g < s->n_frames ? s->time[g] : tmax;
        double y_top = cc_plot_py(&a, t_top), y_bot = cc_plot_py(&a, s->time[f]);
        if (q == Q_SPRING)
            spring_row(bars, &a, s, f, y_top, y_bot, map, vmin, vmax);
        else if (field)
            field_row(bars, &a, s, f, y_top, y_bot, vmin, vmax);
        else
            cell_row(bars, &a, s, f, y_top, y_bot, q, map, vmin, vmax);
    }
    if (raster) {
        cairo_status_t st = cairo_status(bars);
        cairo_destroy(bars);
        cairo_surface_flush(raster);
        cairo_save(cr);
        cairo_translate(cr, a.x0, a.y0);
        cairo_scale(cr, 1 / ppu, 1 / ppu);
        cairo_set_source_surface(cr, raster, 0, 0);
        cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
        if (st == CAIRO_STATUS_SUCCESS) cairo_paint(cr);
        cairo_restore(cr);
        cairo_surface_destroy(raster);
        if (st != CAIRO_STATUS_SUCCESS) {
            cairo_restore(cr);
            return cc_error_set(err, "cannot draw the kymograph: %s", cairo_status_to_string(st));
        }
    }
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_DEFAULT);
    cc_plot_event_lines(p, &a, s, 1);
    cairo_restore(cr);

    cairo_set_source_rgb(cr, 0, 0, 0);
    cc_plot_axes(p, &a, "position x (\xc2\xb5m)", "time t (min)", title);
    kymograph_legend(p, &a, q, map, vmin, vmax, below, above,
                     q == Q_SPRING ? s->n_spring_rows
                     : field       ? s->n_grid_rows
                                   : s->n_rows);

    if ((q == Q_SUBSTRATE_U || q == Q_STRAIN_ENERGY) && cc_plot_sample_rigid(s))
        cc_plot_caption(p, 1, "warning: %s", CC_PLOT_RIGID_NOTE);
    return 0;
}

static int kymograph_figure(const cc_plot_source *src, const char *what, long sample,
                            const char *path, const cc_plot_style *style, cc_error *err)
{
    cc_h5r *r = src->r;
    const cc_h5r_info *in = cc_h5r_get_info(r);
    cc_plot_kymo_info info = {src->file, cc_plot_source_name(src),
                              in->dt * (double)in->record_every, NAN, NAN};
    if (cc_h5r_param(r, "L0", &info.L0) != 0) info.L0 = NAN;
    if (cc_h5r_param(r, "r_contr", &info.r_contr) != 0) info.r_contr = NAN;
    cc_h5r_sample s;
    if (cc_h5r_read_sample(r, sample, &s, err) != 0) return cc_plot_refused(src->file, err);
    cc_plot p;
    int rc = cc_plot_open_style(&p, path, style, err);
    if (rc == 0) rc = cc_plot_end(&p, cc_plot_kymograph(&p, &s, what, &info, err), err);
    cc_h5r_sample_free(&s);
    return rc;
}

const char *cc_plot_source_name(const cc_plot_source *src)
{
    return src->name ? src->name : cc_h5r_get_info(src->r)->model_name;
}

int cc_plot_figure_style(const cc_plot_source *src, const char *what, long sample, const char *path,
                         const cc_plot_style *style, cc_error *err)
{
    int q = quantity_of(what);
    if (q < 0)
        return cc_error_set(err,
                            "unknown --what '%s'; expected one of polarity, half-length, "
                            "tension, traction, spring-tension, substrate-displacement, "
                            "strain-energy, com, speed",
                            what);
    if (sample < 0 || sample >= cc_h5r_get_info(src->r)->samples)
        return cc_error_set(err, "--sample %ld: the file holds samples 0 ... %ld", sample,
                            cc_h5r_get_info(src->r)->samples - 1);
    cc_plot_source s = *src;
    if (!s.file) s.file = "(file)";
    return q == Q_COM || q == Q_SPEED ? cc_plot_curves(&s, 1, NULL, what, path, style, err)
                                      : kymograph_figure(&s, what, sample, path, style, err);
}

int cc_plot_figure(cc_h5r *r, const char *file, const char *what, long sample, const char *path,
                   cc_error *err)
{
    cc_plot_source s = {r, file, NULL, NULL};
    return cc_plot_figure_style(&s, what, sample, path, NULL, err);
}

int cc_plot_is_curve(const char *what)
{
    int q = quantity_of(what);
    return q == Q_COM || q == Q_SPEED;
}

int cc_plot_is_substrate(const char *what)
{
    int q = quantity_of(what);
    return q == Q_SUBSTRATE_U || q == Q_STRAIN_ENERGY;
}

int cc_plot_sample_rigid(const cc_h5r_sample *s)
{
    if (!s->substrate_u || !s->strain_energy) return 0;
    for (size_t i = 0; i < s->n_rows; i++)
        if (s->substrate_u[i] != 0 || s->strain_energy[i] != 0) return 0;
    return 1;
}

int cc_plot_substrate_rigid(const cc_plot_source *src, long sample, cc_error *err)
{
    cc_h5r_sample s;
    if (cc_h5r_read_sample(src->r, sample, &s, err) != 0) return -1;
    int rigid = cc_plot_sample_rigid(&s);
    cc_h5r_sample_free(&s);
    return rigid;
}
