/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The observables' table and writers (observables.h). */
#include "observables.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analyze.h"
#include "overview.h"
#include "substrate.h"

void cc_analyze_options_init(cc_analyze_options *o)
{
    *o = (cc_analyze_options){.transient = 10,
                              .v1 = NAN,
                              .t_cycle = NAN,
                              .stalled = 2,
                              .static_speed = 0.5,
                              .times = 11,
                              .cells = 12};
}

/* "1.234 ± 0.056" with '-' for undefined parts. */
static void print_pm(FILE *out, double mean, double err)
{
    if (!isfinite(mean))
        fprintf(out, "%12s", "-");
    else if (!isfinite(err))
        fprintf(out, "%12.4g", mean);
    else
        fprintf(out, "%12.4g ± %-9.3g", mean, err);
}

static void json_number(cc_json *j, const char *key, double v)
{
    cc_json_key(j, key);
    cc_json_double(j, v);
}

static void json_whole(cc_json *j, const char *key, long long v)
{
    cc_json_key(j, key);
    cc_json_long(j, v);
}

static void json_stat(cc_json *j, const char *key, cc_stat s)
{
    cc_json_key(j, key);
    cc_json_begin_object(j);
    json_whole(j, "n", s.n);
    json_number(j, "mean", s.mean);
    json_number(j, "sd", s.sd);
    json_number(j, "se", s.se);
    cc_json_end_object(j);
}

static void json_array(cc_json *j, const char *key, const double *v, size_t n)
{
    cc_json_key(j, key);
    cc_json_begin_array(j);
    for (size_t i = 0; i < n; i++)
        cc_json_double(j, v[i]);
    cc_json_end_array(j);
}

/* The model's name for the table: a control character (which a hostile
 * file could use to drive the terminal) shown as '?'. */
static const char *shown_name(const cc_h5r_info *in)
{
    static char name[sizeof in->model_name];
    size_t i = 0;
    for (; in->model_name[i] && i + 1 < sizeof name; i++) {
        unsigned char c = (unsigned char)in->model_name[i];
        name[i] = c < 0x20 || c == 0x7f ? '?' : (char)c;
    }
    name[i] = '\0';
    return name;
}

static int speed(cc_h5r *r, const cc_analyze_options *o, cc_json *j, FILE *out, cc_error *err)
{
    cc_speed_result res;
    if (cc_analyze_speed(r, o->transient, &res, err) != 0) return CC_ANALYZE_BAD_INPUT;
    const cc_h5r_info *in = cc_h5r_get_info(r);
    if (j) {
        json_number(j, "transient", res.transient);
        json_stat(j, "v1", res.v1_stat);
        json_stat(j, "t_cycle", res.t_cycle_stat);
        json_array(j, "v1_per_sample", res.v1, (size_t)res.n_samples);
        json_array(j, "t_cycle_per_sample", res.t_cycle, (size_t)res.n_samples);
    } else {
        fprintf(out, "%s: speed after a %g min transient, %ld sample(s)%s\n", shown_name(in),
                res.transient, res.n_samples,
                in->n_cells > 1 ? " (centre of mass of the cluster)" : "");
        fprintf(out, "  %-24s %12s\n", "", "mean ± SE");
        fprintf(out, "  %-24s", "v1 (um/min)");
        print_pm(out, res.v1_stat.mean, res.v1_stat.se);
        fprintf(out, "\n  %-24s", "T_cycle (min)");
        print_pm(out, res.t_cycle_stat.mean, res.t_cycle_stat.se);
        fprintf(out, "\n");
    }
    cc_speed_result_free(&res);
    return 0;
}

