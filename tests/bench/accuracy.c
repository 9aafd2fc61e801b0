/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Systematic error against the time step, for every scheme: the two
 * probability forms (run.detach_probability: linear, exact) under the two
 * integrators (run.integrator: held, midstep).
 *
 * For each observable of tests/bench/ACCURACY.md and each scheme, run the
 * same simulated time at dt = 0.04 ... 0.00125 min (run.steps and every
 * step-counted schedule scaled as 1/dt), with enough independent samples
 * per setting that the standard error of the mean can be shown beside the
 * error. The dt -> 0 limit is the weighted least-squares fit O_f(dt) = O_0
 * + c_f dt^p_f of every scheme f over the four smallest dt, sharing O_0 (all
 * schemes are the same model as dt -> 0): O_0 is the Richardson-style
 * extrapolation the errors are measured against, p_f the measured
 * convergence order. Error bars combine the setting's standard error with
 * that of O_0. Wall time is per simulated minute of one sample, one
 * thread.
 *
 * Usage: accuracy [SCALE] [PLOT.png]  (SCALE multiplies every sample count,
 * default 1; a PNG of error against wall time is drawn when cairo was
 * found at build time). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "model_load.h"
#include "plugin_registry.h"
#include "sim.h"

#ifdef CC_HAVE_CAIRO
#include <cairo.h>
#endif

#define N_DT 6
static const double dts[N_DT] = {0.04, 0.02, 0.01, 0.005, 0.0025, 0.00125};
typedef struct scheme_spec {
    const char *name, *form, *integrator;
} scheme_spec;
static const scheme_spec schemes[] = {{"linear/held", "linear", "held"},
                                      {"exact/held", "exact", "held"},
                                      {"linear/midstep", "linear", "midstep"},
                                      {"exact/midstep", "exact", "midstep"}};
#define N_SCHEMES ((int)(sizeof schemes / sizeof schemes[0]))

typedef enum { SCENE_SINGLE, SCENE_HEAD_ON, SCENE_CLUSTER, SCENE_RELEASE, SCENE_DUROTAXIS } scene;

/* One scene: a model, its overrides, a simulated time and a sample count;
 * one or two observables per sample. */
typedef struct scene_spec {
    scene kind;
    const char *model; /* models/NAME.yaml */
    const char *sets[6];
    double t_end; /* simulated minutes per sample (an upper bound for stopping scenes) */
    long samples;
    int n_obs;
    const char *obs_name[2], *obs_unit[2];
} scene_spec;

#define TRANSIENT      10.0 /* min, before v1 is measured (models/MODEL.md §10) */
#define RELEASE_TIME   5.0  /* min, walls go then */
#define SAMPLE_EVERY   0.04 /* min, the tension is averaged on this grid for every dt */
#define INTERIOR_FIRST 10   /* interior cells of the 50-cell cluster: 10 .. 39 */
#define INTERIOR_LAST  39

static const scene_spec scenes[] = {
    {SCENE_SINGLE, "single_cell", {NULL}, 110.0, 96, 2, {"v1", "T_cycle"}, {"um/min", "min"}},
    {SCENE_HEAD_ON, "two_cells_head_on", {NULL}, 30.0, 3000, 1, {"first_flip"}, {"min"}},
    /* Split polarity: with random polarity the interior tension depends on
     * where the sorted domains meet, a sample-to-sample spread of ~5 nN on
     * a mean of ~6 nN that 1 % would need ~10^4 samples per setting for. */
    {SCENE_CLUSTER,
     "cluster50_random",
     {"cells.polarity=split", NULL},
     100.0,
     8,
     1,
     {"interior_T"},
     {"nN"}},
    {SCENE_RELEASE,
     "cluster50_random",
     {"cells.count=20", "cells.polarity=split", "cells.spacing=15", "params.l0=10",
      "mechanisms.boundary.plugin=walls", NULL},
     RELEASE_TIME + 40.0,
     24,
     1,
     {"release_wave"},
     {"um/min"}},
    {SCENE_DUROTAXIS,
     "cluster50_random",
     {"cells.count=20", "cells.polarity=split", "mechanisms.substrate.plugin=gradient_k", NULL},
     100.0,
     24,
     1,
     {"durotaxis_com"},
     {"um"}},
};
#define N_SCENES (sizeof scenes / sizeof scenes[0])
#define N_OBS    6

