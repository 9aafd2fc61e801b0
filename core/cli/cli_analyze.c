/* `cellclutch analyze OUT.h5 --what KIND [--json]`: the paper's observables
 * (analyze.h) as a readable table, or as JSON for scripts. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "analyze.h"
#include "cli.h"
#include "cli_table.h"
#include "h5_read.h"
#include "json_writer.h"

enum {
    OPT_WHAT = 256,
    OPT_JSON,
    OPT_INCOMPLETE,
    OPT_TRANSIENT,
    OPT_TIMES,
    OPT_CELLS,
    OPT_V1,
    OPT_T_CYCLE,
    OPT_STALLED,
    OPT_STATIC_SPEED
};

static void analyze_kinds(FILE *out);
static void analyze_observables(FILE *out);

static const cc_cli_option analyze_options_table[] = {
    {"what", OPT_WHAT, "KIND", "the observable (below); required", analyze_kinds},
    {"json", OPT_JSON, NULL, "print one JSON object instead of a table", NULL},
    {"incomplete", OPT_INCOMPLETE, NULL, "also read the output of a run stopped by a signal", NULL},
    {"transient", OPT_TRANSIENT, "MIN", "speed: time left out at the start (default 10 min)", NULL},
    {"times", OPT_TIMES, "N", "com: rows of the table (default 11)", NULL},
    {"cells", OPT_CELLS, "N",
     "traction-profile, tension-profile: cells from each edge (default 12)", NULL},
    {"v1", OPT_V1, "V", "release-wave: single-cell speed for the theories, um/min", NULL},
    {"t-cycle", OPT_T_CYCLE, "T",
     "release-wave, division-wave: cycle time for the division-wave\n"
     "estimate (l0 + T_s/k + 2 L0)/T_cycle, min",
     NULL},
    {"stalled", OPT_STALLED, "MIN",
     "division-wave: a cell counts when it has not protruded for this\n"
     "long before the division (default 2 min)",
     NULL},
    {"static-speed", OPT_STATIC_SPEED, "V",
     "domains: a sample is static when its centre of mass moves slower\n"
     "than V over the last quarter of the run (default 0.5 um/min)",
     NULL},
    {0}};

const cc_cli_spec cc_cli_analyze_spec = {"OUT.h5 --what KIND [--json] [OPTION]...",
                                         "the paper's observables from a run, as a table or JSON",
                                         analyze_options_table,
                                         NULL,
                                         "files",
                                         analyze_observables};

typedef struct analyze_options {
    const char *path, *what;
    int json, incomplete;
    double transient, v1, t_cycle, stalled, static_speed;
    long times, cells;
} analyze_options;

static int parse_number(const char *opt, const char *text, double *out)
{
    char *end;
    double v = text ? strtod(text, &end) : 0;
    if (!text || end == text || *end || !isfinite(v)) {
        fprintf(stderr, "cellclutch analyze: --%s needs a number, got '%s'\n", opt,
                text ? text : "");
        return CC_EXIT_USAGE;
    }
    *out = v;
    return 0;
}

static int parse(int argc, char **argv, analyze_options *o, int *done)
{
    *done = 0;
    *o = (analyze_options){.transient = 10,
                           .v1 = NAN,
                           .t_cycle = NAN,
                           .times = 11,
                           .cells = 12,
                           .stalled = 2,
                           .static_speed = 0.5};
    cc_cli_parser p;
    if (cc_cli_parser_init(&p, "analyze", &cc_cli_analyze_spec, argc, argv) != 0)
        return CC_EXIT_FAILURE;
    const char *next;
    int c;
    while ((c = cc_cli_next(&p, &next)) >= 0) {
        double v = 0;
        const char *a = "";
        for (size_t i = 0; analyze_options_table[i].name; i++)
            if (analyze_options_table[i].id == c) a = analyze_options_table[i].name;
        if (c == OPT_JSON) {
            o->json = 1;
        } else if (c == OPT_INCOMPLETE) {
            o->incomplete = 1;
        } else if (c == OPT_WHAT) {
            o->what = next;
        } else {
            if (parse_number(a, next, &v) != 0) break;
            if (c == OPT_TRANSIENT) o->transient = v;
            if (c == OPT_V1) o->v1 = v;
            if (c == OPT_T_CYCLE) o->t_cycle = v;
            if (c == OPT_STALLED) o->stalled = v;
            if (c == OPT_STATIC_SPEED) o->static_speed = v;
            /* physical quantities: a speed or a cycle time must be positive, a
             * duration or a threshold not negative */
            int positive = c == OPT_V1 || c == OPT_T_CYCLE;
            if ((positive && !(v > 0)) || (!positive && v < 0)) {
                fprintf(stderr, "cellclutch analyze: --%s needs a number %s 0, got '%s'\n", a,
                        positive ? ">" : ">=", next);
                c = CC_CLI_BAD;
                break;
            }
            if ((c == OPT_TIMES || c == OPT_CELLS) && (v < 1 || v != floor(v))) {
                fprintf(stderr, "cellclutch analyze: --%s needs a whole number >= 1\n", a);
                c = CC_CLI_BAD;
                break;
            }
            if (c == OPT_TIMES) o->times = (long)v;
            if (c == OPT_CELLS) o->cells = (long)v;
        }
    }
    int n_operands = p.n_operands;
    char **operands = p.operands;
    cc_cli_parser_free(&p);
    if (c >= 0) return CC_EXIT_USAGE; /* a bad number */
    if (c != CC_CLI_END) {
        *done = 1;
        return cc_cli_stop_code(c);
    }
    if (n_operands > 1)
        return cc_cli_usage_error("analyze", "more than one file ('%s', '%s')", operands[0],
                                  operands[1]);
    if (n_operands == 1) o->path = operands[0];
    if (!o->path || !o->what)
        return cc_cli_usage_error("analyze", "%s",
                                  !o->path ? "no output file given" : "--what KIND is required");
    return 0;
}