static int com(cc_h5r *r, const cc_analyze_options *o, cc_json *j, FILE *out, cc_error *err)
{
    cc_com_result res;
    if (cc_analyze_com(r, &res, err) != 0) return CC_ANALYZE_BAD_INPUT;
    const cc_h5r_info *in = cc_h5r_get_info(r);
    size_t rows = o->times > 0 ? (size_t)o->times : res.n_frames; /* 0: every frame */
    if (rows > res.n_frames) rows = res.n_frames;
    if (j) {
        cc_json_key(j, "rows");
        cc_json_begin_array(j);
    } else {
        fprintf(out, "%s: centre-of-mass shift over %ld sample(s)\n", shown_name(in),
                res.n_samples);
        fprintf(out, "  %10s %12s %12s %12s %8s\n", "time (min)", "mean (um)", "SD (um)",
                "width (um)", "cells");
    }
    for (size_t i = 0; i < rows; i++) {
        size_t f =
            rows > 1 ? (size_t)llround((double)i * (double)(res.n_frames - 1) / (double)(rows - 1))
                     : res.n_frames - 1;
        if (j) {
            cc_json_begin_object(j);
            json_number(j, "time", res.time[f]);
            json_number(j, "mean", res.mean[f]);
            json_number(j, "sd", res.sd[f]);
            json_number(j, "width", res.width[f]);
            json_number(j, "width_sd", res.width_sd[f]);
            json_number(j, "cells", res.cells[f]);
            cc_json_end_object(j);
        } else {
            fprintf(out, "  %10.4g %12.4g", res.time[f], res.mean[f]);
            if (isfinite(res.sd[f]))
                fprintf(out, " %12.4g", res.sd[f]);
            else
                fprintf(out, " %12s", "-");
            fprintf(out, " %12.4g %8.4g\n", res.width[f], res.cells[f]);
        }
    }
    if (j) {
        cc_json_end_array(j);
    }
    cc_com_result_free(&res);
    return 0;
}

static int traction(cc_h5r *r, const cc_analyze_options *o, cc_json *j, FILE *out, cc_error *err)
{
    cc_traction_result res;
    if (cc_analyze_traction(r, (size_t)o->cells, &res, err) != 0) return CC_ANALYZE_BAD_INPUT;
    const cc_h5r_info *in = cc_h5r_get_info(r);
    if (j) {
        json_array(j, "left", res.left, res.n);
        json_array(j, "left_se", res.left_se, res.n);
        json_array(j, "left_theory", res.left_theory, res.n);
        json_array(j, "right", res.right, res.n);
        json_array(j, "right_se", res.right_se, res.n);
        json_array(j, "right_theory", res.right_theory, res.n);
    } else {
        fprintf(out,
                "%s: mean traction (nN, + = towards +x) over the second half of the run, "
                "%ld sample(s);\n  cell i counted from the edge (0 = outermost); theory: "
                "<tau> = c <f(T)>, T(i) = sum_{i'<i} |tau(i')|\n",
                shown_name(in), res.n_samples);
        fprintf(out, "  %4s %24s %12s %24s %12s\n", "i", "left edge (± SE)", "theory",
                "right edge (± SE)", "theory");
        for (size_t i = 0; i < res.n; i++) {
            fprintf(out, "  %4zu ", i);
            print_pm(out, res.left[i], res.left_se[i]);
            fprintf(out, " %12.4g ", res.left_theory[i]);
            print_pm(out, res.right[i], res.right_se[i]);
            fprintf(out, " %12.4g\n", res.right_theory[i]);
        }
    }
    cc_traction_result_free(&res);
    return 0;
}

static int release(cc_h5r *r, const cc_analyze_options *o, cc_json *j, FILE *out, cc_error *err)
{
    cc_release_result res;
    if (cc_analyze_release(r, o->v1, o->t_cycle, &res, err) != 0) return CC_ANALYZE_BAD_INPUT;
    const cc_h5r_info *in = cc_h5r_get_info(r);
    if (j) {
        json_number(j, "release_time", res.release_time);
        json_number(j, "spacing", res.spacing);
        json_stat(j, "speed", res.speed_stat);
        json_array(j, "speed_per_sample", res.speed, (size_t)res.n_samples);
        json_array(j, "speed_left", res.speed_left, (size_t)res.n_samples);
        json_array(j, "speed_right", res.speed_right, (size_t)res.n_samples);
        json_array(j, "activation_mean", res.activation_mean, res.n_cells);
        json_number(j, "v1", res.v1);
        json_number(j, "naive_theory", res.naive);
        json_number(j, "better_theory", res.better);
        json_number(j, "t_cycle", res.t_cycle);
        json_number(j, "division_wave_estimate", res.division_wave);
    } else {
        fprintf(out,
                "%s: release wave after the wall release at t = %g min, %ld sample(s), initial "
                "spacing %.4g um\n",
                shown_name(in), res.release_time, res.n_samples, res.spacing);
        fprintf(out, "  %-34s", "measured speed (um/min, ± SE)");
        print_pm(out, res.speed_stat.mean, res.speed_stat.se);
        fprintf(out, "\n");
        if (isfinite(res.v1))
            fprintf(out, "  %-34s%12.4g\n  %-34s%12.4g\n", "naive theory (um/min)", res.naive,
                    "better theory (um/min)", res.better);
        else
            fprintf(out, "  theories: give --v1 (from `analyze SINGLE.h5 --what speed`)\n");
        if (isfinite(res.t_cycle))
            fprintf(out, "  %-34s%12.4g\n", "division-wave estimate (um/min)", res.division_wave);
        fprintf(out, "  mean activation time after release (min), cell 0 ... %zu:\n   ",
                res.n_cells ? res.n_cells - 1 : 0);
        for (size_t i = 0; i < res.n_cells; i++)
            fprintf(out, " %.3g%s", res.activation_mean[i],
                    (i + 1) % 10 == 0 && i + 1 < res.n_cells ? "\n   " : "");
        fprintf(out, "\n");
    }
    cc_release_result_free(&res);
    return 0;
}

