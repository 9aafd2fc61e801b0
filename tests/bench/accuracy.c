/* Systematic error against the time step, for both probability forms.
 *
 * For each observable of tests/bench/ACCURACY.md and each detach_probability
 * form, run the same simulated time at dt = 0.04 ... 0.00125 min (run.steps
 * and every step-counted schedule scaled as 1/dt), with enough independent
 * samples per setting that the standard error of the mean can be shown
 * beside the error. The dt -> 0 limit is the weighted
 * least-squares fit O(dt) = O_0 + c dt^p (p on a grid, O_0 and c linear)
 * of both forms over the four smallest dt, sharing O_0:
 * O_0 is the Richardson-style extrapolation the errors are measured
 * against, p the measured convergence order. Error bars combine the
 * setting's standard error with that of O_0. Wall time is per simulated
 * minute of one sample, one thread.
 *
 * Usage: accuracy [SCALE] [PLOT.png]  (SCALE multiplies every sample count,
 * default 1; a PNG of error against wall time is drawn when cairo was
 * found at build time). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "model.h"
#include "plugin_registry.h"
#include "sim.h"

#ifdef CC_HAVE_CAIRO
#include <cairo.h>
#endif

#define N_DT 6
static const double dts[N_DT] = {0.04, 0.02, 0.01, 0.005, 0.0025, 0.00125};
static const char *const form_names[2] = {"linear", "exact"};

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

#define TRANSIENT      10.0 /* min, before v1 is measured (MODEL.md §10) */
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

static cell_stat stats[N_OBS][2][N_DT];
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

/* Least-squares slope of distance on time (MODEL.md §10). */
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
    char b_dt[64], b_steps[64], b_form[64], b_release[96];
    snprintf(b_dt, sizeof b_dt, "run.dt=%.17g", dt);
    snprintf(b_steps, sizeof b_steps, "run.steps=%ld", steps_for(sc->t_end, dt));
    snprintf(b_form, sizeof b_form, "run.detach_probability=%s", form_names[form]);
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
    double O0, O0_sem, c[2], p[2], chi2;
} fit;

/* Weighted fit of both forms at once, O_f = O0 + c_f dt^p_f, over the
 * FIT_POINTS smallest dt (the asymptotic range: at dt >= 0.02 some
 * observables are not monotonic in dt yet): both forms share the dt -> 0
 * limit (the model of MODEL.md), each has its own error term. A grid over
 * (p_0, p_1), linear least squares for O0, c_0, c_1 at each; the smallest
 * chi^2 wins. */