typedef struct cell_stat {
    long n;
    double sum, sum_sq;
    double wall, sim_minutes; /* for the scene's setting; shared by its observables */
} cell_stat;

static cell_stat stats[N_OBS][N_SCHEMES][N_DT];
static const scene_spec *obs_scene[N_OBS];
static int obs_index[N_OBS];

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static char *read_text(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long size = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *text = malloc((size_t)size + 1);
    if (text && fread(text, 1, (size_t)size, f) != (size_t)size) {
        free(text);
        text = NULL;
    }
    if (text) text[size] = '\0';
    fclose(f);
    return text;
}

static long steps_for(double t, double dt)
{
    return lround(t / dt);
}

static void die(const char *what, const char *message)
{
    fprintf(stderr, "accuracy: %s: %s\n", what, message);
    exit(1);
}

static void step(cc_sim *sim)
{
    cc_error err = {{0}};
    if (cc_sim_step(sim, &err) != 0) die("step", err.message);
}

/* Least-squares slope of distance on time (models/MODEL.md §10). */
static double slope(const double *t, const double *d, int n)
{
    double st = 0, sd = 0, stt = 0, std = 0;
    for (int i = 0; i < n; i++) {
        st += t[i];
        sd += d[i];
        stt += t[i] * t[i];
        std += t[i] * d[i];
    }
    double den = n * stt - st * st;
    return den > 0 ? (n * std - st * sd) / den : NAN;
}

/* Run one sample of the scene; out[] gets its observables (NAN: undefined). */
static void run_sample(const scene_spec *sc, cc_sim *sim, double dt, double *out)
{
    cc_state *st = &sim->st;
    long steps = steps_for(sc->t_end, dt);
    switch (sc->kind) {
    case SCENE_SINGLE: {
        long n0 = steps_for(TRANSIENT, dt);
        double x0 = 0;
        for (long s = 0; s < steps; s++) {
            if (s == n0) x0 = st->x[0];
            step(sim);
        }
        out[0] = (st->x[0] - x0) / (sim->time - (double)n0 * dt);
        out[1] = sim->cycle_count ? sim->cycle_sum / (double)sim->cycle_count : NAN;
        break;
    }
    case SCENE_HEAD_ON:
        for (long s = 0; s < steps && sim->totals.flips == 0; s++)
            step(sim);
        out[0] = sim->totals.flips ? sim->totals.first_flip_time : NAN;
        break;
    case SCENE_CLUSTER: {
        long stride = steps_for(SAMPLE_EVERY, dt), half = steps / 2;
        double sum = 0;
        long count = 0;
        for (long s = 0; s < steps; s++) {
            step(sim);
            if (sim->step > half && sim->step % stride == 0) {
                for (int j = INTERIOR_FIRST; j <= INTERIOR_LAST; j++)
                    sum += st->tension[j];
                count += INTERIOR_LAST - INTERIOR_FIRST + 1;
            }
        }
        out[0] = sum / (double)count;
        break;
    }
    case SCENE_RELEASE: {
        /* Activation: the first time after the release with g(F_h) > 0,
         * i.e. F_h > -F_hs for the head-stopping law of Eq 6. */
        size_t n = st->n;
        double act[64], spacing = sim->model->spacing, F_hs = sim->P->F_hs;
        int left = 0;
        for (size_t j = 0; j < n; j++)
            act[j] = NAN;
        long release = steps_for(RELEASE_TIME, dt);
        for (long s = 0; s < steps && left < (int)n; s++) {
            step(sim);
            if (sim->step <= release) continue;
            for (size_t j = 0; j < n; j++)
                if (isnan(act[j]) && st->head_force[j] > -F_hs) {
                    act[j] = sim->time - RELEASE_TIME;
                    left++;
                }
        }
        double speed = 0;
        int halves = 0;
        for (int h = 0; h < 2; h++) {
            double t[64], d[64];
            int m = 0;
            for (size_t i = 0; i < n / 2; i++) {
                size_t j = h == 0 ? i : n - 1 - i;
                if (isnan(act[j])) continue;
                t[m] = act[j];
                d[m++] = (double)i * spacing;
            }
            double v = m >= 2 ? slope(t, d, m) : NAN;
            if (isfinite(v)) {
                speed += v;
                halves++;
            }
        }
        out[0] = halves == 2 ? speed / 2 : NAN;
        break;
    }
    case SCENE_DUROTAXIS:
        for (long s = 0; s < steps; s++)
            step(sim);
        {
            cc_sample_summary sum;
            cc_sim_summary(sim, &sum);
            out[0] = sum.com_final - sum.com_initial;
        }
        break;
    }
}