static int domains(cc_h5r *r, const cc_analyze_options *o, cc_json *j, FILE *out, cc_error *err)
{
    cc_domains_result res;
    if (cc_analyze_domains_at(r, o->static_speed, &res, err) != 0) return CC_ANALYZE_BAD_INPUT;
    const cc_h5r_info *in = cc_h5r_get_info(r);
    if (j) {
        json_stat(j, "left_portion", res.portion_stat);
        json_array(j, "left_portion_per_sample", res.portion, (size_t)res.n_samples);
        json_whole(j, "sorted", res.n_sorted);
        cc_json_key(j, "histogram");
        cc_json_begin_array(j);
        for (int b = 0; b < 10; b++)
            cc_json_long(j, res.histogram[b]);
        cc_json_end_array(j);
        json_number(j, "static_speed", res.static_speed);
        json_whole(j, "static", res.n_static);
        json_array(j, "com_speed_per_sample", res.com_speed, (size_t)res.n_samples);
        json_array(j, "last_flip_per_sample", res.last_flip, (size_t)res.n_samples);
        cc_json_key(j, "sorted_per_sample");
        cc_json_begin_array(j);
        for (long k = 0; k < res.n_samples; k++)
            cc_json_long(j, res.sorted[k]);
        cc_json_end_array(j);
        json_stat(j, "last_flip", res.last_flip_stat);
    } else {
        fprintf(out, "%s: portion of cells in the left-polarity domain at the end, %ld sample(s)\n",
                shown_name(in), res.n_samples);
        fprintf(out, "  %-28s", "left portion (mean ± SD)");
        print_pm(out, res.portion_stat.mean, res.portion_stat.sd);
        fprintf(out, "\n  %-28s%12ld of %ld\n", "one domain wall (sorted)", res.n_sorted,
                res.n_samples);
        fprintf(out, "  %-28s%12ld of %ld (|com speed| < %g um/min over the last quarter)\n",
                "static", res.n_static, res.n_samples, res.static_speed);
        fprintf(out, "  %-28s", "last flip (min, mean ± SE)");
        print_pm(out, res.last_flip_stat.mean, res.last_flip_stat.se);
        fprintf(out, "\n");
        if (res.n_samples <= 10) {
            for (long k = 0; k < res.n_samples; k++)
                fprintf(out, "  sample %-20ld%12.4g  com speed %8.3g um/min%s\n", k, res.portion[k],
                        res.com_speed[k], res.sorted[k] ? "" : "  (not sorted)");
        } else {
            fprintf(out, "  histogram:\n");
            for (int b = 0; b < 10; b++)
                fprintf(out, "    [%.1f, %.1f%c %6ld\n", b / 10.0, (b + 1) / 10.0,
                        b == 9 ? ']' : ')', res.histogram[b]);
        }
    }
    cc_domains_result_free(&res);
    return 0;
}

