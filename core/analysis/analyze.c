/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The paper's observables from an output file (analyze.h, models/MODEL.md §10).
 * Each analysis reads one sample at a time, so memory stays that of one
 * sample whatever the number of samples. */
#include "analyze.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_rstat.h>
#include <gsl/gsl_statistics_double.h>

#include "cellclutch/host.h"
#include "cellclutch/kinds.h"
#include "model_schema.h"
#include "plugin_registry.h"
#include "recorded_warnings.h"

cc_stat cc_stat_of(const double *v, size_t n)
{
    cc_stat s = {0, NAN, NAN, NAN};
    double *finite = malloc((n ? n : 1) * sizeof *finite);
    if (!finite) return s;
    for (size_t i = 0; i < n; i++)
        if (isfinite(v[i])) finite[s.n++] = v[i];
    if (s.n > 0) s.mean = gsl_stats_mean(finite, 1, (size_t)s.n);
    if (s.n > 1) {
        s.sd = gsl_stats_sd_m(finite, 1, (size_t)s.n, s.mean);
        s.se = s.sd / sqrt((double)s.n);
    }
    free(finite);
    return s;
}

static double *nan_array(size_t n)
{
    if (n > SIZE_MAX / sizeof(double)) return NULL;
    double *a = malloc((n ? n : 1) * sizeof *a);
    if (a)
        for (size_t i = 0; i < n; i++)
            a[i] = NAN;
    return a;
}

/* A rows x cols table of NaN; NULL when it cannot be had (the product
 * overflows or memory runs out). */
static double *nan_table(size_t rows, size_t cols)
{
    if (cols && rows > SIZE_MAX / cols) return NULL;
    return nan_array(rows * cols);
}

static int need_cells(const cc_h5r_sample *s, cc_error *err)
{
    if (!s->x || !s->polarity || s->n_rows == 0)
        return cc_error_set(err,
                            "sample %ld has no per-cell data (record output.observables: "
                            "[cells, ...])",
                            s->index);
    return 0;
}

static double frame_com(const cc_h5r_sample *s, size_t f)
{
    size_t a = (size_t)s->cell_offset[f], n = cc_h5r_frame_cells(s, f);
    return n ? gsl_stats_mean(s->x + a, 1, n) : NAN;
}

/* ---- speed -------------------------------------------------------------------- */

int cc_analyze_speed(cc_h5r *r, double transient, cc_speed_result *out, cc_error *err)
{
    memset(out, 0, sizeof *out);
    const cc_h5r_info *in = cc_h5r_get_info(r);
    out->transient = transient;
    out->n_samples = in->samples;
    out->v1 = nan_array((size_t)in->samples);
    out->t_cycle = nan_array((size_t)in->samples);
    if (!out->v1 || !out->t_cycle) {
        cc_speed_result_free(out);
        return cc_error_set(err, "out of memory");
    }
    for (long k = 0; k < in->samples; k++) {
        cc_h5r_sample s;
        if (cc_h5r_read_sample(r, k, &s, err) != 0 || need_cells(&s, err) != 0) {
            cc_h5r_sample_free(&s);
            cc_speed_result_free(out);
            return -1;
        }
        size_t f0 = 0, f1 = s.n_frames - 1;
        while (f0 < f1 && s.time[f0] < transient - 1e-9)
            f0++;
        if (f1 > f0 && s.time[f1] > s.time[f0])
            out->v1[k] = fabs(frame_com(&s, f1) - frame_com(&s, f0)) / (s.time[f1] - s.time[f0]);
        /* protrusion intervals per cell id */
        int64_t max_id = -1;
        for (size_t e = 0; e < s.n_events; e++)
            if (s.ev_kind[e] == 0 && s.ev_cell[e] > max_id) max_id = s.ev_cell[e];
        if (max_id >= 0) {
            double *last = nan_array((size_t)max_id + 1);
            double sum = 0;
            long count = 0;
            for (size_t e = 0; last && e < s.n_events; e++) {
                if (s.ev_kind[e] != 0 || s.ev_cell[e] < 0) continue;
                double *l = &last[s.ev_cell[e]];
                if (isfinite(*l) && *l >= transient - 1e-9) {
                    sum += s.ev_time[e] - *l;
                    count++;
                }
                *l = s.ev_time[e];
            }
            free(last);
            if (count > 0) out->t_cycle[k] = sum / (double)count;
        }
        cc_h5r_sample_free(&s);
    }
    out->v1_stat = cc_stat_of(out->v1, (size_t)in->samples);
    out->t_cycle_stat = cc_stat_of(out->t_cycle, (size_t)in->samples);
    return 0;
}

void cc_speed_result_free(cc_speed_result *res)
{
    free(res->v1);
    free(res->t_cycle);
    memset(res, 0, sizeof *res);
}

/* ---- com ---------------------------------------------------------------------- */

static double frame_width(const cc_h5r_sample *s, size_t f)
{
    size_t a = (size_t)s->cell_offset[f], n = cc_h5r_frame_cells(s, f);
    if (!n) return NAN;
    double L0 = s->half_length ? s->half_length[a] : 0;
    double L1 = s->half_length ? s->half_length[a + n - 1] : 0;
    return (s->x[a + n - 1] + L1) - (s->x[a] - L0);
}

/* Running statistics per frame (gsl_rstat): the centre-of-mass shift, the
 * width and the cell count, 3 workspaces a frame; NULL when out of memory. */