static void run_setting(const scene_spec *sc, int first_obs, int form, int k,
                        cc_plugin_registry *reg, const char *text, const char *path, long samples)
{
    double dt = dts[k];
    char b_dt[64], b_steps[64], b_form[64], b_integrator[64], b_release[96];
    snprintf(b_dt, sizeof b_dt, "run.dt=%.17g", dt);
    snprintf(b_steps, sizeof b_steps, "run.steps=%ld", steps_for(sc->t_end, dt));
    snprintf(b_form, sizeof b_form, "run.detach_probability=%s", schemes[form].form);
    snprintf(b_integrator, sizeof b_integrator, "run.integrator=%s", schemes[form].integrator);
    const char *sets[16];
    size_t n = 0;
    for (int i = 0; sc->sets[i]; i++)
        sets[n++] = sc->sets[i];
    if (sc->kind == SCENE_RELEASE) {
        snprintf(b_release, sizeof b_release, "mechanisms.boundary.release_step=%ld",
                 steps_for(RELEASE_TIME, dt));
        sets[n++] = b_release;
    }
    sets[n++] = b_dt;
    sets[n++] = b_steps;
    sets[n++] = b_form;
    sets[n++] = b_integrator;
    cc_model m;
    cc_diag d = {0};
    if (cc_model_load_text(&m, path, text, sets, n, reg, &d) != 0) die(path, cc_diag_text(&d));
    cc_diag_free(&d);
    double wall = 0, minutes = 0;
    for (long s = 0; s < samples; s++) {
        cc_error err = {{0}};
        double t0 = now();
        cc_sim *sim = cc_sim_create(&m, 1, s, 0, &err);
        if (!sim) die(path, err.message);
        double out[2] = {NAN, NAN};
        run_sample(sc, sim, dt, out);
        minutes += sim->time;
        cc_sim_free(sim);
        wall += now() - t0;
        for (int o = 0; o < sc->n_obs; o++) {
            cell_stat *c = &stats[first_obs + o][form][k];
            if (!isfinite(out[o])) continue;
            c->n++;
            c->sum += out[o];
            c->sum_sq += out[o] * out[o];
        }
    }
    for (int o = 0; o < sc->n_obs; o++) {
        stats[first_obs + o][form][k].wall = wall;
        stats[first_obs + o][form][k].sim_minutes = minutes;
    }
    cc_model_free(&m);
}

static void mean_sem(const cell_stat *c, double *mean, double *sem)
{
    *mean = c->n ? c->sum / (double)c->n : NAN;
    double var = c->n > 1 ? (c->sum_sq - (double)c->n * *mean * *mean) / (double)(c->n - 1) : 0;
    *sem = c->n > 1 && var > 0 ? sqrt(var / (double)c->n) : 0;
}

typedef struct fit {
    double O0, O0_sem, c[N_SCHEMES], p[N_SCHEMES], chi2;
} fit;

