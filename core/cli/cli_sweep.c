/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `cellclutch sweep`: every point of the model's sweep: block times its
 * samples, on every core, optionally one shard of the (point, sample) list
 * (README "Ensembles, sweeps, shards and MPI"). Every point is loaded and validated before anything
 * runs, so a bad sweep value fails at once with its FILE:LINE:COL. */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "ensemble.h"
#include "interrupt.h"
#include "model_load.h"
#include "model_warnings.h"
#include "sweep_observables.h"
#include "output_h5.h"
#include "plugin_registry.h"
#include "run.h"
#include "summary_json.h"
#include "sweep.h"
#include "temp_file.h"
#include "wall_clock.h"
#include "paths.h"

/* Append the lines of `text` not already in *all (points repeat the same
 * warnings and errors about shared keys). */
static void add_unique_lines(char **all, size_t *len, const char *text)
{
    const char *p = text;
    while (*p) {
        const char *nl = strchr(p, '\n');
        size_t n = nl ? (size_t)(nl - p) + 1 : strlen(p);
        int seen = 0;
        for (const char *q = *all; q && *q;) {
            const char *qn = strchr(q, '\n');
            size_t m = qn ? (size_t)(qn - q) + 1 : strlen(q);
            if (m == n && memcmp(p, q, n) == 0) {
                seen = 1;
                break;
            }
            q += m;
        }
        if (!seen) {
            char *grown = realloc(*all, *len + n + 1);
            if (!grown) return;
            memcpy(grown + *len, p, n);
            *len += n;
            grown[*len] = '\0';
            *all = grown;
        }
        p += n;
    }
}

typedef struct sweep_run {
    cc_sweep sw;
    const char *source; /* the model file, or "<embedded>" without one */
    char *text;
    size_t n_points;
    cc_model *models;
    char **values; /* n_points x n_keys flow texts */
    unsigned long long *seeds;
    long *samples;
    cc_job *jobs;
    size_t n_jobs;
    cc_sample_summary *summaries;
} sweep_run;

static void sweep_run_free(sweep_run *r)
{
    for (size_t p = 0; r->models && p < r->n_points; p++)
        cc_model_free(&r->models[p]);
    for (size_t i = 0; r->values && i < r->n_points * r->sw.n_keys; i++)
        free(r->values[i]);
    free(r->models);
    free(r->values);
    free(r->seeds);
    free(r->samples);
    free(r->jobs);
    free(r->summaries);
    free(r->text);
    cc_sweep_free(&r->sw);
}

/* Load every point; 0, or the exit code after printing the diagnostics. */
static int load_points(const cc_cli_options *o, cc_plugin_registry *reg, sweep_run *r, int speak)
{
    cc_diag d = {0};
    /* without a file, the embedded default model, as for `run`: its sweep
     * block then comes from --set (as `run --ablate` gives it) */
    r->source = o->model_path ? o->model_path : "<embedded>";
    r->text =
        o->model_path ? cc_model_read_file(o->model_path, &d) : strdup(cc_model_default_text());
    if (!r->text || cc_sweep_read(&r->sw, r->source, r->text, o->sets, o->n_sets, &d) != 0) {
        if (speak) fputs(cc_diag_text(&d), stderr);
        cc_diag_free(&d);
        return CC_EXIT_USAGE;
    }
    cc_diag_free(&d);
    r->n_points = r->sw.n_points;
    size_t nk = r->sw.n_keys;
    r->models = calloc(r->n_points, sizeof *r->models);
    r->values = calloc(r->n_points * nk + 1, sizeof *r->values);
    r->seeds = calloc(r->n_points, sizeof *r->seeds);
    r->samples = calloc(r->n_points, sizeof *r->samples);
    cc_model_override *ov = calloc(nk + 1, sizeof *ov);
    if (!r->models || !r->values || !r->seeds || !r->samples || !ov) {
        free(ov);
        fprintf(stderr, "cellclutch: out of memory for %zu sweep points\n", r->n_points);
        return CC_EXIT_FAILURE;
    }
    char *messages = NULL;
    size_t len = 0;
    int failed = 0;
    if (!r->sw.present && speak)
        fprintf(stderr, "%s: warning: no sweep: block; running the model as one point\n",
                r->source);
    for (size_t p = 0; p < r->n_points; p++) {
        cc_diag pd = {0};
        cc_sweep_point(&r->sw, p, ov);
        int rc = cc_model_load_text_with(&r->models[p], r->source, r->text, o->sets, o->n_sets, ov,
                                         nk, reg, &pd);
        add_unique_lines(&messages, &len, cc_diag_text(&pd));
        cc_diag_free(&pd);
        if (rc != 0) {
            failed++;
            continue;
        }
        for (size_t k = 0; k < nk; k++) {
            char buf[512];
            cc_ynode_flow(ov[k].value, buf, sizeof buf);
            r->values[p * nk + k] = strdup(buf);
        }
        r->seeds[p] = o->seed_given ? o->seed : r->models[p].seed;
        r->samples[p] = o->samples > 0 ? o->samples : r->models[p].samples;
    }
    free(ov);
    if (messages && speak) fputs(messages, stderr);
    free(messages);
    if (failed) {
        if (speak)
            fprintf(stderr, "cellclutch: %d of %zu sweep point(s) are invalid\n", failed,
                    r->n_points);
        return CC_EXIT_USAGE;
    }
    return 0;
}