static gsl_rstat_workspace **rstats_new(size_t n)
{
    gsl_rstat_workspace **w = n <= SIZE_MAX / 3 / sizeof *w ? calloc(3 * n + 1, sizeof *w) : NULL;
    for (size_t i = 0; w && i < 3 * n; i++)
        if (!(w[i] = gsl_rstat_alloc())) {
            for (size_t j = 0; j < i; j++)
                gsl_rstat_free(w[j]);
            free(w);
            return NULL;
        }
    return w;
}

static void rstats_free(gsl_rstat_workspace **w, size_t n)
{
    for (size_t i = 0; w && i < 3 * n; i++)
        gsl_rstat_free(w[i]);
    free(w);
}

int cc_analyze_com(cc_h5r *r, cc_com_result *out, cc_error *err)
{
    memset(out, 0, sizeof *out);
    const cc_h5r_info *in = cc_h5r_get_info(r);
    gsl_rstat_workspace **acc = NULL; /* per frame: com shift, width, cells */
    size_t n_acc = 0;
    out->n_samples = in->samples;
    for (long k = 0; k < in->samples; k++) {
        cc_h5r_sample s;
        if (cc_h5r_read_sample(r, k, &s, err) != 0 || need_cells(&s, err) != 0) {
            cc_h5r_sample_free(&s);
            rstats_free(acc, n_acc);
            cc_com_result_free(out);
            return -1;
        }
        if (k == 0) {
            out->n_frames = n_acc = s.n_frames;
            out->time = malloc(s.n_frames * sizeof *out->time);
            acc = rstats_new(n_acc);
            if (!out->time || !acc) {
                cc_h5r_sample_free(&s);
                rstats_free(acc, acc ? n_acc : 0);
                cc_com_result_free(out);
                return cc_error_set(err, "out of memory");
            }
            memcpy(out->time, s.time, s.n_frames * sizeof *out->time);
        }
        if (s.n_frames < out->n_frames) out->n_frames = s.n_frames;
        double c0 = frame_com(&s, 0);
        for (size_t f = 0; f < out->n_frames; f++) {
            gsl_rstat_add(frame_com(&s, f) - c0, acc[3 * f]);
            gsl_rstat_add(frame_width(&s, f), acc[3 * f + 1]);
            gsl_rstat_add((double)cc_h5r_frame_cells(&s, f), acc[3 * f + 2]);
        }
        cc_h5r_sample_free(&s);
    }
    size_t nf = out->n_frames;
    out->mean = malloc((nf ? nf : 1) * sizeof *out->mean);
    out->sd = malloc((nf ? nf : 1) * sizeof *out->sd);
    out->width = malloc((nf ? nf : 1) * sizeof *out->width);
    out->width_sd = malloc((nf ? nf : 1) * sizeof *out->width_sd);
    out->cells = malloc((nf ? nf : 1) * sizeof *out->cells);
    if (!out->mean || !out->sd || !out->width || !out->width_sd || !out->cells) {
        rstats_free(acc, n_acc);
        cc_com_result_free(out);
        return cc_error_set(err, "out of memory");
    }
    for (size_t f = 0; f < nf; f++) {
        int several = gsl_rstat_n(acc[3 * f]) > 1;
        out->mean[f] = gsl_rstat_mean(acc[3 * f]);
        out->width[f] = gsl_rstat_mean(acc[3 * f + 1]);
        out->cells[f] = gsl_rstat_mean(acc[3 * f + 2]);
        out->sd[f] = several ? gsl_rstat_sd(acc[3 * f]) : NAN;
        out->width_sd[f] = several ? gsl_rstat_sd(acc[3 * f + 1]) : NAN;
    }
    rstats_free(acc, n_acc);
    return 0;
}

void cc_com_result_free(cc_com_result *res)
{
    free(res->time);
    free(res->mean);
    free(res->sd);
    free(res->width);
    free(res->width_sd);
    free(res->cells);
    memset(res, 0, sizeof *res);
}

/* ---- traction profile --------------------------------------------------------- */

/* The recorded run's speed-load law, made as a run makes it: the plugin the
 * file names, looked up as a run looks it up, its config and the model's
 * parameters from the values the file records (the schemas' defaults for
 * any it does not). */
typedef struct recorded_law {
    cc_plugin_registry *reg;
    const cc_plugin_descriptor *d;
    void *config, *instance;
    int created;
    cc_params params;
} recorded_law;

static void law_log(void *context, int level, const char *message)
{
    (void)context, (void)level, (void)message;
}

static void set_param(const cc_param_spec *p, void *config, const cc_h5r *r)
{
    double v;
    if (cc_h5r_mechanism_param(r, "speed_load", p->name, &v) != 0)
        v = p->flags & CC_PARAM_OPTIONAL ? NAN : p->default_value;
    cc_param_store(p, config, v);
}

/* 0 with law made, or -1 (the plugin is not found or refuses). */
static int law_open(const cc_h5r *r, recorded_law *law)
{
    memset(law, 0, sizeof *law);
    cc_recorded_params(r, &law->params);
    /* by name only: a path the file names is never opened */
    const char *name = cc_h5r_get_info(r)->speed_load;
    if (strchr(name, '/')) return -1;
    law->reg = cc_registry_new(NULL);
    law->d = law->reg ? cc_registry_find(law->reg, CC_KIND_SPEED_LOAD, name, NULL, NULL) : NULL;
    if (!law->d || !law->d->ops) return -1;
    law->config = calloc(1, law->d->config_size ? law->d->config_size : 1);
    if (!law->config) return -1;
    for (size_t i = 0; i < law->d->n_params; i++)
        set_param(&law->d->params[i], law->config, r);
    law->instance = law->config;
    if (law->d->create) {
        cc_host host = {.size = sizeof host, .log = law_log};
        cc_error err = {{0}};
        if (law->d->create(law->config, &law->params, &host, &law->instance, &err) != 0) return -1;
        law->created = 1;
    }
    return 0;
}