static int tension(cc_h5r *r, const cc_analyze_options *o, cc_json *j, FILE *out, cc_error *err)
{
    cc_tension_result res;
    if (cc_analyze_tension_profile(r, (size_t)o->cells, &res, err) != 0)
        return CC_ANALYZE_BAD_INPUT;
    const cc_h5r_info *in = cc_h5r_get_info(r);
    if (j) {
        json_array(j, "left", res.left, res.n);
        json_array(j, "left_se", res.left_se, res.n);
        json_array(j, "right", res.right, res.n);
        json_array(j, "right_se", res.right_se, res.n);
        json_array(j, "spring_left", res.spring_left, res.n ? res.n - 1 : 0);
        json_array(j, "spring_right", res.spring_right, res.n ? res.n - 1 : 0);
        json_stat(j, "mean_tension", res.mean_stat);
        json_array(j, "mean_tension_per_sample", res.mean_per_sample, (size_t)res.n_samples);
        json_number(j, "peak", res.peak);
        json_whole(j, "rise", res.rise);
    } else {
        fprintf(out,
                "%s: mean midpoint tension T and spring tension (nN) over the second half of "
                "the run, %ld sample(s);\n  cell i counted from the edge (0 = outermost), spring "
                "i the i-th from the edge\n",
                shown_name(in), res.n_samples);
        fprintf(out, "  %4s %24s %24s %10s %10s\n", "i", "T left (± SE)", "T right (± SE)",
                "spring L", "spring R");
        for (size_t i = 0; i < res.n; i++) {
            fprintf(out, "  %4zu ", i);
            print_pm(out, res.left[i], res.left_se[i]);
            fprintf(out, " ");
            print_pm(out, res.right[i], res.right_se[i]);
            fprintf(out, " %10.4g %10.4g\n", res.spring_left[i], res.spring_right[i]);
        }
        fprintf(out, "  %-34s", "mean T over all cells (± SE)");
        print_pm(out, res.mean_stat.mean, res.mean_stat.se);
        fprintf(out, "\n  %-34s%12.4g\n  %-34s%12ld\n", "peak of the edge-averaged profile",
                res.peak, "rise: cells to 90% of the peak", res.rise);
    }
    cc_tension_result_free(&res);
    return 0;
}

static int division_wave(cc_h5r *r, const cc_analyze_options *o, cc_json *j, FILE *out,
                         cc_error *err)
{
    cc_division_wave_result res;
    if (cc_analyze_division_wave(r, o->stalled, o->t_cycle, &res, err) != 0)
        return CC_ANALYZE_BAD_INPUT;
    const cc_h5r_info *in = cc_h5r_get_info(r);
    if (j) {
        json_number(j, "stalled", res.stalled);
        json_whole(j, "divisions", res.n_divisions);
        json_whole(j, "fits", res.n_fits);
        json_stat(j, "speed", res.speed_stat);
        json_array(j, "fit_speed", res.fit_speed, (size_t)res.n_fits);
        json_number(j, "t_cycle", res.t_cycle);
        json_number(j, "estimate", res.estimate);
    } else {
        fprintf(out,
                "%s: division waves, %ld sample(s), %ld division(s), %ld fit(s) of distance "
                "from the mother on activation time\n",
                shown_name(in), res.n_samples, res.n_divisions, res.n_fits);
        fprintf(out, "  %-44s", "measured speed (um/min, mean ± SE over fits)");
        print_pm(out, res.speed_stat.mean, res.speed_stat.se);
        fprintf(out, "\n");
        if (isfinite(res.t_cycle))
            fprintf(out, "  %-44s%12.4g\n", "estimate (l0 + T_s/k + 2 L0)/T_cycle (um/min)",
                    res.estimate);
        else
            fprintf(out, "  estimate: give --t-cycle (from `analyze SINGLE.h5 --what speed`)\n");
    }
    cc_division_wave_result_free(&res);
    return 0;
}