#define FIT_POINTS 4
#define FIT_FIRST  (N_DT - FIT_POINTS)
static fit fit_order(int o)
{
    fit best = {NAN, NAN, {NAN, NAN}, {NAN, NAN}, HUGE_VAL};
    double y[2][N_DT], w[2][N_DT];
    for (int f = 0; f < 2; f++)
        for (int k = 0; k < N_DT; k++) {
            double m, e;
            mean_sem(&stats[o][f][k], &m, &e);
            double floor_e = 1e-6 * fabs(m) + 1e-300; /* a zero SEM (one value) */
            e = e > floor_e ? e : floor_e;
            y[f][k] = m;
            w[f][k] = 1.0 / (e * e);
        }
    for (double p0 = 0.5; p0 <= 3.0001; p0 += 0.02)
        for (double p1 = 0.5; p1 <= 3.0001; p1 += 0.02) {
            double p[2] = {p0, p1};
            /* Normal equations for (O0, c_0, c_1). */
            double S = 0, Sx[2] = {0, 0}, Sxx[2] = {0, 0}, Sy = 0, Sxy[2] = {0, 0};
            for (int f = 0; f < 2; f++)
                for (int k = FIT_FIRST; k < N_DT; k++) {
                    double x = pow(dts[k], p[f]);
                    S += w[f][k];
                    Sx[f] += w[f][k] * x;
                    Sxx[f] += w[f][k] * x * x;
                    Sy += w[f][k] * y[f][k];
                    Sxy[f] += w[f][k] * x * y[f][k];
                }
            /* Eliminate c_f = (Sxy_f - O0 Sx_f) / Sxx_f. */
            double den = S - Sx[0] * Sx[0] / Sxx[0] - Sx[1] * Sx[1] / Sxx[1];
            double a = (Sy - Sx[0] * Sxy[0] / Sxx[0] - Sx[1] * Sxy[1] / Sxx[1]) / den;
            double c[2] = {(Sxy[0] - a * Sx[0]) / Sxx[0], (Sxy[1] - a * Sx[1]) / Sxx[1]};
            double chi2 = 0;
            for (int f = 0; f < 2; f++)
                for (int k = FIT_FIRST; k < N_DT; k++) {
                    double r = y[f][k] - a - c[f] * pow(dts[k], p[f]);
                    chi2 += w[f][k] * r * r;
                }
            if (chi2 < best.chi2) best = (fit){a, sqrt(1.0 / den), {c[0], c[1]}, {p0, p1}, chi2};
        }
    return best;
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
static void plot(const char *path, int n_obs)
{
    const int W = 900, H = 640, ml = 95, mr = 190, mt = 30, mb = 60;
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
    cairo_t *cr = cairo_create(s);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    double xmin = HUGE_VAL, xmax = 0, ymin = 1e-4, ymax = 1.0;
    for (int o = 0; o < n_obs; o++)
        for (int f = 0; f < 2 && stats[o][0][0].sim_minutes > 0; f++)
            for (int k = 0; k < N_DT; k++) {
                double x = wall_per_minute(o, f, k), bar, e = fabs(err_rel(o, f, k, &bar));
                if (x < xmin) xmin = x;
                if (x > xmax) xmax = x;
                if (e > ymax) ymax = e;
            }
    double lx0 = floor(log10(xmin)), lx1 = ceil(log10(xmax));
    double ly0 = log10(ymin), ly1 = ceil(log10(ymax));
#define PX(v) (ml + (log10(v) - lx0) / (lx1 - lx0) * (W - ml - mr))
#define PY(v) (H - mb - (log10(v) - ly0) / (ly1 - ly0) * (H - mt - mb))
    cairo_set_line_width(cr, 1);
    cairo_select_font_face(cr, "sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 12);
    char label[64];
    for (double e = lx0; e <= lx1 + 1e-9; e++) {
        cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
        cairo_move_to(cr, PX(pow(10, e)), mt);
        cairo_line_to(cr, PX(pow(10, e)), H - mb);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        snprintf(label, sizeof label, "1e%d", (int)e);
        cairo_move_to(cr, PX(pow(10, e)) - 12, H - mb + 18);
        cairo_show_text(cr, label);
    }
    for (double e = ceil(ly0); e <= ly1 + 1e-9; e++) {
        cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
        cairo_move_to(cr, ml, PY(pow(10, e)));
        cairo_line_to(cr, W - mr, PY(pow(10, e)));
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        snprintf(label, sizeof label, "%g%%", 100 * pow(10, e));
        cairo_move_to(cr, 36, PY(pow(10, e)) + 4);
        cairo_show_text(cr, label);
    }
    cairo_set_source_rgb(cr, 0.6, 0, 0); /* the 1 % line */
    double dash[] = {2, 3};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_move_to(cr, ml, PY(0.01));
    cairo_line_to(cr, W - mr, PY(0.01));
    cairo_stroke(cr);
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_rectangle(cr, ml, mt, W - ml - mr, H - mt - mb);
    cairo_stroke(cr);
    cairo_move_to(cr, ml + 120, H - 15);
    cairo_show_text(cr, "wall time per simulated minute of one sample, s (one thread)");
    cairo_save(cr);
    cairo_move_to(cr, 18, H / 2 + 120);
    cairo_rotate(cr, -3.14159265358979323846 / 2);
    cairo_show_text(cr, "|relative error| against the dt -> 0 fit");
    cairo_restore(cr);
    static const double colour[N_OBS][3] = {{0.1, 0.3, 0.8}, {0.0, 0.6, 0.3}, {0.8, 0.2, 0.1},
                                            {0.6, 0.2, 0.7}, {0.9, 0.6, 0.0}, {0.3, 0.3, 0.3}};
    for (int o = 0; o < n_obs; o++)
        for (int f = 0; f < 2 && stats[o][0][0].sim_minutes > 0; f++) {
            cairo_set_source_rgb(cr, colour[o][0], colour[o][1], colour[o][2]);
            double dash2[] = {6, 4};
            cairo_set_dash(cr, f ? dash2 : NULL, f ? 2 : 0, 0);
            cairo_set_line_width(cr, 1.5);
            for (int k = 0; k < N_DT; k++) {
                double bar, e = fabs(err_rel(o, f, k, &bar));
                double x = PX(wall_per_minute(o, f, k)), y = PY(e > ymin ? e : ymin);
                if (k == 0)
                    cairo_move_to(cr, x, y);
                else
                    cairo_line_to(cr, x, y);
            }
            cairo_stroke(cr);
            cairo_set_dash(cr, NULL, 0, 0);
            for (int k = 0; k < N_DT; k++) {
                double bar, e = fabs(err_rel(o, f, k, &bar));
                double x = PX(wall_per_minute(o, f, k)), y = PY(e > ymin ? e : ymin);
                if (f == 0)
                    cairo_arc(cr, x, y, 3.5, 0, 2 * 3.14159265358979323846);
                else
                    cairo_rectangle(cr, x - 3.5, y - 3.5, 7, 7);
                cairo_fill(cr);
                double hi = e + bar, lo = e - bar;
                cairo_set_line_width(cr, 1);
                cairo_move_to(cr, x, PY(hi > ymin ? hi : ymin));
                cairo_line_to(cr, x, PY(lo > ymin ? lo : ymin));
                cairo_stroke(cr);
            }
            double ly = mt + 20 + 22 * (2 * o + f);
            cairo_move_to(cr, W - mr + 15, ly);
            cairo_line_to(cr, W - mr + 45, ly);
            cairo_set_dash(cr, f ? dash2 : NULL, f ? 2 : 0, 0);
            cairo_stroke(cr);
            cairo_set_dash(cr, NULL, 0, 0);
            snprintf(label, sizeof label, "%s, %s", obs_scene[o]->obs_name[obs_index[o]],
                     form_names[f]);
            cairo_move_to(cr, W - mr + 50, ly + 4);
            cairo_show_text(cr, label);
        }
#undef PX
#undef PY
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
        for (int form = 0; form < 2; form++)
            for (int k = 0; k < N_DT; k++)
                run_setting(sc, first, form, k, reg, text, path, samples);
        fprintf(stderr, "accuracy: %s: %ld samples per setting, %.1f s\n", sc->obs_name[0], samples,
                now() - t0);
        free(text);
    }
    cc_registry_free(reg);

    printf("# Error against dt (MODEL.md §10 observables). err: relative to the dt -> 0 limit\n"
           "# O0 of the joint fit O = O0 + c_f dt^p_f of both forms f over the %d smallest dt;\n"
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
        printf("%8s  %-6s  %12s  %10s  %16s  %10s\n", "dt", "form", "mean", "sem", "err %",
               "wall s/min");
        for (int f = 0; f < 2; f++)
            for (int k = 0; k < N_DT; k++) {
                double m, e, bar;
                mean_sem(&stats[o][f][k], &m, &e);
                double r = err_rel(o, f, k, &bar);
                printf("%8g  %-6s  %12.6g  %10.3g  %7.2f +- %5.2f  %10.3g\n", dts[k], form_names[f],
                       m, e, 100 * r, 100 * bar, wall_per_minute(o, f, k));
            }
        for (int f = 0; f < 2; f++) {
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
                       F->chi2 / (2 * FIT_POINTS - 5));
            printf("  %-6s: error c dt^p with c = %.3g, order p = %.2f; ", form_names[f], F->c[f],
                   F->p[f]);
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