static void law_close(recorded_law *law)
{
    if (law->created && law->d->destroy) law->d->destroy(law->instance);
    free(law->config);
    cc_registry_free(law->reg);
    memset(law, 0, sizeof *law);
}

/* f(T)/f(0) of the law; NaN when f(0) is not positive. */
static double speed_ratio(const recorded_law *law, double tension)
{
    const cc_speed_load_ops *ops = law->d->ops;
    double t[2] = {0, tension}, f[2] = {NAN, NAN};
    ops->speed(law->instance, 2, t, f);
    return f[0] > 0 ? f[1] / f[0] : NAN;
}

/* The theory of a profile under the recorded law; NaN throughout when the
 * law cannot be made (its plugin is not on this machine). */
static void traction_theory(const recorded_law *law, const double *measured, double *theory,
                            size_t n)
{
    if (n == 0) return;
    double tau0 = measured[0], sign = tau0 < 0 ? -1.0 : 1.0, tension = 0;
    for (size_t i = 0; i < n; i++) {
        theory[i] = law ? tau0 * speed_ratio(law, tension) : NAN;
        tension += sign * theory[i];
    }
}

int cc_analyze_traction(cc_h5r *r, size_t max_cells, cc_traction_result *out, cc_error *err)
{
    memset(out, 0, sizeof *out);
    const cc_h5r_info *in = cc_h5r_get_info(r);
    size_t ns = (size_t)in->samples;
    double *per_left = NULL, *per_right = NULL; /* [cell * ns + sample] */
    size_t cap = 0;
    out->n_samples = in->samples;
    for (size_t k = 0; k < ns; k++) {
        cc_h5r_sample s;
        if (cc_h5r_read_sample(r, (long)k, &s, err) != 0 || need_cells(&s, err) != 0 ||
            (!s.traction && cc_error_set(err, "sample %zu has no traction", k))) {
            cc_h5r_sample_free(&s);
            free(per_left);
            free(per_right);
            return -1;
        }
        double t_half = s.time[s.n_frames - 1] / 2;
        size_t side = max_cells, n_min = SIZE_MAX;
        for (size_t f = 0; f < s.n_frames; f++)
            if (s.time[f] >= t_half - 1e-9 && cc_h5r_frame_cells(&s, f) < n_min)
                n_min = cc_h5r_frame_cells(&s, f);
        size_t half = n_min == SIZE_MAX ? 0 : (n_min > 1 ? n_min / 2 : n_min);
        if (half < side) side = half;
        if (k == 0) {
            cap = side;
            per_left = nan_table(cap, ns);
            per_right = nan_table(cap, ns);
            if (!per_left || !per_right) {
                cc_h5r_sample_free(&s);
                free(per_left);
                free(per_right);
                return cc_error_set(err, "out of memory");
            }
        }
        if (side < cap) cap = side; /* a sample with fewer cells limits every sample */
        double *sl = calloc(cap + 1, sizeof *sl), *sr = calloc(cap + 1, sizeof *sr);
        long frames = 0;
        for (size_t f = 0; sl && sr && f < s.n_frames; f++) {
            if (s.time[f] < t_half - 1e-9) continue;
            size_t a = (size_t)s.cell_offset[f], n = cc_h5r_frame_cells(&s, f);
            for (size_t i = 0; i < cap; i++) {
                sl[i] += s.traction[a + i];
                sr[i] += s.traction[a + n - 1 - i];
            }
            frames++;
        }
        for (size_t i = 0; sl && sr && i < cap; i++) {
            per_left[i * ns + k] = sl[i] / (double)frames;
            per_right[i * ns + k] = sr[i] / (double)frames;
        }
        free(sl);
        free(sr);
        cc_h5r_sample_free(&s);
    }
    out->n = cap;
    out->left = nan_array(cap);
    out->left_se = nan_array(cap);
    out->right = nan_array(cap);
    out->right_se = nan_array(cap);
    out->left_theory = nan_array(cap);
    out->right_theory = nan_array(cap);
    if (!out->left || !out->left_se || !out->right || !out->right_se || !out->left_theory ||
        !out->right_theory) {
        free(per_left);
        free(per_right);
        cc_traction_result_free(out);
        return cc_error_set(err, "out of memory");
    }
    for (size_t i = 0; i < cap; i++) {
        cc_stat l = cc_stat_of(per_left + i * ns, ns), rr = cc_stat_of(per_right + i * ns, ns);
        out->left[i] = l.mean;
        out->left_se[i] = l.se;
        out->right[i] = rr.mean;
        out->right_se[i] = rr.se;
    }
    recorded_law law;
    int have_law = law_open(r, &law) == 0;
    traction_theory(have_law ? &law : NULL, out->left, out->left_theory, cap);
    traction_theory(have_law ? &law : NULL, out->right, out->right_theory, cap);
    law_close(&law);
    free(per_left);
    free(per_right);
    return 0;
}

void cc_traction_result_free(cc_traction_result *res)
{
    free(res->left);
    free(res->left_se);
    free(res->right);
    free(res->right_se);
    free(res->left_theory);
    free(res->right_theory);
    memset(res, 0, sizeof *res);
}

/* ---- release wave ------------------------------------------------------------- */

/* Least-squares slope of d on t over the finite t (gsl_fit_linear); NaN
 * with fewer than two or when every t is the same. */
