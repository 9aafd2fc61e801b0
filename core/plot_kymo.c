/* The figures of `cellclutch plot` (plot.h): kymographs in position-time,
 * each cell a bar from x - L to x + L in its frame's time row (a spring a
 * bar from one cell's right end to the next one's left end), coloured by a
 * quantity; and the centre of mass against time with its ±1 SD band over
 * samples. Boundary events (wall release, ring closure) are dashed lines. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analyze.h"
#include "plot.h"

#define PAGE_W 960.0
#define PAGE_H 640.0

typedef enum { Q_POLARITY, Q_HALF_LENGTH, Q_TENSION, Q_TRACTION, Q_SPRING, Q_COM } quantity;

static const struct {
    const char *name, *title, *bar_label;
} quantities[] = {
    [Q_POLARITY] = {"polarity", "polarity and cell length", NULL},
    [Q_HALF_LENGTH] = {"half-length", "half-length", "half-length L (\xc2\xb5m)"},
    [Q_TENSION] = {"tension", "midpoint tension", "midpoint tension T (nN)"},
    [Q_TRACTION] = {"traction", "traction on the substrate",
                    "traction \xcf\x84 (nN, + towards +x)"},
    [Q_SPRING] = {"spring-tension", "inter-cellular spring tension", "spring tension t (nN)"},
    [Q_COM] = {"com", "centre-of-mass shift", NULL},
};

static int quantity_of(const char *what)
{
    for (int q = 0; q <= Q_COM; q++)
        if (!strcmp(what, quantities[q].name)) return q;
    return -1;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* The q-quantile of |v| over finite entries (0 when none). */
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
 * tick without wasting much of its range. */
static double nice_ceil(double v)
{
    if (!(v > 0)) return 1;
    double step = cc_plot_tick_step(0, v, 5);
    return ceil(v / step * (1 - 1e-9)) * step;
}