/* Weighted fit of every scheme at once, O_f = O0 + c_f dt^p_f, over the
 * FIT_POINTS smallest dt (the asymptotic range: at dt >= 0.02 some
 * observables are not monotonic in dt yet): the schemes share the dt -> 0
 * limit (the model of models/MODEL.md), each has its own error term. For a given
 * O0 each scheme's best (p_f on a grid, c_f by least squares) is found on
 * its own, so chi^2 is profiled over O0 alone: a scan, then golden-section
 * refinement; O0's standard error is where the profile rises by 1. */
#define FIT_POINTS 4
#define FIT_FIRST  (N_DT - FIT_POINTS)
static double y_fit[N_SCHEMES][N_DT], w_fit[N_SCHEMES][N_DT];

static double scheme_chi2(int f, double a, double *c_best, double *p_best)
{
    double best = HUGE_VAL;
    for (double p = 0.5; p <= 3.0001; p += 0.02) {
        double Sxx = 0, Sxy = 0;
        for (int k = FIT_FIRST; k < N_DT; k++) {
            double x = pow(dts[k], p);
            Sxx += w_fit[f][k] * x * x;
            Sxy += w_fit[f][k] * x * (y_fit[f][k] - a);
        }
        double c = Sxy / Sxx, chi2 = 0;
        for (int k = FIT_FIRST; k < N_DT; k++) {
            double r = y_fit[f][k] - a - c * pow(dts[k], p);
            chi2 += w_fit[f][k] * r * r;
        }
        if (chi2 < best) {
            best = chi2;
            if (c_best) *c_best = c;
            if (p_best) *p_best = p;
        }
    }
    return best;
}

static double profile_chi2(double a)
{
    double chi2 = 0;
    for (int f = 0; f < N_SCHEMES; f++)
        chi2 += scheme_chi2(f, a, NULL, NULL);
    return chi2;
}