static double slope(const double *t, const double *d, size_t n)
{
    double *tt = malloc(2 * (n ? n : 1) * sizeof *tt), *dd = tt ? tt + (n ? n : 1) : NULL;
    size_t m = 0;
    if (!tt) return NAN;
    for (size_t i = 0; i < n; i++)
        if (isfinite(t[i])) {
            tt[m] = t[i];
            dd[m++] = d[i];
        }
    double c0, c1 = NAN, cov00, cov01, cov11, sumsq;
    if (m < 2 || gsl_stats_variance(tt, 1, m) <= 0 ||
        gsl_fit_linear(tt, 1, dd, 1, m, &c0, &c1, &cov00, &cov01, &cov11, &sumsq) != GSL_SUCCESS)
        c1 = NAN;
    free(tt);
    return c1;
}

/* Whether the recorded run's cil plugin stops heads (Eq 6): the plugin
 * named in the file, looked up as a run would, has a head_factor
 * operation. A plugin that cannot be found is taken to stop heads, as the
 * paper's does. */
static int recorded_head_stop(const char *cil)
{
    cc_plugin_registry *reg = cc_registry_new(NULL);
    const cc_plugin_descriptor *d =
        reg ? cc_registry_find(reg, CC_KIND_CIL, cil, NULL, NULL) : NULL;
    int head_stop = !d || ((const cc_cil_ops *)d->ops)->head_factor != NULL;
    cc_registry_free(reg);
    return head_stop;
}

int cc_analyze_release(cc_h5r *r, double v1, double t_cycle, cc_release_result *out, cc_error *err)
{
    memset(out, 0, sizeof *out);
    const cc_h5r_info *in = cc_h5r_get_info(r);
    size_t ns = (size_t)in->samples;
    double f_hs = 1.5, l0 = 5, L0 = 5, k = 1, t_s = 10;
    cc_h5r_param(r, "F_hs", &f_hs);
    cc_h5r_param(r, "l0", &l0);
    cc_h5r_param(r, "L0", &L0);
    cc_h5r_param(r, "k", &k);
    cc_h5r_param(r, "T_s", &t_s);
    int no_head_stop = !recorded_head_stop(in->cil);
    out->n_samples = in->samples;
    out->speed = nan_array(ns);
    out->speed_left = nan_array(ns);
    out->speed_right = nan_array(ns);
    double *act = NULL, *act_sum = NULL;
    long *act_count = NULL;
    int rc = -1;
    if (!out->speed || !out->speed_left || !out->speed_right) {
        cc_error_set(err, "out of memory");
        goto done;
    }
    for (size_t smp = 0; smp < ns; smp++) {
        cc_h5r_sample s;
        if (cc_h5r_read_sample(r, (long)smp, &s, err) != 0 || need_cells(&s, err) != 0) {
            cc_h5r_sample_free(&s);
            goto done;
        }
        double t_r = NAN;
        for (size_t e = 0; e < s.n_events; e++)
            if (s.ev_kind[e] == 3) {
                t_r = s.ev_time[e];
                break;
            }
        if (!isfinite(t_r) || !s.head_force || !s.id) {
            cc_error_set(err,
                         isfinite(t_r) ? "sample %zu has no head forces or cell ids recorded"
                                       : "sample %zu has no wall release event (boundary: walls "
                                         "with a release_step, and events recorded)",
                         smp);
            cc_h5r_sample_free(&s);
            goto done;
        }
        size_t n0 = cc_h5r_frame_cells(&s, 0);
        int64_t max_id = -1;
        for (size_t i = 0; i < n0; i++)
            if (s.id[i] > max_id) max_id = s.id[i];
        if (smp == 0) {
            out->release_time = t_r;
            out->n_cells = n0;
            out->spacing = n0 > 1 ? (s.x[n0 - 1] - s.x[0]) / (double)(n0 - 1) : NAN;
            out->activation = nan_array(n0);
            act_sum = calloc(n0 ? n0 : 1, sizeof *act_sum);
            act_count = calloc(n0 ? n0 : 1, sizeof *act_count);
            if (!out->activation || !act_sum || !act_count) {
                cc_h5r_sample_free(&s);
                cc_error_set(err, "out of memory");
                goto done;
            }
        }
        free(act);
        act = nan_array((size_t)max_id + 1); /* by id */
        double *act_cell = nan_array(n0);
        if (!act || !act_cell) {
            free(act_cell);
            cc_h5r_sample_free(&s);
            cc_error_set(err, "out of memory");
            goto done;
        }
        for (size_t f = 0; f < s.n_frames; f++) {
            if (s.time[f] <= t_r + 1e-9) continue;
            size_t a = (size_t)s.cell_offset[f], n = cc_h5r_frame_cells(&s, f);
            for (size_t i = 0; i < n; i++) {
                int64_t id = s.id[a + i];
                if (id < 0 || id > max_id || isfinite(act[id])) continue;
                if (no_head_stop || s.head_force[a + i] > -f_hs) act[id] = s.time[f] - t_r;
            }
        }
        size_t half = n0 / 2;
        double *fit = malloc(4 * (half ? half : 1) * sizeof *fit);
        if (!fit) {
            free(act_cell);
            cc_h5r_sample_free(&s);
            cc_error_set(err, "out of memory");
            goto done;
        }
        double *tl = fit, *dl = fit + half, *tr = fit + 2 * half, *dr = fit + 3 * half;
        for (size_t i = 0; i < n0; i++)
            act_cell[i] = s.id[i] >= 0 ? act[s.id[i]] : NAN;
        for (size_t i = 0; i < half; i++) {
            tl[i] = act_cell[i];
            dl[i] = s.x[i] - s.x[0];
            tr[i] = act_cell[n0 - 1 - i];
            dr[i] = s.x[n0 - 1] - s.x[n0 - 1 - i];
        }
        out->speed_left[smp] = slope(tl, dl, half);
        out->speed_right[smp] = slope(tr, dr, half);
        free(fit);
        double both[2] = {out->speed_left[smp], out->speed_right[smp]};
        out->speed[smp] = cc_stat_of(both, 2).mean;
        for (size_t i = 0; i < n0 && i < out->n_cells; i++) {
            if (smp == 0) out->activation[i] = act_cell[i];
            if (isfinite(act_cell[i])) {
                act_sum[i] += act_cell[i];
                act_count[i]++;
            }
        }
        free(act_cell);
        cc_h5r_sample_free(&s);
    }
    out->speed_stat = cc_stat_of(out->speed, ns);
    out->activation_mean = nan_array(out->n_cells);
    if (!out->activation_mean) {
        cc_error_set(err, "out of memory");
        goto done;
    }
    for (size_t i = 0; i < out->n_cells; i++)
        if (act_count[i]) out->activation_mean[i] = act_sum[i] / (double)act_count[i];
    double dx = out->spacing, gap = l0 - (dx - 2 * L0);
    out->v1 = v1;
    out->naive = dx * v1 / (gap - f_hs / k);
    out->better = dx * v1 / (gap - f_hs / (2 * k));
    out->t_cycle = t_cycle;
    out->division_wave = (l0 + t_s / k + 2 * L0) / t_cycle;
    rc = 0;
done:
    free(act);
    free(act_sum);
    free(act_count);
    if (rc != 0) cc_release_result_free(out);
    return rc;
}