/* "params.k=4, params.K=1" for point p, into buf. */
static const char *point_values(const sweep_run *r, size_t p, char *buf, size_t size)
{
    size_t len = 0;
    buf[0] = '\0';
    for (size_t k = 0; k < r->sw.n_keys && len < size; k++) {
        int n = snprintf(buf + len, size - len, "%s%s=%s", k ? ", " : "", r->sw.keys[k],
                         r->values[p * r->sw.n_keys + k] ? r->values[p * r->sw.n_keys + k] : "?");
        if (n < 0) break;
        len += (size_t)n;
    }
    return buf;
}

/* The warnings of settings that are valid but numerically unsound
 * (model_warnings.h), point by point: once at the top the count of points
 * that have any, then each such point with its values and its warnings.
 * Returns that count. */
static size_t point_warnings(const char *source, const sweep_run *r, FILE *out)
{
    size_t flagged = 0;
    char *block = NULL;
    size_t size = 0;
    FILE *b = open_memstream(&block, &size);
    if (!b) return 0;
    for (size_t p = 0; p < r->n_points; p++) {
        cc_diag w = {0};
        if (cc_model_warnings(&r->models[p], &w) > 0) {
            char values[1024];
            flagged++;
            fprintf(b, "  point %zu (%s):\n", p, point_values(r, p, values, sizeof values));
            for (const char *line = cc_diag_text(&w); *line;) {
                const char *nl = strchr(line, '\n');
                size_t n = nl ? (size_t)(nl - line) + 1 : strlen(line);
                fprintf(b, "    %.*s", (int)n, line);
                if (!nl) fputc('\n', b);
                line += n;
            }
        }
        cc_diag_free(&w);
    }
    fclose(b);
    if (flagged)
        fprintf(out,
                "%s: warning: %zu of %zu sweep point(s) have settings that are valid but "
                "numerically unsound:\n%s",
                source, flagged, r->n_points, block);
    free(block);
    return flagged;
}

int cc_cli_sweep_check(const cc_cli_options *o, cc_plugin_registry *reg, int list)
{
    sweep_run r = {0};
    int code = load_points(o, reg, &r, !list);
    if (code == 0) {
        if (!list) point_warnings(r.source, &r, stderr);
        if (list && !o->quiet) {
            printf("  %zu sweep point(s):\n", r.n_points);
            for (size_t p = 0; p < r.n_points; p++) {
                char values[1024];
                printf("    point %zu: %s (%ld sample(s), seed %llu)\n", p,
                       point_values(&r, p, values, sizeof values), r.samples[p], r.seeds[p]);
            }
        }
    }
    sweep_run_free(&r);
    return code;
}