static int ring(cc_h5r *r, const cc_analyze_options *o, cc_json *j, FILE *out, cc_error *err)
{
    (void)o;
    cc_ring_result res;
    if (cc_analyze_ring(r, &res, err) != 0) return CC_ANALYZE_BAD_INPUT;
    const cc_h5r_info *in = cc_h5r_get_info(r);
    size_t ns = (size_t)res.n_samples;
    if (j) {
        json_array(j, "close_time", res.close_time, ns);
        json_stat(j, "order", res.order_stat);
        json_stat(j, "speed", res.speed_stat);
        json_stat(j, "abs_speed", res.abs_speed_stat);
        json_stat(j, "spring_tension", res.spring_stat);
        json_stat(j, "tension", res.tension_stat);
        json_stat(j, "reversal_time", res.reversal_stat);
        json_array(j, "order_per_sample", res.order, ns);
        json_array(j, "speed_per_sample", res.speed, ns);
        json_array(j, "reversal_per_sample", res.reversal, ns);
        json_whole(j, "direction_agrees", res.n_agree);
        cc_json_key(j, "flips_after_closure");
        cc_json_begin_array(j);
        for (size_t k = 0; k < ns; k++)
            cc_json_long(j, res.flips[k]);
        cc_json_end_array(j);
    } else {
        fprintf(out,
                "%s: after the ring closure (t = %g min in sample 0), %ld sample(s); "
                "statistics over the last half of the frames after closure\n",
                shown_name(in), ns ? res.close_time[0] : NAN, res.n_samples);
        fprintf(out, "  %-42s", "polarity order |<p>| (± SE)");
        print_pm(out, res.order_stat.mean, res.order_stat.se);
        fprintf(out, "\n  %-42s", "rotation speed, d(com)/dt (um/min, ± SE)");
        print_pm(out, res.speed_stat.mean, res.speed_stat.se);
        fprintf(out, "\n  %-42s", "|rotation speed| (um/min, ± SE)");
        print_pm(out, res.abs_speed_stat.mean, res.abs_speed_stat.se);
        fprintf(out, "\n  %-42s%8ld of %ld\n", "rotation along the mean polarity", res.n_agree,
                res.n_samples);
        fprintf(out, "  %-42s", "mean spring tension (nN, ± SE)");
        print_pm(out, res.spring_stat.mean, res.spring_stat.se);
        fprintf(out, "\n  %-42s", "mean midpoint tension (nN, ± SE)");
        print_pm(out, res.tension_stat.mean, res.tension_stat.se);
        fprintf(out, "\n  %-42s", "reversal time to |<p>| >= 0.9 (min, ± SE)");
        print_pm(out, res.reversal_stat.mean, res.reversal_stat.se);
        fprintf(out, "\n");
    }
    cc_ring_result_free(&res);
    return 0;
}

static int overview(cc_h5r *r, const cc_analyze_options *o, cc_json *j, FILE *out, cc_error *err)
{
    cc_overview_result res;
    if (cc_analyze_overview(r, o->transient, o->static_speed, &res, err) != 0)
        return CC_ANALYZE_BAD_INPUT;
    const cc_h5r_info *in = cc_h5r_get_info(r);
    if (j) {
        json_number(j, "transient", res.transient);
        json_number(j, "static_speed", res.static_speed);
        for (int q = 0; q < CC_OV_COUNT; q++)
            json_stat(j, cc_overview_names[q], res.stat[q]);
        for (int q = 0; q < CC_OV_COUNT; q++) {
            char key[64];
            snprintf(key, sizeof key, "%s_per_sample", cc_overview_names[q]);
            json_array(j, key, res.value[q], (size_t)res.n_samples);
        }
    } else {
        fprintf(out,
                "%s: overview, %ld sample(s); v1 and T_cycle after a %g min transient, static "
                "below %g um/min\n",
                shown_name(in), res.n_samples, res.transient, res.static_speed);
        fprintf(out, "  %-24s %12s %6s\n", "", "mean ± SE", "n");
        for (int q = 0; q < CC_OV_COUNT; q++) {
            char label[64];
            snprintf(label, sizeof label, "%s%s%s%s", cc_overview_names[q],
                     cc_overview_units[q][0] ? " (" : "", cc_overview_units[q],
                     cc_overview_units[q][0] ? ")" : "");
            fprintf(out, "  %-24s", label);
            print_pm(out, res.stat[q].mean, res.stat[q].se);
            fprintf(out, " %6ld\n", res.stat[q].n);
        }
    }
    cc_overview_result_free(&res);
    return 0;
}