void cc_release_result_free(cc_release_result *res)
{
    free(res->speed);
    free(res->speed_left);
    free(res->speed_right);
    free(res->activation);
    free(res->activation_mean);
    memset(res, 0, sizeof *res);
}

/* ---- domains ------------------------------------------------------------------ */

int cc_analyze_domains(cc_h5r *r, cc_domains_result *out, cc_error *err)
{
    return cc_analyze_domains_at(r, 0.5, out, err);
}

int cc_analyze_domains_at(cc_h5r *r, double static_speed, cc_domains_result *out, cc_error *err)
{
    memset(out, 0, sizeof *out);
    const cc_h5r_info *in = cc_h5r_get_info(r);
    size_t ns = (size_t)in->samples;
    out->n_samples = in->samples;
    out->static_speed = static_speed;
    out->portion = nan_array(ns);
    out->com_speed = nan_array(ns);
    out->last_flip = nan_array(ns);
    out->sorted = calloc(ns ? ns : 1, sizeof *out->sorted);
    out->is_static = calloc(ns ? ns : 1, sizeof *out->is_static);
    if (!out->portion || !out->sorted || !out->com_speed || !out->last_flip || !out->is_static) {
        cc_domains_result_free(out);
        return cc_error_set(err, "out of memory");
    }
    for (size_t k = 0; k < ns; k++) {
        cc_h5r_sample s;
        if (cc_h5r_read_sample(r, (long)k, &s, err) != 0 || need_cells(&s, err) != 0) {
            cc_h5r_sample_free(&s);
            cc_domains_result_free(out);
            return -1;
        }
        size_t f = s.n_frames - 1, a = (size_t)s.cell_offset[f], n = cc_h5r_frame_cells(&s, f);
        long left = 0;
        int sorted = 1;
        for (size_t i = 0; i < n; i++) {
            if (s.polarity[a + i] < 0) left++;
            if (i > 0 && s.polarity[a + i] < s.polarity[a + i - 1]) sorted = 0;
        }
        out->portion[k] = n ? (double)left / (double)n : NAN;
        out->sorted[k] = sorted;
        out->n_sorted += sorted;
        if (n) {
            int bin = (int)floor(out->portion[k] * 10);
            out->histogram[bin > 9 ? 9 : bin]++;
        }
        for (size_t e = 0; e < s.n_events; e++)
            if (s.ev_kind[e] == 1) out->last_flip[k] = s.ev_time[e];
        double t_q = 0.75 * s.time[f];
        size_t f0 = 0;
        while (f0 < f && s.time[f0] < t_q - 1e-9)
            f0++;
        size_t m = f - f0 + 1;
        double *tt = malloc(2 * m * sizeof *tt);
        if (!tt) {
            cc_h5r_sample_free(&s);
            cc_domains_result_free(out);
            return cc_error_set(err, "out of memory");
        }
        for (size_t i = 0; i < m; i++) {
            tt[i] = s.time[f0 + i];
            tt[m + i] = frame_com(&s, f0 + i);
        }
        out->com_speed[k] = slope(tt, tt + m, m);
        free(tt);
        out->is_static[k] = fabs(out->com_speed[k]) < static_speed;
        out->n_static += out->is_static[k];
        cc_h5r_sample_free(&s);
    }
    out->portion_stat = cc_stat_of(out->portion, ns);
    out->last_flip_stat = cc_stat_of(out->last_flip, ns);
    return 0;
}

void cc_domains_result_free(cc_domains_result *res)
{
    free(res->portion);
    free(res->sorted);
    free(res->com_speed);
    free(res->last_flip);
    free(res->is_static);
    memset(res, 0, sizeof *res);
}

/* ---- tension profile ---------------------------------------------------------- */