/* The (point, sample) list of this shard: item g of the whole list belongs
 * to shard g mod N, so every shard gets a share of every point. */
static int make_jobs(const cc_cli_options *o, sweep_run *r)
{
    size_t total = 0;
    for (size_t p = 0; p < r->n_points; p++)
        total += (size_t)r->samples[p];
    r->jobs = calloc(total ? total : 1, sizeof *r->jobs);
    r->summaries = calloc(total ? total : 1, sizeof *r->summaries);
    if (!r->jobs || !r->summaries) {
        fprintf(stderr, "cellclutch: out of memory for %zu samples\n", total);
        return CC_EXIT_FAILURE;
    }
    size_t g = 0;
    for (size_t p = 0; p < r->n_points; p++)
        for (long s = 0; s < r->samples[p]; s++, g++)
            if (o->shard_count == 0 || (long)(g % (size_t)o->shard_count) == o->shard_index)
                r->jobs[r->n_jobs++] = (cc_job){
                    .model = &r->models[p], .seed = r->seeds[p], .point = (long)p, .sample = s};
    return 0;
}

/* The observables of every point, from the file the sweep wrote
 * (sweep_observables.h); without the whole file (--no-output, one shard of
 * several) obs says why there are none. */
static void observe_points(const cc_cli_options *o, const sweep_run *r, const char *out,
                           double **values, cc_summary_observables *obs)
{
    *obs = (cc_summary_observables){.transient = 10, .static_speed = 0.5};
    if (!out)
        obs->note = "no output file (--no-output): the observables are computed from the recorded "
                    "file; run with -o OUT.h5";
    else if (o->shard_count > 1)
        obs->note = "one shard of several: merge the shards (`cellclutch merge`, whose summary has "
                    "them)";
    else
        cc_sweep_observe(out, r->n_points, values, obs);
}

static int write_summary(const cc_cli_options *o, sweep_run *r, const char *out, double wall,
                         cc_error *err)
{
    cc_summary_point *pts = calloc(r->n_points ? r->n_points : 1, sizeof *pts);
    double **values = calloc(r->n_points ? r->n_points : 1, sizeof *values);
    if (!pts || !values) {
        free(pts);
        free(values);
        return cc_error_set(err, "out of memory");
    }
    cc_summary_observables obs;
    observe_points(o, r, out, values, &obs);
    size_t j = 0;
    for (size_t p = 0; p < r->n_points; p++) {
        pts[p] = (cc_summary_point){.point = (long)p,
                                    .values = (const char *const *)&r->values[p * r->sw.n_keys],
                                    .seed = r->seeds[p],
                                    .samples_total = r->samples[p],
                                    .samples = &r->summaries[j],
                                    .observables = values[p]};
        while (j < r->n_jobs && r->jobs[j].point == (long)p) {
            pts[p].n_samples++;
            j++;
        }
    }
    int rc = cc_summary_write_sweep_observed(
        o->summary_path, &r->models[0], wall, (const char *const *)r->sw.keys, r->sw.n_keys, pts,
        r->n_points, o->shard_index, o->shard_count, &obs, err);
    for (size_t p = 0; p < r->n_points; p++)
        free(values[p]);
    free(values);
    free(pts);
    return rc;
}

static void print_points(const cc_cli_options *o, const sweep_run *r, double wall)
{
    printf("%s: %zu point(s), %zu sample(s)%s in %.2f s\n", r->models[0].name, r->n_points,
           r->n_jobs, o->shard_count ? " in this shard" : "", wall);
    size_t j = 0;
    for (size_t p = 0; p < r->n_points && p < 50; p++) {
        double sum = 0, ss = 0;
        long n = 0;
        size_t first = j;
        while (j < r->n_jobs && r->jobs[j].point == (long)p) {
            sum += r->summaries[j].com_final - r->summaries[j].com_initial;
            n++;
            j++;
        }
        double mean = n ? sum / (double)n : NAN;
        for (size_t i = first; i < j; i++) {
            double v = r->summaries[i].com_final - r->summaries[i].com_initial - mean;
            ss += v * v;
        }
        double sem = n > 1 ? sqrt(ss / (double)(n - 1) / (double)n) : NAN;
        printf("  point %zu:", p);
        for (size_t k = 0; k < r->sw.n_keys; k++)
            printf(" %s=%s", r->sw.keys[k], r->values[p * r->sw.n_keys + k]);
        printf("  %ld sample(s), centre-of-mass shift %.3f +- %.3f um\n", n, mean, sem);
    }
    if (r->n_points > 50) printf("  ... (%zu points; see the summary)\n", r->n_points);
}