static int substrate(cc_h5r *r, const cc_analyze_options *o, cc_json *j, FILE *out, cc_error *err)
{
    (void)o;
    cc_substrate_result res;
    if (cc_analyze_substrate(r, &res, err) != 0) return CC_ANALYZE_BAD_INPUT;
    const cc_h5r_info *in = cc_h5r_get_info(r);
    size_t ns = (size_t)res.n_samples;
    if (j) {
        cc_json_key(j, "window");
        cc_json_string(j, "the second half of each sample's recorded frames");
        json_array(j, "window_start_per_sample", res.window_start, ns);
        cc_json_key(j, "rigid");
        cc_json_bool(j, res.rigid);
        cc_json_key(j, "note");
        if (res.rigid)
            cc_json_string(j, CC_SUBSTRATE_RIGID_NOTE);
        else
            cc_json_null(j);
        for (int q = 0; q < CC_SUB_COUNT; q++)
            json_stat(j, cc_substrate_names[q], res.stat[q]);
        for (int q = 0; q < CC_SUB_COUNT; q++) {
            char key[64];
            snprintf(key, sizeof key, "%s_per_sample", cc_substrate_names[q]);
            json_array(j, key, res.value[q], ns);
        }
    } else if (res.rigid) {
        fprintf(out,
                "%s: %s (cells/substrate_u and cells/strain_energy are 0 in every frame of the "
                "%ld sample(s))\n",
                shown_name(in), CC_SUBSTRATE_RIGID_NOTE, res.n_samples);
    } else {
        fprintf(out,
                "%s: the substrate under the cells over the second half of the recorded frames "
                "(from t = %g min in sample 0), %ld sample(s);\n  u = substrate_u at a cell's "
                "midpoint (+ towards +x), energy = sum of strain_energy over the cells; at an "
                "anchor: anchors/u, F = anchors/force\n",
                shown_name(in), ns ? res.window_start[0] : NAN, res.n_samples);
        fprintf(out, "  %-38s %12s %6s\n", "", "mean \xc2\xb1 SE", "n");
        for (int q = 0; q < CC_SUB_COUNT; q++) {
            char label[96];
            if (res.stat[q].n == 0) continue; /* the anchors' of a file without them */
            snprintf(label, sizeof label, "%s (%s)", cc_substrate_labels[q], cc_substrate_units[q]);
            fprintf(out, "  %-38s", label);
            print_pm(out, res.stat[q].mean, res.stat[q].se);
            fprintf(out, " %6ld\n", res.stat[q].n);
        }
        if (ns <= 10) {
            fprintf(out, "  %6s %11s %11s %11s %11s %11s %11s %11s %11s\n", "sample", "mean |u|",
                    "max |u|", "energy", "u left", "u right", "u middle", "anchor |u|", "anchor E");
            for (size_t k = 0; k < ns; k++) {
                fprintf(out, "  %6zu", k);
                for (int q = 0; q < CC_SUB_COUNT; q++)
                    fprintf(out, " %11.4g", res.value[q][k]);
                fprintf(out, "\n");
            }
        }
    }
    cc_substrate_result_free(&res);
    return 0;
}

/* ---- headlines ------------------------------------------------------------------- */

static void headline(cc_headline *h, const char *name, const char *unit, cc_stat s)
{
    snprintf(h->name, sizeof h->name, "%s", name);
    h->unit = unit;
    h->stat = s;
    h->note = NULL;
}

/* The statistics of a mean that has an SD over n samples. */
static cc_stat stat_sd(double mean, double sd, long n)
{
    cc_stat s = {n, mean, sd, n > 1 && isfinite(sd) ? sd / sqrt((double)n) : NAN};
    return s;
}

static int speed_h(cc_h5r *r, const cc_analyze_options *o, cc_headline *h, cc_error *err)
{
    cc_speed_result res;
    if (cc_analyze_speed(r, o->transient, &res, err) != 0) return CC_ANALYZE_BAD_INPUT;
    headline(&h[0], "v1", "um/min", res.v1_stat);
    headline(&h[1], "T_cycle", "min", res.t_cycle_stat);
    cc_speed_result_free(&res);
    return 2;
}