int cc_analyze_tension_profile(cc_h5r *r, size_t max_cells, cc_tension_result *out, cc_error *err)
{
    memset(out, 0, sizeof *out);
    const cc_h5r_info *in = cc_h5r_get_info(r);
    size_t ns = (size_t)in->samples, cap = max_cells;
    /* per side: [i * ns + sample] for cells (c) and springs (s) */
    double *cl = NULL, *cr = NULL, *sl = NULL, *sr = NULL;
    int rc = -1;
    out->n_samples = in->samples;
    out->mean_per_sample = nan_array(ns);
    if (!out->mean_per_sample) {
        cc_error_set(err, "out of memory");
        goto done;
    }
    for (size_t k = 0; k < ns; k++) {
        cc_h5r_sample s;
        if (cc_h5r_read_sample(r, (long)k, &s, err) != 0 || need_cells(&s, err) != 0 ||
            (!s.tension && cc_error_set(err, "sample %zu has no tension", k))) {
            cc_h5r_sample_free(&s);
            goto done;
        }
        double t_half = s.time[s.n_frames - 1] / 2;
        size_t n_min = SIZE_MAX;
        for (size_t f = 0; f < s.n_frames; f++)
            if (s.time[f] >= t_half - 1e-9 && cc_h5r_frame_cells(&s, f) < n_min)
                n_min = cc_h5r_frame_cells(&s, f);
        size_t half = n_min == SIZE_MAX ? 0 : (n_min > 1 ? n_min / 2 : n_min);
        if (half < cap) cap = half;
        if (k == 0) {
            cl = nan_table(cap, ns);
            cr = nan_table(cap, ns);
            sl = nan_table(cap, ns);
            sr = nan_table(cap, ns);
            if (!cl || !cr || !sl || !sr) {
                cc_h5r_sample_free(&s);
                cc_error_set(err, "out of memory");
                goto done;
            }
        }
        double *acc = calloc(4 * (cap + 1), sizeof *acc);
        if (!acc) {
            cc_h5r_sample_free(&s);
            cc_error_set(err, "out of memory");
            goto done;
        }
        double *al = acc, *ar = acc + cap + 1, *bl = acc + 2 * (cap + 1), *br = acc + 3 * (cap + 1);
        double all = 0;
        long frames = 0, rows = 0, spring_frames = 0;
        for (size_t f = 0; f < s.n_frames; f++) {
            if (s.time[f] < t_half - 1e-9) continue;
            size_t a = (size_t)s.cell_offset[f], n = cc_h5r_frame_cells(&s, f);
            for (size_t i = 0; i < cap; i++) {
                al[i] += s.tension[a + i];
                ar[i] += s.tension[a + n - 1 - i];
            }
            for (size_t i = 0; i < n; i++)
                all += s.tension[a + i];
            rows += (long)n;
            frames++;
            if (s.spring_tension && s.spring_offset) {
                size_t sa = (size_t)s.spring_offset[f];
                size_t m = (size_t)(s.spring_offset[f + 1] - s.spring_offset[f]);
                if (m + 1 >= n && m >= cap) { /* open chain: n - 1 springs */
                    size_t open = n - 1 <= m ? n - 1 : m;
                    for (size_t i = 0; i + 1 < cap; i++) {
                        bl[i] += s.spring_tension[sa + i];
                        br[i] += s.spring_tension[sa + open - 1 - i];
                    }
                    spring_frames++;
                }
            }
        }
        for (size_t i = 0; i < cap && frames; i++) {
            cl[i * ns + k] = al[i] / (double)frames;
            cr[i * ns + k] = ar[i] / (double)frames;
            if (spring_frames && i + 1 < cap) {
                sl[i * ns + k] = bl[i] / (double)spring_frames;
                sr[i * ns + k] = br[i] / (double)spring_frames;
            }
        }
        if (rows) out->mean_per_sample[k] = all / (double)rows;
        free(acc);
        cc_h5r_sample_free(&s);
    }
    if (ns == 0) cap = 0;
    out->n = cap;
    out->left = nan_array(cap);
    out->left_se = nan_array(cap);
    out->right = nan_array(cap);
    out->right_se = nan_array(cap);
    out->spring_left = nan_array(cap);
    out->spring_right = nan_array(cap);
    if (!out->left || !out->left_se || !out->right || !out->right_se || !out->spring_left ||
        !out->spring_right) {
        cc_error_set(err, "out of memory");
        goto done;
    }
    out->peak = NAN;
    out->rise = -1;
    for (size_t i = 0; i < cap; i++) {
        cc_stat a = cc_stat_of(cl + i * ns, ns), b = cc_stat_of(cr + i * ns, ns);
        out->left[i] = a.mean;
        out->left_se[i] = a.se;
        out->right[i] = b.mean;
        out->right_se[i] = b.se;
        out->spring_left[i] = cc_stat_of(sl + i * ns, ns).mean;
        out->spring_right[i] = cc_stat_of(sr + i * ns, ns).mean;
        double avg = 0.5 * (a.mean + b.mean);
        if (isfinite(avg) && !(avg <= out->peak)) out->peak = avg;
    }
    for (size_t i = 0; i < cap && out->rise < 0; i++)
        if (0.5 * (out->left[i] + out->right[i]) >= 0.9 * out->peak) out->rise = (long)i;
    out->mean_stat = cc_stat_of(out->mean_per_sample, ns);
    rc = 0;
done:
    free(cl);
    free(cr);
    free(sl);
    free(sr);
    if (rc != 0) cc_tension_result_free(out);
    return rc;
}

void cc_tension_result_free(cc_tension_result *res)
{
    free(res->left);
    free(res->left_se);
    free(res->right);
    free(res->right_se);
    free(res->spring_left);
    free(res->spring_right);
    free(res->mean_per_sample);
    memset(res, 0, sizeof *res);
}