static int sweep(int argc, char **argv, int rank, int ranks);

/* The output and summary can be written, and are files of their own, apart
 * from each other and from the model and plugin files the points read; -1
 * with a message (bad input). */
static int check_outputs(const cc_cli_options *o, const sweep_run *r, const char *out,
                         cc_error *err)
{
    if (out && cc_temp_check_writable("output", out, err) != 0) return -1;
    if (o->summary_path && cc_temp_check_writable("summary", o->summary_path, err) != 0) return -1;
    /* the outputs, the model file, and the plugin files of the points (the
     * same few files for every point: each once) */
    enum { MAX_PATHS = 3 + 4 * CC_KIND_COUNT };
    cc_named_path paths[MAX_PATHS] = {
        {"output", out, 1},
        {"summary", o->summary_path, 1},
        {"model file", o->model_path, 0},
    };
    size_t n = 3;
    for (size_t p = 0; p < r->n_points; p++)
        for (int k = 0; k < CC_KIND_COUNT; k++) {
            const char *path = r->models[p].mechanism[k].path;
            int seen = !path;
            for (size_t i = 3; i < n && !seen; i++)
                seen = !strcmp(paths[i].path, path);
            if (seen) continue;
            if (n == MAX_PATHS && cc_paths_distinct(paths, n, err) != 0) return -1;
            if (n == MAX_PATHS) n = 3; /* checked: make room */
            paths[n++] = (cc_named_path){"plugin file", path, 0};
        }
    return cc_paths_distinct(paths, n, err);
}

int cc_cli_sweep(int argc, char **argv)
{
    int rank, ranks;
    cc_mpi_start(NULL, NULL, &rank, &ranks);
    int code = sweep(argc, argv, rank, ranks);
    cc_mpi_finish();
    return code;
}

/* Under MPI every rank parses and loads the same points; rank 0 alone
 * speaks, writes the file and the summary. */