static int com_h(cc_h5r *r, const cc_analyze_options *o, cc_headline *h, cc_error *err)
{
    (void)o;
    cc_com_result res;
    if (cc_analyze_com(r, &res, err) != 0) return CC_ANALYZE_BAD_INPUT;
    size_t f = res.n_frames - 1;
    headline(&h[0], "com shift at the end", "um", stat_sd(res.mean[f], res.sd[f], res.n_samples));
    headline(&h[1], "width at the end", "um",
             stat_sd(res.width[f], res.width_sd[f], res.n_samples));
    cc_com_result_free(&res);
    return 2;
}

static int traction_h(cc_h5r *r, const cc_analyze_options *o, cc_headline *h, cc_error *err)
{
    cc_traction_result res;
    if (cc_analyze_traction(r, (size_t)o->cells, &res, err) != 0) return CC_ANALYZE_BAD_INPUT;
    int n = 0;
    if (res.n > 0) {
        long ns = res.n_samples;
        cc_stat l = {ns, res.left[0], NAN, res.left_se[0]};
        cc_stat rr = {ns, res.right[0], NAN, res.right_se[0]};
        headline(&h[n++], "traction, left edge cell", "nN", l);
        headline(&h[n++], "traction, right edge cell", "nN", rr);
    }
    cc_traction_result_free(&res);
    return n;
}

static int release_h(cc_h5r *r, const cc_analyze_options *o, cc_headline *h, cc_error *err)
{
    cc_release_result res;
    if (cc_analyze_release(r, o->v1, o->t_cycle, &res, err) != 0) return CC_ANALYZE_BAD_INPUT;
    headline(&h[0], "release-wave speed", "um/min", res.speed_stat);
    cc_release_result_free(&res);
    return 1;
}

static int domains_h(cc_h5r *r, const cc_analyze_options *o, cc_headline *h, cc_error *err)
{
    cc_domains_result res;
    if (cc_analyze_domains_at(r, o->static_speed, &res, err) != 0) return CC_ANALYZE_BAD_INPUT;
    double *st = malloc((size_t)(res.n_samples ? res.n_samples : 1) * sizeof *st);
    if (!st) {
        cc_domains_result_free(&res);
        cc_error_set(err, "out of memory");
        return CC_ANALYZE_BAD_INPUT;
    }
    for (long k = 0; k < res.n_samples; k++)
        st[k] = isfinite(res.com_speed[k]) ? res.is_static[k] : NAN;
    headline(&h[0], "left portion", "", res.portion_stat);
    headline(&h[1], "static (portion of samples)", "", cc_stat_of(st, (size_t)res.n_samples));
    headline(&h[2], "last flip", "min", res.last_flip_stat);
    free(st);
    cc_domains_result_free(&res);
    return 3;
}

static int tension_h(cc_h5r *r, const cc_analyze_options *o, cc_headline *h, cc_error *err)
{
    cc_tension_result res;
    if (cc_analyze_tension_profile(r, (size_t)o->cells, &res, err) != 0)
        return CC_ANALYZE_BAD_INPUT;
    headline(&h[0], "mean midpoint tension", "nN", res.mean_stat);
    cc_tension_result_free(&res);
    return 1;
}

static int division_wave_h(cc_h5r *r, const cc_analyze_options *o, cc_headline *h, cc_error *err)
{
    cc_division_wave_result res;
    if (cc_analyze_division_wave(r, o->stalled, o->t_cycle, &res, err) != 0)
        return CC_ANALYZE_BAD_INPUT;
    headline(&h[0], "division-wave speed (over fits)", "um/min", res.speed_stat);
    cc_division_wave_result_free(&res);
    return 1;
}

static int ring_h(cc_h5r *r, const cc_analyze_options *o, cc_headline *h, cc_error *err)
{
    (void)o;
    cc_ring_result res;
    if (cc_analyze_ring(r, &res, err) != 0) return CC_ANALYZE_BAD_INPUT;
    headline(&h[0], "order |<p>|", "", res.order_stat);
    headline(&h[1], "rotation speed", "um/min", res.speed_stat);
    headline(&h[2], "|rotation speed|", "um/min", res.abs_speed_stat);
    headline(&h[3], "reversal time", "min", res.reversal_stat);
    cc_ring_result_free(&res);
    return 4;
}