/* ---- division wave ------------------------------------------------------------ */

/* Append v to a growing array. */
static int push_double(double **a, size_t *n, size_t *cap, double v)
{
    if (*n == *cap) {
        size_t c = *cap ? 2 * *cap : 64;
        double *p = realloc(*a, c * sizeof *p);
        if (!p) return -1;
        *a = p;
        *cap = c;
    }
    (*a)[(*n)++] = v;
    return 0;
}

int cc_analyze_division_wave(cc_h5r *r, double stalled, double t_cycle,
                             cc_division_wave_result *out, cc_error *err)
{
    memset(out, 0, sizeof *out);
    const cc_h5r_info *in = cc_h5r_get_info(r);
    size_t ns = (size_t)in->samples, n_fit = 0, fit_cap = 0;
    double l0 = 5, L0 = 5, k = 1, t_s = 10;
    cc_h5r_param(r, "l0", &l0);
    cc_h5r_param(r, "L0", &L0);
    cc_h5r_param(r, "k", &k);
    cc_h5r_param(r, "T_s", &t_s);
    out->n_samples = in->samples;
    out->stalled = stalled;
    out->t_cycle = t_cycle;
    out->estimate = (l0 + t_s / k + 2 * L0) / t_cycle;
    double *fits = NULL;
    for (size_t smp = 0; smp < ns; smp++) {
        cc_h5r_sample s;
        if (cc_h5r_read_sample(r, (long)smp, &s, err) != 0 || need_cells(&s, err) != 0 ||
            (!s.id && cc_error_set(err, "sample %zu has no cell ids", smp))) {
            cc_h5r_sample_free(&s);
            free(fits);
            cc_division_wave_result_free(out);
            return -1;
        }
        int64_t max_id = -1;
        for (size_t i = 0; i < s.n_rows; i++)
            if (s.id[i] > max_id) max_id = s.id[i];
        size_t nid = (size_t)max_id + 1;
        /* birth: 0 for the initial cells, the division time for daughters */
        double *birth = calloc(nid ? nid : 1, sizeof *birth);
        double *last = nan_array(nid), *first = nan_array(nid);
        double *t = nan_array(s.n_rows ? s.n_rows : 1), *d = nan_array(s.n_rows ? s.n_rows : 1);
        if (!birth || !last || !first || !t || !d) {
            free(birth);
            free(last);
            free(first);
            free(t);
            free(d);
            cc_h5r_sample_free(&s);
            free(fits);
            cc_division_wave_result_free(out);
            return cc_error_set(err, "out of memory");
        }
        for (size_t e = 0; e < s.n_events; e++)
            if (s.ev_kind[e] == 2 && s.ev_other[e] >= 0 && s.ev_other[e] < (int64_t)nid)
                birth[s.ev_other[e]] = s.ev_time[e];
        for (size_t e = 0; e < s.n_events; e++) {
            if (s.ev_kind[e] != 2) continue;
            out->n_divisions++;
            double t_d = s.ev_time[e], t_end = s.time[s.n_frames - 1] + 1;
            for (size_t e2 = e + 1; e2 < s.n_events; e2++)
                if (s.ev_kind[e2] == 2 && s.ev_time[e2] > t_d + 1e-9) {
                    t_end = s.ev_time[e2];
                    break;
                }
            for (size_t i = 0; i < nid; i++)
                last[i] = first[i] = NAN;
            for (size_t e2 = 0; e2 < s.n_events; e2++) {
                if (s.ev_kind[e2] != 0 || s.ev_cell[e2] < 0 || s.ev_cell[e2] >= (int64_t)nid)
                    continue;
                double te = s.ev_time[e2];
                size_t c = (size_t)s.ev_cell[e2];
                if (te <= t_d + 1e-9)
                    last[c] = te;
                else if (te < t_end - 1e-9 && isnan(first[c]))
                    first[c] = te;
            }
            size_t f = 0;
            while (f + 1 < s.n_frames && s.time[f] < t_d - 1e-9)
                f++;
            size_t a = (size_t)s.cell_offset[f], n = cc_h5r_frame_cells(&s, f), m = n;
            for (size_t i = 0; i < n; i++)
                if (s.id[a + i] == s.ev_cell[e]) m = i;
            if (m == n) continue; /* the mother is not in the frame */
            for (int side = 0; side < 2; side++) {
                size_t cnt = 0;
                for (size_t i = 0; i < n; i++) {
                    if ((side == 0 && i >= m) || (side == 1 && i <= m)) continue;
                    int64_t id = s.id[a + i];
                    if (id < 0 || id >= (int64_t)nid || id == s.ev_other[e]) continue;
                    double quiet = isfinite(last[id]) ? last[id] : birth[id];
                    if (birth[id] > quiet) quiet = birth[id];
                    if (t_d - quiet < stalled || !isfinite(first[id])) continue;
                    t[cnt] = first[id] - t_d;
                    d[cnt] = fabs(s.x[a + i] - s.x[a + m]);
                    cnt++;
                }
                double v = cnt >= 3 ? slope(t, d, cnt) : NAN;
                if (isfinite(v) && v > 0) {
                    if (push_double(&fits, &n_fit, &fit_cap, v) != 0) {
                        free(birth);
                        free(last);
                        free(first);
                        free(t);
                        free(d);
                        cc_h5r_sample_free(&s);
                        free(fits);
                        cc_division_wave_result_free(out);
                        return cc_error_set(err, "out of memory");
                    }
                }
            }
        }
        free(birth);
        free(last);
        free(first);
        free(t);
        free(d);
        cc_h5r_sample_free(&s);
    }
    out->fit_speed = fits;
    out->n_fits = (long)n_fit;
    out->speed_stat = cc_stat_of(fits, n_fit);
    return 0;
}