/* "1.234 ± 0.056" with '-' for undefined parts. */
static void print_pm(double mean, double err)
{
    if (!isfinite(mean))
        printf("%12s", "-");
    else if (!isfinite(err))
        printf("%12.4g", mean);
    else
        printf("%12.4g ± %-9.3g", mean, err);
}

static void json_stat(cc_json *j, const char *key, cc_stat s)
{
    cc_json_key(j, key);
    cc_json_begin_object(j);
    cc_json_key(j, "n");
    cc_json_long(j, s.n);
    cc_json_key(j, "mean");
    cc_json_double(j, s.mean);
    cc_json_key(j, "sd");
    cc_json_double(j, s.sd);
    cc_json_key(j, "se");
    cc_json_double(j, s.se);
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

static void json_head(cc_json *j, const analyze_options *o, const cc_h5r_info *in)
{
    cc_json_init(j, stdout);
    cc_json_begin_object(j);
    cc_json_key(j, "file");
    cc_json_string(j, o->path);
    cc_json_key(j, "model");
    cc_json_string(j, in->model_name);
    cc_json_key(j, "what");
    cc_json_string(j, o->what);
    cc_json_key(j, "n_samples");
    cc_json_long(j, in->samples);
}

static int json_tail(cc_json *j)
{
    cc_json_end_object(j);
    fputc('\n', stdout);
    return cc_json_failed(j) ? CC_EXIT_FAILURE : CC_EXIT_OK;
}

static int do_speed(cc_h5r *r, const analyze_options *o, cc_error *err)
{
    cc_speed_result res;
    if (cc_analyze_speed(r, o->transient, &res, err) != 0) return CC_EXIT_USAGE;
    const cc_h5r_info *in = cc_h5r_get_info(r);
    int code = CC_EXIT_OK;
    if (o->json) {
        cc_json j;
        json_head(&j, o, in);
        cc_json_key(&j, "transient");
        cc_json_double(&j, res.transient);
        json_stat(&j, "v1", res.v1_stat);
        json_stat(&j, "t_cycle", res.t_cycle_stat);
        json_array(&j, "v1_per_sample", res.v1, (size_t)res.n_samples);
        json_array(&j, "t_cycle_per_sample", res.t_cycle, (size_t)res.n_samples);
        code = json_tail(&j);
    } else {
        printf("%s: speed after a %g min transient, %ld sample(s)%s\n", shown_name(in),
               res.transient, res.n_samples,
               in->n_cells > 1 ? " (centre of mass of the cluster)" : "");
        printf("  %-24s %12s\n", "", "mean ± SE");
        printf("  %-24s", "v1 (um/min)");
        print_pm(res.v1_stat.mean, res.v1_stat.se);
        printf("\n  %-24s", "T_cycle (min)");
        print_pm(res.t_cycle_stat.mean, res.t_cycle_stat.se);
        printf("\n");
    }
    cc_speed_result_free(&res);
    return code;
}

static int do_com(cc_h5r *r, const analyze_options *o, cc_error *err)
{
    cc_com_result res;
    if (cc_analyze_com(r, &res, err) != 0) return CC_EXIT_USAGE;
    const cc_h5r_info *in = cc_h5r_get_info(r);
    size_t rows = (size_t)o->times;
    if (rows > res.n_frames) rows = res.n_frames;
    int code = CC_EXIT_OK;
    cc_json j;
    if (o->json) {
        json_head(&j, o, in);
        cc_json_key(&j, "rows");
        cc_json_begin_array(&j);
    } else {
        printf("%s: centre-of-mass shift over %ld sample(s)\n", shown_name(in), res.n_samples);
        printf("  %10s %12s %12s %12s %8s\n", "time (min)", "mean (um)", "SD (um)", "width (um)",
               "cells");
    }
    for (size_t i = 0; i < rows; i++) {
        size_t f =
            rows > 1 ? (size_t)llround((double)i * (double)(res.n_frames - 1) / (double)(rows - 1))
                     : res.n_frames - 1;
        if (o->json) {
            cc_json_begin_object(&j);
            cc_json_key(&j, "time");
            cc_json_double(&j, res.time[f]);
            cc_json_key(&j, "mean");
            cc_json_double(&j, res.mean[f]);
            cc_json_key(&j, "sd");
            cc_json_double(&j, res.sd[f]);
            cc_json_key(&j, "width");
            cc_json_double(&j, res.width[f]);
            cc_json_key(&j, "width_sd");
            cc_json_double(&j, res.width_sd[f]);
            cc_json_key(&j, "cells");
            cc_json_double(&j, res.cells[f]);
            cc_json_end_object(&j);
        } else {
            printf("  %10.4g %12.4g", res.time[f], res.mean[f]);
            if (isfinite(res.sd[f]))
                printf(" %12.4g", res.sd[f]);
            else
                printf(" %12s", "-");
            printf(" %12.4g %8.4g\n", res.width[f], res.cells[f]);
        }
    }
    if (o->json) {
        cc_json_end_array(&j);
        code = json_tail(&j);
    }
    cc_com_result_free(&res);
    return code;
}

static int do_traction(cc_h5r *r, const analyze_options *o, cc_error *err)
{
    cc_traction_result res;
    if (cc_analyze_traction(r, (size_t)o->cells, &res, err) != 0) return CC_EXIT_USAGE;
    const cc_h5r_info *in = cc_h5r_get_info(r);
    int code = CC_EXIT_OK;
    if (o->json) {
        cc_json j;
        json_head(&j, o, in);
        json_array(&j, "left", res.left, res.n);
        json_array(&j, "left_se", res.left_se, res.n);
        json_array(&j, "left_theory", res.left_theory, res.n);
        json_array(&j, "right", res.right, res.n);
        json_array(&j, "right_se", res.right_se, res.n);
        json_array(&j, "right_theory", res.right_theory, res.n);
        code = json_tail(&j);
    } else {
        printf("%s: mean traction (nN, + = towards +x) over the second half of the run, "
               "%ld sample(s);\n  cell i counted from the edge (0 = outermost); theory: "
               "<tau> = c <f(T)>, T(i) = sum_{i'<i} |tau(i')|\n",
               shown_name(in), res.n_samples);
        printf("  %4s %24s %12s %24s %12s\n", "i", "left edge (± SE)", "theory",
               "right edge (± SE)", "theory");
        for (size_t i = 0; i < res.n; i++) {
            printf("  %4zu ", i);
            print_pm(res.left[i], res.left_se[i]);
            printf(" %12.4g ", res.left_theory[i]);
            print_pm(res.right[i], res.right_se[i]);
            printf(" %12.4g\n", res.right_theory[i]);
        }
    }
    cc_traction_result_free(&res);
    return code;
}

static int do_release(cc_h5r *r, const analyze_options *o, cc_error *err)
{
    cc_release_result res;
    if (cc_analyze_release(r, o->v1, o->t_cycle, &res, err) != 0) return CC_EXIT_USAGE;
    const cc_h5r_info *in = cc_h5r_get_info(r);
    int code = CC_EXIT_OK;
    if (o->json) {
        cc_json j;
        json_head(&j, o, in);
        cc_json_key(&j, "release_time");
        cc_json_double(&j, res.release_time);
        cc_json_key(&j, "spacing");
        cc_json_double(&j, res.spacing);
        json_stat(&j, "speed", res.speed_stat);
        json_array(&j, "speed_per_sample", res.speed, (size_t)res.n_samples);
        json_array(&j, "speed_left", res.speed_left, (size_t)res.n_samples);
        json_array(&j, "speed_right", res.speed_right, (size_t)res.n_samples);
        json_array(&j, "activation_mean", res.activation_mean, res.n_cells);
        cc_json_key(&j, "v1");
        cc_json_double(&j, res.v1);
        cc_json_key(&j, "naive_theory");
        cc_json_double(&j, res.naive);
        cc_json_key(&j, "better_theory");
        cc_json_double(&j, res.better);
        cc_json_key(&j, "t_cycle");
        cc_json_double(&j, res.t_cycle);
        cc_json_key(&j, "division_wave_estimate");
        cc_json_double(&j, res.division_wave);
        code = json_tail(&j);
    } else {
        printf("%s: release wave after the wall release at t = %g min, %ld sample(s), initial "
               "spacing %.4g um\n",
               shown_name(in), res.release_time, res.n_samples, res.spacing);
        printf("  %-34s", "measured speed (um/min, ± SE)");
        print_pm(res.speed_stat.mean, res.speed_stat.se);
        printf("\n");
        if (isfinite(res.v1))
            printf("  %-34s%12.4g\n  %-34s%12.4g\n", "naive theory (um/min)", res.naive,
                   "better theory (um/min)", res.better);
        else
            printf("  theories: give --v1 (from `analyze SINGLE.h5 --what speed`)\n");
        if (isfinite(res.t_cycle))
            printf("  %-34s%12.4g\n", "division-wave estimate (um/min)", res.division_wave);
        printf("  mean activation time after release (min), cell 0 ... %zu:\n   ",
               res.n_cells ? res.n_cells - 1 : 0);
        for (size_t i = 0; i < res.n_cells; i++)
            printf(" %.3g%s", res.activation_mean[i],
                   (i + 1) % 10 == 0 && i + 1 < res.n_cells ? "\n   " : "");
        printf("\n");
    }
    cc_release_result_free(&res);
    return code;
}

static int do_domains(cc_h5r *r, const analyze_options *o, cc_error *err)
{
    cc_domains_result res;
    if (cc_analyze_domains_at(r, o->static_speed, &res, err) != 0) return CC_EXIT_USAGE;
    const cc_h5r_info *in = cc_h5r_get_info(r);
    int code = CC_EXIT_OK;
    if (o->json) {
        cc_json j;
        json_head(&j, o, in);
        json_stat(&j, "left_portion", res.portion_stat);
        json_array(&j, "left_portion_per_sample", res.portion, (size_t)res.n_samples);
        cc_json_key(&j, "sorted");
        cc_json_long(&j, res.n_sorted);
        cc_json_key(&j, "histogram");
        cc_json_begin_array(&j);
        for (int b = 0; b < 10; b++)
            cc_json_long(&j, res.histogram[b]);
        cc_json_end_array(&j);
        cc_json_key(&j, "static_speed");
        cc_json_double(&j, res.static_speed);
        cc_json_key(&j, "static");
        cc_json_long(&j, res.n_static);
        json_array(&j, "com_speed_per_sample", res.com_speed, (size_t)res.n_samples);
        json_array(&j, "last_flip_per_sample", res.last_flip, (size_t)res.n_samples);
        cc_json_key(&j, "sorted_per_sample");
        cc_json_begin_array(&j);
        for (long k = 0; k < res.n_samples; k++)
            cc_json_long(&j, res.sorted[k]);
        cc_json_end_array(&j);
        json_stat(&j, "last_flip", res.last_flip_stat);
        code = json_tail(&j);
    } else {
        printf("%s: portion of cells in the left-polarity domain at the end, %ld sample(s)\n",
               shown_name(in), res.n_samples);
        printf("  %-28s", "left portion (mean ± SD)");
        print_pm(res.portion_stat.mean, res.portion_stat.sd);
        printf("\n  %-28s%12ld of %ld\n", "one domain wall (sorted)", res.n_sorted, res.n_samples);
        printf("  %-28s%12ld of %ld (|com speed| < %g um/min over the last quarter)\n", "static",
               res.n_static, res.n_samples, res.static_speed);
        printf("  %-28s", "last flip (min, mean ± SE)");
        print_pm(res.last_flip_stat.mean, res.last_flip_stat.se);
        printf("\n");
        if (res.n_samples <= 10) {
            for (long k = 0; k < res.n_samples; k++)
                printf("  sample %-20ld%12.4g  com speed %8.3g um/min%s\n", k, res.portion[k],
                       res.com_speed[k], res.sorted[k] ? "" : "  (not sorted)");
        } else {
            printf("  histogram:\n");
            for (int b = 0; b < 10; b++)
                printf("    [%.1f, %.1f%c %6ld\n", b / 10.0, (b + 1) / 10.0, b == 9 ? ']' : ')',
                       res.histogram[b]);
        }
    }
    cc_domains_result_free(&res);
    return code;
}

static int do_tension(cc_h5r *r, const analyze_options *o, cc_error *err)
{
    cc_tension_result res;
    if (cc_analyze_tension_profile(r, (size_t)o->cells, &res, err) != 0) return CC_EXIT_USAGE;
    const cc_h5r_info *in = cc_h5r_get_info(r);
    int code = CC_EXIT_OK;
    if (o->json) {
        cc_json j;
        json_head(&j, o, in);
        json_array(&j, "left", res.left, res.n);
        json_array(&j, "left_se", res.left_se, res.n);
        json_array(&j, "right", res.right, res.n);
        json_array(&j, "right_se", res.right_se, res.n);
        json_array(&j, "spring_left", res.spring_left, res.n ? res.n - 1 : 0);
        json_array(&j, "spring_right", res.spring_right, res.n ? res.n - 1 : 0);
        json_stat(&j, "mean_tension", res.mean_stat);
        json_array(&j, "mean_tension_per_sample", res.mean_per_sample, (size_t)res.n_samples);
        cc_json_key(&j, "peak");
        cc_json_double(&j, res.peak);
        cc_json_key(&j, "rise");
        cc_json_long(&j, res.rise);
        code = json_tail(&j);
    } else {
        printf("%s: mean midpoint tension T and spring tension (nN) over the second half of "
               "the run, %ld sample(s);\n  cell i counted from the edge (0 = outermost), spring "
               "i the i-th from the edge\n",
               shown_name(in), res.n_samples);
        printf("  %4s %24s %24s %10s %10s\n", "i", "T left (± SE)", "T right (± SE)", "spring L",
               "spring R");
        for (size_t i = 0; i < res.n; i++) {
            printf("  %4zu ", i);
            print_pm(res.left[i], res.left_se[i]);
            printf(" ");
            print_pm(res.right[i], res.right_se[i]);
            printf(" %10.4g %10.4g\n", res.spring_left[i], res.spring_right[i]);
        }
        printf("  %-34s", "mean T over all cells (± SE)");
        print_pm(res.mean_stat.mean, res.mean_stat.se);
        printf("\n  %-34s%12.4g\n  %-34s%12ld\n", "peak of the edge-averaged profile", res.peak,
               "rise: cells to 90% of the peak", res.rise);
    }
    cc_tension_result_free(&res);
    return code;
}

static int do_division_wave(cc_h5r *r, const analyze_options *o, cc_error *err)
{
    cc_division_wave_result res;
    if (cc_analyze_division_wave(r, o->stalled, o->t_cycle, &res, err) != 0) return CC_EXIT_USAGE;
    const cc_h5r_info *in = cc_h5r_get_info(r);
    int code = CC_EXIT_OK;
    if (o->json) {
        cc_json j;
        json_head(&j, o, in);
        cc_json_key(&j, "stalled");
        cc_json_double(&j, res.stalled);
        cc_json_key(&j, "divisions");
        cc_json_long(&j, res.n_divisions);
        cc_json_key(&j, "fits");
        cc_json_long(&j, res.n_fits);
        json_stat(&j, "speed", res.speed_stat);
        json_array(&j, "fit_speed", res.fit_speed, (size_t)res.n_fits);
        cc_json_key(&j, "t_cycle");
        cc_json_double(&j, res.t_cycle);
        cc_json_key(&j, "estimate");
        cc_json_double(&j, res.estimate);
        code = json_tail(&j);
    } else {
        printf("%s: division waves, %ld sample(s), %ld division(s), %ld fit(s) of distance "
               "from the mother on activation time\n",
               shown_name(in), res.n_samples, res.n_divisions, res.n_fits);
        printf("  %-44s", "measured speed (um/min, mean ± SE over fits)");
        print_pm(res.speed_stat.mean, res.speed_stat.se);
        printf("\n");
        if (isfinite(res.t_cycle))
            printf("  %-44s%12.4g\n", "estimate (l0 + T_s/k + 2 L0)/T_cycle (um/min)",
                   res.estimate);
        else
            printf("  estimate: give --t-cycle (from `analyze SINGLE.h5 --what speed`)\n");
    }
    cc_division_wave_result_free(&res);
    return code;
}

static int do_ring(cc_h5r *r, const analyze_options *o, cc_error *err)
{
    cc_ring_result res;
    if (cc_analyze_ring(r, &res, err) != 0) return CC_EXIT_USAGE;
    const cc_h5r_info *in = cc_h5r_get_info(r);
    size_t ns = (size_t)res.n_samples;
    int code = CC_EXIT_OK;
    if (o->json) {
        cc_json j;
        json_head(&j, o, in);
        json_array(&j, "close_time", res.close_time, ns);
        json_stat(&j, "order", res.order_stat);
        json_stat(&j, "speed", res.speed_stat);
        json_stat(&j, "abs_speed", res.abs_speed_stat);
        json_stat(&j, "spring_tension", res.spring_stat);
        json_stat(&j, "tension", res.tension_stat);
        json_stat(&j, "reversal_time", res.reversal_stat);
        json_array(&j, "order_per_sample", res.order, ns);
        json_array(&j, "speed_per_sample", res.speed, ns);
        json_array(&j, "reversal_per_sample", res.reversal, ns);
        cc_json_key(&j, "direction_agrees");
        cc_json_long(&j, res.n_agree);
        cc_json_key(&j, "flips_after_closure");
        cc_json_begin_array(&j);
        for (size_t k = 0; k < ns; k++)
            cc_json_long(&j, res.flips[k]);
        cc_json_end_array(&j);
        code = json_tail(&j);
    } else {
        printf("%s: after the ring closure (t = %g min in sample 0), %ld sample(s); "
               "statistics over the last half of the frames after closure\n",
               shown_name(in), ns ? res.close_time[0] : NAN, res.n_samples);
        printf("  %-42s", "polarity order |<p>| (± SE)");
        print_pm(res.order_stat.mean, res.order_stat.se);
        printf("\n  %-42s", "rotation speed, d(com)/dt (um/min, ± SE)");
        print_pm(res.speed_stat.mean, res.speed_stat.se);
        printf("\n  %-42s", "|rotation speed| (um/min, ± SE)");
        print_pm(res.abs_speed_stat.mean, res.abs_speed_stat.se);
        printf("\n  %-42s%8ld of %ld\n", "rotation along the mean polarity", res.n_agree,
               res.n_samples);
        printf("  %-42s", "mean spring tension (nN, ± SE)");
        print_pm(res.spring_stat.mean, res.spring_stat.se);
        printf("\n  %-42s", "mean midpoint tension (nN, ± SE)");
        print_pm(res.tension_stat.mean, res.tension_stat.se);
        printf("\n  %-42s", "reversal time to |<p>| >= 0.9 (min, ± SE)");
        print_pm(res.reversal_stat.mean, res.reversal_stat.se);
        printf("\n");
    }
    cc_ring_result_free(&res);
    return code;
}

/* The table or JSON reached standard output (a full disk, a closed pipe or
 * /dev/full is a failure, exit 1); code otherwise. */
static int stdout_flushed(int code)
{
    if (fflush(stdout) == 0 && !ferror(stdout)) return code;
    fprintf(stderr, "cellclutch analyze: cannot write to standard output: %s\n", strerror(errno));
    return CC_EXIT_FAILURE;
}

/* The observables: the name --what takes, the analysis and its help (the
 * usage, the dispatch and the errors all come from here). */
typedef struct observable {
    const char *name;
    int (*run)(cc_h5r *r, const analyze_options *o, cc_error *err);
    const char *help;
} observable;

static const observable observables[] = {
    {"speed", do_speed, "v1 and T_cycle, per sample and mean \xc2\xb1 SE (--transient)"},
    {"com", do_com, "centre-of-mass shift against time, mean and SD; width, cells (--times)"},
    {"traction-profile", do_traction,
     "traction of the i-th cell from each edge, with the Fig 2g theory (--cells)"},
    {"release-wave", do_release, "activation wave after a wall release (--v1, --t-cycle)"},
    {"domains", do_domains, "polarity domains at the end; static or moving (--static-speed)"},
    {"tension-profile", do_tension, "midpoint and spring tension from each edge (--cells)"},
    {"division-wave", do_division_wave, "activation after divisions (--stalled, --t-cycle)"},
    {"ring", do_ring, "order, rotation and tension after a ring closes"},
};
enum { N_OBSERVABLES = sizeof observables / sizeof observables[0] };

static void analyze_kinds(FILE *out)
{
    for (size_t i = 0; i < N_OBSERVABLES; i++)
        fprintf(out, "%s%s", i ? " " : "", observables[i].name);
}

static void analyze_observables(FILE *out)
{
    fprintf(out, "KIND:\n");
    for (size_t i = 0; i < N_OBSERVABLES; i++)
        fprintf(out, "  %-17s %s\n", observables[i].name, observables[i].help);
}

/* The row named what, or NULL with the message printed. */
static const observable *find_observable(const char *what)
{
    const char *names[N_OBSERVABLES];
    for (size_t i = 0; i < N_OBSERVABLES; i++) {
        if (!strcmp(what, observables[i].name)) return &observables[i];
        names[i] = observables[i].name;
    }
    const char *near = cc_cli_suggest(what, names, N_OBSERVABLES);
    fprintf(stderr, "cellclutch analyze: unknown --what '%s'; ", what);
    if (near) fprintf(stderr, "did you mean '%s'? ", near);
    fprintf(stderr, "expected one of ");
    for (size_t i = 0; i < N_OBSERVABLES; i++)
        fprintf(stderr, "%s%s", i ? ", " : "", names[i]);
    fputc('\n', stderr);
    return NULL;
}

int cc_cli_analyze(int argc, char **argv)
{
    analyze_options o;
    int done;
    int code = parse(argc, argv, &o, &done);
    if (code || done) return code;
    const observable *what = find_observable(o.what);
    if (!what) return CC_EXIT_USAGE;
    cc_error err = {{0}};
    cc_h5r *r = cc_h5r_open_ex(o.path, o.incomplete, &err);
    if (!r) {
        /* a file that is missing, unreadable or no valid output is bad input */
        fprintf(stderr, "cellclutch analyze: %s\n", err.message);
        return CC_EXIT_USAGE;
    }
    if (cc_h5r_get_info(r)->interrupted)
        fprintf(stderr,
                "cellclutch analyze: warning: %s is the incomplete output of a run stopped by "
                "signal %d; its last samples end early\n",
                o.path, cc_h5r_get_info(r)->signal);
    code = what->run(r, &o, &err);
    if (code != CC_EXIT_OK && err.message[0])
        fprintf(stderr, "cellclutch analyze: %s\n", err.message);
    cc_h5r_close(r);
    return stdout_flushed(code);
}