static void event_lines(cc_plot *p, const cc_plot_area *a, const cc_h5r_sample *s, int horizontal)
{
    cairo_t *cr = p->cr;
    for (size_t e = 0; e < s->n_events; e++) {
        int k = s->ev_kind[e];
        if (k != 3 && k != 4) continue;
        double t = s->ev_time[e];
        if (horizontal ? (t < a->ymin || t > a->ymax) : (t < a->xmin || t > a->xmax)) continue;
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

static int kymograph(cc_plot *p, cc_h5r *r, quantity q, long sample, cc_error *err)
{
    const cc_h5r_info *in = cc_h5r_get_info(r);
    cc_h5r_sample s;
    if (cc_h5r_read_sample(r, sample, &s, err) != 0) return -1;
    if (!s.x || !s.half_length || s.n_rows == 0) {
        cc_h5r_sample_free(&s);
        return cc_error_set(err,
                            "sample %ld has no per-cell data to draw (record "
                            "output.observables: [cells, ...])",
                            sample);
    }
    const double *value = q == Q_TENSION ? s.tension : q == Q_TRACTION ? s.traction : NULL;
    if ((q == Q_TENSION || q == Q_TRACTION) && !value) {
        cc_h5r_sample_free(&s);
        return cc_error_set(err, "sample %ld has no %s recorded", sample, quantities[q].name);
    }
    if (q == Q_SPRING && !s.spring_tension) {
        cc_h5r_sample_free(&s);
        return cc_error_set(err,
                            "sample %ld has no spring tensions (record output.observables: "
                            "[springs, ...])",
                            sample);
    }
    double xmin = INFINITY, xmax = -INFINITY;
    for (size_t i = 0; i < s.n_rows; i++) {
        if (s.x[i] - s.half_length[i] < xmin) xmin = s.x[i] - s.half_length[i];
        if (s.x[i] + s.half_length[i] > xmax) xmax = s.x[i] + s.half_length[i];
    }
    double pad = 0.02 * (xmax - xmin > 1 ? xmax - xmin : 1);
    double row_dt = in->dt * (double)in->record_every;
    if (s.n_frames > 1) row_dt = s.time[s.n_frames - 1] - s.time[s.n_frames - 2];
    cc_plot_area a = {90,         56,         PAGE_W - 170, PAGE_H - 66,
                      xmin - pad, xmax + pad, s.time[0],    s.time[s.n_frames - 1] + row_dt};

    /* colour scale */
    cc_cmap map = CC_CMAP_DIVERGING;
    double vmin = 0, vmax = 1;
    if (q == Q_HALF_LENGTH) {
        double L0 = 5, r_contr = 0.2;
        cc_h5r_param(r, "L0", &L0);
        cc_h5r_param(r, "r_contr", &r_contr);
        map = CC_CMAP_SEQUENTIAL;
        vmin = (1 - r_contr) * L0;
        vmax = L0;
        for (size_t i = 0; i < s.n_rows; i++) /* newborn cells may start shorter */
            if (s.half_length[i] < vmin) vmin = s.half_length[i];
    } else if (q == Q_TENSION || q == Q_TRACTION || q == Q_SPRING) {
        const double *v = q == Q_SPRING ? s.spring_tension : value;
        size_t n = q == Q_SPRING ? s.n_spring_rows : s.n_rows;
        vmax = nice_ceil(abs_quantile(v, n, q == Q_TRACTION ? 0.995 : 1.0));
        vmin = -vmax;
    }

    char title[256];
    snprintf(title, sizeof title, "%s \xe2\x80\x94 %s (sample %ld)", in->model_name,
             quantities[q].title, sample);

    cairo_t *cr = p->cr;
    cairo_save(cr);
    cairo_rectangle(cr, a.x0, a.y0, a.x1 - a.x0, a.y1 - a.y0);
    cairo_clip(cr);
    if (p->format == CC_PLOT_PNG) cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
    /* at most about one frame per pixel row */
    size_t stride = (size_t)ceil((double)s.n_frames / (a.y1 - a.y0));
    if (stride < 1) stride = 1;
    double min_w = 1.0; /* a bar never narrower than a pixel */
    for (size_t f = 0; f < s.n_frames; f += stride) {
        size_t g = f + stride < s.n_frames ? f + stride : s.n_frames;
        double t_top = g < s.n_frames ? s.time[g] : s.time[s.n_frames - 1] + row_dt;
        double y_top = cc_plot_py(&a, t_top), y_bot = cc_plot_py(&a, s.time[f]);
        size_t c0 = (size_t)s.cell_offset[f], n = cc_h5r_frame_cells(&s, f);
        if (q == Q_SPRING) {
            size_t s0 = (size_t)s.spring_offset[f];
            size_t ns = (size_t)(s.spring_offset[f + 1] - s.spring_offset[f]);
            for (size_t j = 0; j < ns && j + 1 < n; j++) { /* a closing spring is not drawn */
                double left = s.x[c0 + j] + s.half_length[c0 + j];
                double right = s.x[c0 + j + 1] - s.half_length[c0 + j + 1];
                double xl = cc_plot_px(&a, left), xr = cc_plot_px(&a, right);
                if (xr - xl < min_w) {
                    double mid = 0.5 * (xl + xr);
                    xl = mid - min_w / 2;
                    xr = mid + min_w / 2;
                }
                double rgb[3];
                cc_plot_cmap(map, (s.spring_tension[s0 + j] - vmin) / (vmax - vmin), rgb);
                cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
                cairo_rectangle(cr, xl, y_top, xr - xl, y_bot - y_top);
                cairo_fill(cr);
            }
            continue;
        }
        for (size_t i = 0; i < n; i++) {
            size_t row = c0 + i;
            double rgb[3];
            if (q == Q_POLARITY)
                cc_plot_cmap(CC_CMAP_DIVERGING, s.polarity[row] > 0 ? 0.85 : 0.15, rgb);
            else {
                double v = q == Q_HALF_LENGTH ? s.half_length[row] : value[row];
                cc_plot_cmap(map, (v - vmin) / (vmax - vmin), rgb);
            }
            double xl = cc_plot_px(&a, s.x[row] - s.half_length[row]);
            double xr = cc_plot_px(&a, s.x[row] + s.half_length[row]);
            if (xr - xl < min_w) xr = xl + min_w;
            cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
            cairo_rectangle(cr, xl, y_top, xr - xl, y_bot - y_top);
            cairo_fill(cr);
        }
    }
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_DEFAULT);
    event_lines(p, &a, &s, 1);
    cairo_restore(cr);

    cairo_set_source_rgb(cr, 0, 0, 0);
    cc_plot_axes(p, &a, "position x (\xc2\xb5m)", "time t (min)", title);
    if (q == Q_POLARITY) {
        double red[3], blue[3];
        cc_plot_cmap(CC_CMAP_DIVERGING, 0.85, red);
        cc_plot_cmap(CC_CMAP_DIVERGING, 0.15, blue);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cc_plot_text(p, a.x1 + 20, a.y0 + 4, 13, 0, 0, 0, 1, "polarity");
        cc_plot_swatch(p, a.x1 + 20, a.y0 + 36, red, "+1, front right");
        cc_plot_swatch(p, a.x1 + 20, a.y0 + 60, blue,
                       "\xe2\x88\x92"
                       "1, front left");
        cc_plot_text(p, a.x1 + 20, a.y0 + 92, 11, 0, 0, 0, 0, "bar: x \xe2\x88\x92 L ... x + L");
    } else {
        cairo_set_source_rgb(cr, 0, 0, 0);
        cc_plot_colorbar(p, a.x1 + 22, a.y0, 18, a.y1 - a.y0, map, vmin, vmax,
                         quantities[q].bar_label);
    }
    cc_h5r_sample_free(&s);
    return 0;
}

static int com_plot(cc_plot *p, cc_h5r *r, cc_error *err)
{
    const cc_h5r_info *in = cc_h5r_get_info(r);
    cc_com_result c;
    if (cc_analyze_com(r, &c, err) != 0) return -1;
    double ymin = 0, ymax = 0;
    for (size_t f = 0; f < c.n_frames; f++) {
        double sd = isfinite(c.sd[f]) ? c.sd[f] : 0;
        if (c.mean[f] - sd < ymin) ymin = c.mean[f] - sd;
        if (c.mean[f] + sd > ymax) ymax = c.mean[f] + sd;
    }
    double pad = 0.06 * (ymax - ymin > 1e-9 ? ymax - ymin : 1);
    cc_plot_area a = {90,          56,        PAGE_W - 40,
                      PAGE_H - 66, c.time[0], c.time[c.n_frames - 1],
                      ymin - pad,  ymax + pad};
    if (!(a.xmax > a.xmin)) a.xmax = a.xmin + 1;
    cairo_t *cr = p->cr;
    cairo_save(cr);
    cairo_rectangle(cr, a.x0, a.y0, a.x1 - a.x0, a.y1 - a.y0);
    cairo_clip(cr);
    /* zero line */
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    cairo_set_line_width(cr, 1);
    cairo_move_to(cr, a.x0, floor(cc_plot_py(&a, 0)) + 0.5);
    cairo_line_to(cr, a.x1, floor(cc_plot_py(&a, 0)) + 0.5);
    cairo_stroke(cr);
    int band = c.n_samples > 1;
    if (band) {
        for (size_t f = 0; f < c.n_frames; f++)
            cairo_line_to(cr, cc_plot_px(&a, c.time[f]), cc_plot_py(&a, c.mean[f] + c.sd[f]));
        for (size_t f = c.n_frames; f-- > 0;)
            cairo_line_to(cr, cc_plot_px(&a, c.time[f]), cc_plot_py(&a, c.mean[f] - c.sd[f]));
        cairo_close_path(cr);
        cairo_set_source_rgba(cr, 0.26, 0.58, 0.77, 0.35);
        cairo_fill(cr);
    }
    for (size_t f = 0; f < c.n_frames; f++)
        cairo_line_to(cr, cc_plot_px(&a, c.time[f]), cc_plot_py(&a, c.mean[f]));
    cairo_set_source_rgb(cr, 0.02, 0.19, 0.38);
    cairo_set_line_width(cr, 2);
    cairo_stroke(cr);
    /* the boundary events of sample 0 */
    cc_h5r_sample s;
    if (cc_h5r_read_sample(r, 0, &s, err) == 0) {
        event_lines(p, &a, &s, 0);
        cc_h5r_sample_free(&s);
    }
    cairo_restore(cr);
    char title[256];
    if (band)
        snprintf(title, sizeof title,
                 "%s \xe2\x80\x94 centre-of-mass shift, mean \xc2\xb1 1 SD "
                 "over %ld samples",
                 in->model_name, c.n_samples);
    else
        snprintf(title, sizeof title, "%s \xe2\x80\x94 centre-of-mass shift (1 sample)",
                 in->model_name);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cc_plot_axes(p, &a, "time t (min)", "centre-of-mass shift (\xc2\xb5m)", title);
    cc_com_result_free(&c);
    return 0;
}

int cc_plot_figure(cc_h5r *r, const char *what, long sample, const char *path, cc_error *err)
{
    int q = quantity_of(what);
    if (q < 0)
        return cc_error_set(err,
                            "unknown --what '%s'; expected one of polarity, half-length, "
                            "tension, traction, spring-tension, com",
                            what);
    if (sample < 0 || sample >= cc_h5r_get_info(r)->samples)
        return cc_error_set(err, "--sample %ld: the file holds samples 0 ... %ld", sample,
                            cc_h5r_get_info(r)->samples - 1);
    cc_plot p;
    if (cc_plot_open(&p, path, PAGE_W, PAGE_H, err) != 0) return -1;
    int rc = q == Q_COM ? com_plot(&p, r, err) : kymograph(&p, r, (quantity)q, sample, err);
    return cc_plot_end(&p, rc, err);
}