void cc_division_wave_result_free(cc_division_wave_result *res)
{
    free(res->fit_speed);
    memset(res, 0, sizeof *res);
}

/* ---- ring --------------------------------------------------------------------- */

int cc_analyze_ring(cc_h5r *r, cc_ring_result *out, cc_error *err)
{
    memset(out, 0, sizeof *out);
    const cc_h5r_info *in = cc_h5r_get_info(r);
    size_t ns = (size_t)in->samples;
    out->n_samples = in->samples;
    out->close_time = nan_array(ns);
    out->order = nan_array(ns);
    out->speed = nan_array(ns);
    out->spring = nan_array(ns);
    out->tension = nan_array(ns);
    out->reversal = nan_array(ns);
    out->agrees = calloc(ns ? ns : 1, sizeof *out->agrees);
    out->flips = calloc(ns ? ns : 1, sizeof *out->flips);
    double *abs_speed = nan_array(ns);
    if (!out->close_time || !out->order || !out->speed || !out->spring || !out->tension ||
        !out->reversal || !out->agrees || !out->flips || !abs_speed) {
        free(abs_speed);
        cc_ring_result_free(out);
        return cc_error_set(err, "out of memory");
    }
    for (size_t k = 0; k < ns; k++) {
        cc_h5r_sample s;
        if (cc_h5r_read_sample(r, (long)k, &s, err) != 0 || need_cells(&s, err) != 0) {
            cc_h5r_sample_free(&s);
            free(abs_speed);
            cc_ring_result_free(out);
            return -1;
        }
        double t_c = NAN;
        for (size_t e = 0; e < s.n_events; e++)
            if (s.ev_kind[e] == 4) {
                t_c = s.ev_time[e];
                break;
            }
        if (!isfinite(t_c)) {
            cc_error_set(err,
                         "sample %zu has no ring closure event (boundary: ring, and events "
                         "recorded)",
                         k);
            cc_h5r_sample_free(&s);
            free(abs_speed);
            cc_ring_result_free(out);
            return -1;
        }
        out->close_time[k] = t_c;
        for (size_t e = 0; e < s.n_events; e++)
            if (s.ev_kind[e] == 1 && s.ev_time[e] > t_c) out->flips[k]++;
        size_t f_c = 0;
        while (f_c < s.n_frames && s.time[f_c] < t_c - 1e-9)
            f_c++;
        if (f_c >= s.n_frames) {
            cc_h5r_sample_free(&s);
            continue;
        }
        double t_half = 0.5 * (t_c + s.time[s.n_frames - 1]);
        double sum_order = 0, sum_p = 0, sum_sp = 0, sum_t = 0;
        long frames = 0, sp_rows = 0, t_rows = 0;
        size_t nf = s.n_frames - f_c;
        double *ft = malloc(nf * sizeof *ft), *fc = malloc(nf * sizeof *fc);
        if (!ft || !fc) {
            free(ft);
            free(fc);
            cc_h5r_sample_free(&s);
            free(abs_speed);
            cc_ring_result_free(out);
            return cc_error_set(err, "out of memory");
        }
        for (size_t f = f_c; f < s.n_frames; f++) {
            size_t a = (size_t)s.cell_offset[f], n = cc_h5r_frame_cells(&s, f);
            double p = 0;
            for (size_t i = 0; i < n; i++)
                p += s.polarity[a + i];
            p = n ? p / (double)n : 0;
            if (isnan(out->reversal[k]) && fabs(p) >= 0.9) out->reversal[k] = s.time[f] - t_c;
            if (s.time[f] < t_half - 1e-9) continue;
            ft[frames] = s.time[f];
            fc[frames] = frame_com(&s, f);
            frames++;
            sum_order += fabs(p);
            sum_p += p;
            if (s.tension)
                for (size_t i = 0; i < n; i++, t_rows++)
                    sum_t += s.tension[a + i];
            if (s.spring_tension && s.spring_offset)
                for (int64_t q = s.spring_offset[f]; q < s.spring_offset[f + 1]; q++, sp_rows++)
                    sum_sp += s.spring_tension[q];
        }
        if (frames) {
            out->order[k] = sum_order / (double)frames;
            out->speed[k] = slope(ft, fc, (size_t)frames);
            abs_speed[k] = fabs(out->speed[k]);
            out->agrees[k] = (out->speed[k] > 0) == (sum_p > 0) && sum_p != 0;
            out->n_agree += out->agrees[k];
        }
        if (sp_rows) out->spring[k] = sum_sp / (double)sp_rows;
        if (t_rows) out->tension[k] = sum_t / (double)t_rows;
        free(ft);
        free(fc);
        cc_h5r_sample_free(&s);
    }
    out->order_stat = cc_stat_of(out->order, ns);
    out->speed_stat = cc_stat_of(out->speed, ns);
    out->abs_speed_stat = cc_stat_of(abs_speed, ns);
    out->spring_stat = cc_stat_of(out->spring, ns);
    out->tension_stat = cc_stat_of(out->tension, ns);
    out->reversal_stat = cc_stat_of(out->reversal, ns);
    free(abs_speed);
    return 0;
}

void cc_ring_result_free(cc_ring_result *res)
{
    free(res->close_time);
    free(res->order);
    free(res->speed);
    free(res->spring);
    free(res->tension);
    free(res->reversal);
    free(res->agrees);
    free(res->flips);
    memset(res, 0, sizeof *res);
}