static int sweep(int argc, char **argv, int rank, int ranks)
{
    cc_cli_options o;
    int done;
    int code = cc_cli_parse("sweep", &cc_cli_sweep_spec, argc, argv, &o, &done);
    if (code || done) {
        free(o.sets);
        return code;
    }
    if (rank != 0) o.quiet = 1;
    if (o.checkpoint_every > 0 || o.checkpoint_path) {
        if (rank == 0)
            fprintf(stderr, "cellclutch: sweep does not support checkpoints (--checkpoint-every, "
                            "--checkpoint); run the points as shards (--shard I/N) instead\n");
        free(o.sets);
        return CC_EXIT_USAGE;
    }
    cc_plugin_registry *reg = cc_registry_new(NULL);
    sweep_run r = {0};
    if ((code = load_points(&o, reg, &r, rank == 0)) == 0 && rank == 0)
        point_warnings(r.source, &r, stderr);
    if (code != 0 || (code = make_jobs(&o, &r)) != 0) {
        sweep_run_free(&r);
        cc_registry_free(reg);
        free(o.sets);
        return code;
    }
    char path[4096];
    const char *out = NULL;
    if (!o.no_output && rank == 0) {
        if (o.output_path) {
            out = o.output_path;
        } else {
            if (o.shard_count)
                snprintf(path, sizeof path, "cellclutch-out/%s-sweep.shard%ld-of-%ld.h5",
                         r.models[0].name, o.shard_index, o.shard_count);
            else
                snprintf(path, sizeof path, "cellclutch-out/%s-sweep.h5", r.models[0].name);
            out = path;
            if (cc_make_parent_folder(path) != 0) {
                fprintf(stderr, "cellclutch: cannot create the folder for %s: %s\n", path,
                        strerror(errno));
                sweep_run_free(&r);
                cc_registry_free(reg);
                free(o.sets);
                return CC_EXIT_FAILURE;
            }
        }
    }
    cc_error err = {{0}};
    /* Paths that cannot be written are bad input, found before anything runs
     * (every rank then learns of it below). */
    int rc = 0, bad_path = 0;
    if (rank == 0 && check_outputs(&o, &r, out, &err) != 0) {
        rc = -1;
        bad_path = 1;
        out = NULL;
    }
    cc_h5 *h5 = NULL;
    if (out) {
        h5 = cc_h5_create_sweep(out, &r.models[0], &err);
        rc = h5 ? 0 : -1;
        if (rc == 0 && o.shard_count) rc = cc_h5_mark_shard(h5, o.shard_index, o.shard_count, &err);
        for (size_t p = 0; rc == 0 && p < r.n_points; p++)
            rc = cc_h5_add_point(
                h5, (long)p, &r.models[p], r.seeds[p], r.samples[p], (const char *const *)r.sw.keys,
                (const char *const *)&r.values[p * r.sw.n_keys], r.sw.n_keys, &err);
    }
    int recording = !o.no_output; /* the same on every rank: rank 0 writes unless --no-output */
    if (!cc_mpi_all_ok(rc == 0) && rc == 0)
        rc = cc_error_set(&err, "another rank failed before the run");
    double started = cc_wall_seconds();
    size_t written = 0;
    if (rc == 0) {
        cc_ensemble ens = {.jobs = r.jobs,
                           .n_jobs = r.n_jobs,
                           .threads = o.threads,
                           .check_invariants = o.check_invariants,
                           .progress = !o.quiet && isatty(STDERR_FILENO),
                           .n_points = (long)r.n_points,
                           .h5 = h5,
                           .mpi = ranks > 1,
                           .recording = recording};
        ens.n_written = &written;
        cc_interrupt_install();
        rc = cc_ensemble_run(&ens, r.summaries, &err);
        cc_interrupt_restore();
    }
    double wall = cc_wall_seconds() - started;
    int sig = rc == CC_RUN_INTERRUPTED ? (int)cc_interrupt_signal : 0;
    if (sig) {
        /* keep the samples written so far, marked incomplete; no summary */
        rc = h5 ? cc_h5_commit_interrupted(h5, sig, r.summaries, written, &err) : 0;
        h5 = NULL;
        if (rank == 0)
            fprintf(stderr,
                    "cellclutch: sweep stopped by signal %d after %zu of %zu samples%s%s%s\n", sig,
                    written, r.n_jobs, out ? "; output (incomplete, complete = 0): " : "",
                    out ? out : "", o.summary_path ? "; no summary was written" : "");
        if (rc == 0) {
            sweep_run_free(&r);
            cc_registry_free(reg);
            free(o.sets);
            return cc_interrupt_exit_code(sig);
        }
    }
    if (h5) {
        if (rc == 0)
            rc = cc_h5_commit(h5, &err);
        else
            cc_run_abandon(h5, &err); /* names the file when writing it failed */
    }
    if (rc == 0 && o.summary_path && rank == 0) rc = write_summary(&o, &r, out, wall, &err);
    if (rc != 0) {
        if (rank == 0)
            fprintf(stderr, "cellclutch: %s%s\n", bad_path ? "error: " : "", err.message);
        code = bad_path ? CC_EXIT_USAGE : CC_EXIT_FAILURE;
    } else if (!o.quiet) {
        print_points(&o, &r, wall);
        if (out)
            printf("  output: %s (the paper's observables per point: `cellclutch analyze %s "
                   "--what overview`)\n",
                   out, out);
        if (o.summary_path) printf("  summary: %s\n", o.summary_path);
    }
    sweep_run_free(&r);
    cc_registry_free(reg);
    free(o.sets);
    return code;
}