/* Where the profile crosses level going outwards from a (at most span away). */
static double crossing(double a, double level, double span)
{
    double lo = a, hi = a + span;
    for (int i = 0; i < 200 && profile_chi2(hi) < level; i++)
        hi = a + (hi - a) * 2;
    for (int i = 0; i < 100; i++) {
        double mid = 0.5 * (lo + hi);
        if (profile_chi2(mid) < level)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

static fit fit_order(int o)
{
    double centre = 0, width = 0;
    for (int f = 0; f < N_SCHEMES; f++)
        for (int k = 0; k < N_DT; k++) {
            double m, e;
            mean_sem(&stats[o][f][k], &m, &e);
            double floor_e = 1e-6 * fabs(m) + 1e-300; /* a zero SEM (one value) */
            e = e > floor_e ? e : floor_e;
            y_fit[f][k] = m;
            w_fit[f][k] = 1.0 / (e * e);
        }
    for (int f = 0; f < N_SCHEMES; f++)
        centre += y_fit[f][N_DT - 1] / N_SCHEMES;
    for (int f = 0; f < N_SCHEMES; f++)
        for (int k = FIT_FIRST; k < N_DT; k++)
            width = fmax(width, fabs(y_fit[f][k] - centre) + 5 / sqrt(w_fit[f][k]));
    /* Scan [centre - 3 width, centre + 3 width], then refine. */
    enum { SCAN = 1200 };
    double best_a = centre, best = HUGE_VAL, h = 6 * width / SCAN;
    for (int i = 0; i <= SCAN; i++) {
        double a = centre - 3 * width + i * h, chi2 = profile_chi2(a);
        if (chi2 < best) best = chi2, best_a = a;
    }
    double lo = best_a - h, hi = best_a + h, g = 0.5 * (sqrt(5.0) - 1);
    for (int i = 0; i < 80; i++) {
        double a1 = hi - g * (hi - lo), a2 = lo + g * (hi - lo);
        if (profile_chi2(a1) < profile_chi2(a2))
            hi = a2;
        else
            lo = a1;
    }
    fit F = {.O0 = 0.5 * (lo + hi)};
    F.chi2 = profile_chi2(F.O0);
    for (int f = 0; f < N_SCHEMES; f++)
        scheme_chi2(f, F.O0, &F.c[f], &F.p[f]);
    double up = crossing(F.O0, F.chi2 + 1, h), down = crossing(F.O0, F.chi2 + 1, -h);
    F.O0_sem = 0.5 * (up - down);
    return F;
}

static fit fits[N_OBS];

static double err_rel(int o, int form, int k, double *bar)
{
    double m, e;
    mean_sem(&stats[o][form][k], &m, &e);
    const fit *f = &fits[o];
    *bar = sqrt(e * e + f->O0_sem * f->O0_sem) / fabs(f->O0);
    return (m - f->O0) / fabs(f->O0);
}

static double wall_per_minute(int o, int form, int k)
{
    const cell_stat *c = &stats[o][form][k];
    return c->wall / c->sim_minutes;
}

#ifdef CC_HAVE_CAIRO
/* One panel per observable: |error| against wall time per simulated
 * minute, log-log, one line per scheme through its dt settings (dt falls to
 * the right), error bars, and the 1 % line. */
static void plot(const char *path, int n_obs)
{
    const int cols = 3, pw = 380, ph = 300, ml = 62, mt = 34, mr = 12, mb = 46, legend = 60;
    const int rows = (n_obs + cols - 1) / cols, W = cols * pw, H = rows * ph + legend;
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
    cairo_t *cr = cairo_create(s);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_select_font_face(cr, "sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    static const double colour[4][3] = {
        {0.1, 0.3, 0.8}, {0.0, 0.6, 0.3}, {0.85, 0.2, 0.1}, {0.6, 0.2, 0.7}};
    const double pi = 3.14159265358979323846;
    char label[96];
    for (int o = 0; o < n_obs; o++) {
        if (stats[o][0][0].sim_minutes == 0) continue;
        double x0 = (o % cols) * pw, y0 = (o / cols) * ph;
        double xmin = HUGE_VAL, xmax = 0, ymin = 1e-4, ymax = 1e-2;
        for (int f = 0; f < N_SCHEMES; f++)
            for (int k = 0; k < N_DT; k++) {
                double bar, e = fabs(err_rel(o, f, k, &bar)), x = wall_per_minute(o, f, k);
                xmin = fmin(xmin, x);
                xmax = fmax(xmax, x);
                ymax = fmax(ymax, e + bar);
            }
        double lx0 = floor(log10(xmin)), lx1 = ceil(log10(xmax)), ly0 = log10(ymin),
               ly1 = ceil(log10(ymax));
        if (lx1 <= lx0) lx1 = lx0 + 1;
#define PX(v) (x0 + ml + (log10(v) - lx0) / (lx1 - lx0) * (pw - ml - mr))
#define PY(v) (y0 + ph - mb - (log10(fmax(v, ymin)) - ly0) / (ly1 - ly0) * (ph - mt - mb))
        cairo_set_font_size(cr, 10);
        cairo_set_line_width(cr, 1);
        for (double e = lx0; e <= lx1 + 1e-9; e++) {
            cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
            cairo_move_to(cr, PX(pow(10, e)), y0 + mt);
            cairo_line_to(cr, PX(pow(10, e)), y0 + ph - mb);
            cairo_stroke(cr);
            cairo_set_source_rgb(cr, 0, 0, 0);
            snprintf(label, sizeof label, "1e%d", (int)e);
            cairo_move_to(cr, PX(pow(10, e)) - 10, y0 + ph - mb + 14);
            cairo_show_text(cr, label);
        }
        for (double e = ceil(ly0); e <= ly1 + 1e-9; e++) {
            cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
            cairo_move_to(cr, x0 + ml, PY(pow(10, e)));
            cairo_line_to(cr, x0 + pw - mr, PY(pow(10, e)));
            cairo_stroke(cr);
            cairo_set_source_rgb(cr, 0, 0, 0);
            snprintf(label, sizeof label, "%g%%", 100 * pow(10, e));
            cairo_move_to(cr, x0 + 14, PY(pow(10, e)) + 4);
            cairo_show_text(cr, label);
        }
        cairo_set_source_rgb(cr, 0.6, 0, 0); /* the 1 % line */
        double dash[] = {2, 3};
        cairo_set_dash(cr, dash, 2, 0);
        cairo_move_to(cr, x0 + ml, PY(0.01));
        cairo_line_to(cr, x0 + pw - mr, PY(0.01));
        cairo_stroke(cr);
        cairo_set_dash(cr, NULL, 0, 0);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_rectangle(cr, x0 + ml, y0 + mt, pw - ml - mr, ph - mt - mb);
        cairo_stroke(cr);
        cairo_set_font_size(cr, 12);
        snprintf(label, sizeof label, "%s (%s)", obs_scene[o]->obs_name[obs_index[o]],
                 obs_scene[o]->obs_unit[obs_index[o]]);
        cairo_move_to(cr, x0 + ml, y0 + mt - 10);
        cairo_show_text(cr, label);
        cairo_set_font_size(cr, 10);
        cairo_move_to(cr, x0 + ml + 30, y0 + ph - mb + 30);
        cairo_show_text(cr, "wall s per simulated min (one thread)");
        for (int f = 0; f < N_SCHEMES; f++) {
            cairo_set_source_rgb(cr, colour[f][0], colour[f][1], colour[f][2]);
            cairo_set_line_width(cr, 1.5);
            for (int k = 0; k < N_DT; k++) {
                double bar, e = fabs(err_rel(o, f, k, &bar));
                if (k == 0)
                    cairo_move_to(cr, PX(wall_per_minute(o, f, k)), PY(e));
                else
                    cairo_line_to(cr, PX(wall_per_minute(o, f, k)), PY(e));
            }
            cairo_stroke(cr);
            cairo_set_line_width(cr, 1);
            for (int k = 0; k < N_DT; k++) {
                double bar, e = fabs(err_rel(o, f, k, &bar)), x = PX(wall_per_minute(o, f, k));
                cairo_arc(cr, x, PY(e), 2.8, 0, 2 * pi);
                cairo_fill(cr);
                cairo_move_to(cr, x, PY(e + bar));
                cairo_line_to(cr, x, PY(e - bar));
                cairo_stroke(cr);
            }
        }
#undef PX
#undef PY
    }
    cairo_set_font_size(cr, 12);
    for (int f = 0; f < N_SCHEMES; f++) {
        double lx = 20 + f * 230, ly = rows * ph + 18;
        cairo_set_source_rgb(cr, colour[f][0], colour[f][1], colour[f][2]);
        cairo_set_line_width(cr, 2);
        cairo_move_to(cr, lx, ly);
        cairo_line_to(cr, lx + 30, ly);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        snprintf(label, sizeof label, "%s", schemes[f].name);
        cairo_move_to(cr, lx + 36, ly + 4);
        cairo_show_text(cr, label);
    }
    cairo_move_to(cr, 20, rows * ph + 46);
    cairo_show_text(cr, "|relative error| against the joint dt -> 0 fit, +- one standard error; "
                        "each line runs dt = 0.04 ... 0.00125 min from left to right");
    cairo_destroy(cr);
    if (cairo_surface_write_to_png(s, path) != CAIRO_STATUS_SUCCESS)
        fprintf(stderr, "accuracy: cannot write %s\n", path);
    cairo_surface_destroy(s);
}
#endif

int main(int argc, char **argv)
{
    double scale = argc > 1 ? atof(argv[1]) : 1.0;
    const char *png = argc > 2 ? argv[2] : NULL;
    const char *only = getenv("ACCURACY_ONLY"); /* run only the scene of this model name */
    cc_plugin_registry *reg = cc_registry_new(cc_static_plugins);
    int n_obs = 0;
    double t_start = now();
    for (size_t i = 0; i < N_SCENES; i++) {
        const scene_spec *sc = &scenes[i];
        int first = n_obs;
        for (int o = 0; o < sc->n_obs; o++) {
            obs_scene[n_obs] = sc;
            obs_index[n_obs++] = o;
        }
        if (only && !strstr(only, sc->obs_name[0])) continue;
        char path[1024];
        snprintf(path, sizeof path, "%s/models/%s.yaml", CC_SOURCE_DIR, sc->model);
        char *text = read_text(path);
        if (!text) die(path, "cannot read");
        long samples = (long)ceil(scale * (double)sc->samples);
        if (samples < 2) samples = 2;
        double t0 = now();
        for (int form = 0; form < N_SCHEMES; form++)
            for (int k = 0; k < N_DT; k++)
                run_setting(sc, first, form, k, reg, text, path, samples);
        fprintf(stderr, "accuracy: %s: %ld samples per setting, %.1f s\n", sc->obs_name[0], samples,
                now() - t0);
        free(text);
    }
    cc_registry_free(reg);

    printf(
        "# Error against dt (models/MODEL.md §10 observables). err: relative to the dt -> 0 limit\n"
        "# O0 of the joint fit O = O0 + c_f dt^p_f of every scheme f over the %d smallest dt;\n"
        "# +- one standard error (the setting's SEM and the fit's).\n"
        "# wall: seconds of one thread per simulated minute of one sample.\n",
        FIT_POINTS);
    for (int o = 0; o < n_obs; o++) {
        const scene_spec *sc = obs_scene[o];
        if (stats[o][0][0].sim_minutes == 0) continue;
        fits[o] = fit_order(o);
        printf("\n## %s (%s), model %s, %g min, %ld samples per setting\n",
               sc->obs_name[obs_index[o]], sc->obs_unit[obs_index[o]], sc->model, sc->t_end,
               stats[o][0][0].n);
        if (sc->sets[0]) {
            printf("#  ");
            for (int i = 0; sc->sets[i]; i++)
                printf(" --set %s", sc->sets[i]);
            printf("%s\n", sc->kind == SCENE_RELEASE ? " (release at 5 min)" : "");
        }
        printf("%8s  %-14s  %12s  %10s  %16s  %10s\n", "dt", "scheme", "mean", "sem", "err %",
               "wall s/min");
        for (int f = 0; f < N_SCHEMES; f++)
            for (int k = 0; k < N_DT; k++) {
                double m, e, bar;
                mean_sem(&stats[o][f][k], &m, &e);
                double r = err_rel(o, f, k, &bar);
                printf("%8g  %-14s  %12.6g  %10.3g  %7.2f +- %5.2f  %10.3g\n", dts[k],
                       schemes[f].name, m, e, 100 * r, 100 * bar, wall_per_minute(o, f, k));
            }
        for (int f = 0; f < N_SCHEMES; f++) {
            const fit *F = &fits[o];
            /* The cheapest setting from which on the error stays below 1 % by
             * at least its error bar at every smaller dt too: a lucky point
             * of an error that is not monotonic in dt does not count. */
            int cheapest = -1;
            for (int k = N_DT - 1; k >= 0; k--) {
                double bar, r = fabs(err_rel(o, f, k, &bar));
                if (r + bar > 0.01) break;
                cheapest = k;
            }
            if (f == 0)
                printf("fit: O0 = %.6g +- %.2g, chi2/dof = %.2f\n", F->O0, F->O0_sem,
                       F->chi2 / (N_SCHEMES * FIT_POINTS - 1 - 2 * N_SCHEMES));
            printf("  %-14s: error c dt^p with c = %.3g, order p = %.2f; ", schemes[f].name,
                   F->c[f], F->p[f]);
            if (cheapest >= 0)
                printf("cheapest within 1 %%: dt = %g (%.3g s/min)\n", dts[cheapest],
                       wall_per_minute(o, f, cheapest));
            else
                printf("no setting within 1 %% (error bars included)\n");
        }
    }
    printf("\n# total %.0f s\n", now() - t_start);
#ifdef CC_HAVE_CAIRO
    if (png) plot(png, n_obs);
#else
    if (png) fprintf(stderr, "accuracy: built without cairo, no plot\n");
#endif
    return 0;
}