static int overview_h(cc_h5r *r, const cc_analyze_options *o, cc_headline *h, cc_error *err)
{
    cc_overview_result res;
    if (cc_analyze_overview(r, o->transient, o->static_speed, &res, err) != 0)
        return CC_ANALYZE_BAD_INPUT;
    for (int q = 0; q < CC_OV_COUNT; q++)
        headline(&h[q], cc_overview_names[q], cc_overview_units[q], res.stat[q]);
    cc_overview_result_free(&res);
    return CC_OV_COUNT;
}

_Static_assert(CC_SUB_COUNT <= CC_MAX_HEADLINES, "a headline for each substrate number");

static int substrate_h(cc_h5r *r, const cc_analyze_options *o, cc_headline *h, cc_error *err)
{
    (void)o;
    cc_substrate_result res;
    if (cc_analyze_substrate(r, &res, err) != 0) return CC_ANALYZE_BAD_INPUT;
    for (int q = 0; q < CC_SUB_COUNT; q++)
        headline(&h[q], cc_substrate_headlines[q], cc_substrate_units[q], res.stat[q]);
    if (res.rigid) h[0].note = CC_SUBSTRATE_RIGID_NOTE;
    cc_substrate_result_free(&res);
    return CC_SUB_COUNT;
}

const cc_observable cc_observables[] = {
    {"speed", speed, speed_h, "v1 and T_cycle, per sample and mean \xc2\xb1 SE (--transient)"},
    {"com", com, com_h, "centre-of-mass shift against time, mean and SD; width, cells (--times)"},
    {"traction-profile", traction, traction_h,
     "traction of the i-th cell from each edge, with the Fig 2g theory (--cells)"},
    {"release-wave", release, release_h, "activation wave after a wall release (--v1, --t-cycle)"},
    {"domains", domains, domains_h,
     "polarity domains at the end; static or moving (--static-speed)"},
    {"tension-profile", tension, tension_h, "midpoint and spring tension from each edge (--cells)"},
    {"division-wave", division_wave, division_wave_h,
     "activation after divisions (--stalled, --t-cycle)"},
    {"ring", ring, ring_h, "order, rotation and tension after a ring closes"},
    {"overview", overview, overview_h,
     "v1, T_cycle, outcome, cells gained, first flip, com shift (the sweep summary's)"},
    {"substrate", substrate, substrate_h,
     "substrate displacement under the cells and its elastic energy, second half"},
};
const size_t cc_n_observables = sizeof cc_observables / sizeof cc_observables[0];

const cc_observable *cc_observable_find(const char *name)
{
    for (size_t i = 0; name && i < cc_n_observables; i++)
        if (!strcmp(name, cc_observables[i].name)) return &cc_observables[i];
    return NULL;
}

int cc_analyze_write(cc_h5r *r, const char *path, const cc_observable *ob,
                     const cc_analyze_options *o, int json, FILE *out, cc_error *err)
{
    const cc_h5r_info *in = cc_h5r_get_info(r);
    if (in->samples == 0) {
        cc_error_set(err, "%s: point %ld holds no samples (its sweep was stopped before it)", path,
                     in->point);
        return CC_ANALYZE_BAD_INPUT;
    }
    if (!json) {
        if (in->point >= 0)
            fprintf(out, "%s, point %ld of %ld: %s\n", path, in->point, in->points, in->sweep);
        return ob->write(r, o, NULL, out, err);
    }
    cc_json j;
    cc_json_init(&j, out);
    cc_json_begin_object(&j);
    cc_json_key(&j, "file");
    cc_json_string(&j, path);
    cc_json_key(&j, "model");
    cc_json_string(&j, in->model_name);
    cc_json_key(&j, "what");
    cc_json_string(&j, ob->name);
    cc_json_key(&j, "n_samples");
    cc_json_long(&j, in->samples);
    cc_json_key(&j, "interrupted");
    cc_json_bool(&j, in->interrupted != 0);
    if (in->point >= 0) {
        json_whole(&j, "point", in->point);
        cc_json_key(&j, "sweep");
        cc_json_string(&j, in->sweep);
    }
    int rc = ob->write(r, o, &j, out, err);
    if (rc != 0) return rc;
    cc_json_end_object(&j);
    fputc('\n', out);
    return cc_json_failed(&j) || ferror(out) ? CC_ANALYZE_OUTPUT_FAILED : 0;
}
