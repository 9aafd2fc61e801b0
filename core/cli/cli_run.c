/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `cellclutch run` and `cellclutch check`. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "embed.h"
#include "model_load.h"
#include "model_warnings.h"
#include "plugin_registry.h"
#include "run.h"
#include "sim.h"
#include "sweep.h"
#include "paths.h"
#include "plugin_kinds.h"

/* Load the model named by o (or the embedded default); prints diagnostics
 * and the warnings of settings that are valid but numerically unsound.
 * Returns 0 or the exit code. */
static int load(const cc_cli_options *o, cc_plugin_registry *reg, cc_model *m)
{
    cc_diag diag = {0};
    int status = o->model_path
                     ? cc_model_load_file(m, o->model_path, o->sets, o->n_sets, reg, &diag)
                     : cc_model_load_text(m, "<embedded>", cc_model_default_text(), o->sets,
                                          o->n_sets, reg, &diag);
    if (status == 0) cc_model_warnings(m, &diag); /* valid but numerically unsound settings */
    fputs(cc_diag_text(&diag), stderr);
    cc_diag_free(&diag);
    return status == 0 ? 0 : CC_EXIT_USAGE;
}

/* Plugins check their cross-field rules when an instance is made (create),
 * after the model loaded: make sample 0 once so that such a refusal is bad
 * input (exit 2), found by check and before a run writes anything. Returns
 * 0 or the exit code. */
static int probe(const cc_model *m, unsigned long long seed)
{
    cc_error err = {{0}};
    cc_sim *sim = cc_sim_create(m, seed, 0, 0, &err);
    if (!sim) {
        fprintf(stderr, "%s: error: %s\n", m->source, err.message);
        return CC_EXIT_USAGE;
    }
    cc_sim_free(sim);
    return 0;
}

/* Print a list of messages on stderr, the first line after `prefix`. */
static void print_messages(const char *prefix, const cellclutch_messages *msg)
{
    size_t n = cellclutch_messages_count(msg);
    if (n == 0) return;
    fputs(prefix, stderr);
    for (size_t i = 0; i < n; i++) {
        fputs(cellclutch_message(msg, i), stderr);
        fputc('\n', stderr);
    }
}

/* The model named by o (or the embedded default), through the library;
 * prints its diagnostics. Returns 0 or the exit code. */
static int load_model(const cc_cli_options *o, cellclutch_model **h)
{
    cellclutch_messages *msg = NULL;
    int status = o->model_path
                     ? cellclutch_model_from_file(o->model_path, o->sets, o->n_sets, NULL, h, &msg)
                     : cellclutch_model_from_text("<embedded>", cellclutch_default_model_text(),
                                                  o->sets, o->n_sets, NULL, h, &msg);
    print_messages("", msg);
    cellclutch_messages_free(msg);
    return cc_embed_exit_code(status);
}

/* A sweep: block is for `cellclutch sweep`; run runs the base model. */
static void warn_of_sweep(const cc_model *m, const cc_cli_options *o)
{
    cc_sweep sw;
    cc_diag sd = {0};
    int sweep_ok = cc_sweep_read(&sw, m->source, m->text, o->sets, o->n_sets, &sd) == 0;
    if (!sweep_ok || sw.present)
        fprintf(stderr,
                "%s: warning: the sweep: block (%zu point%s) is ignored by run, which runs the "
                "model without it; use `cellclutch sweep %s` to run every point\n",
                m->source, sweep_ok ? sw.n_points : 0, sweep_ok && sw.n_points == 1 ? "" : "s",
                m->source);
    cc_sweep_free(&sw);
    cc_diag_free(&sd);
}

static void print_run(const cellclutch_model *h, const cellclutch_run_request *rq,
                      const cellclutch_result *r)
{
    double com_shift = 0;
    long cells = 0, flips = 0, divisions = 0;
    long n = cellclutch_result_samples(r);
    for (long s = 0; s < n; s++) {
        cellclutch_sample_summary sum;
        cellclutch_result_summary(r, s, &sum);
        com_shift += sum.com_final - sum.com_initial;
        cells += sum.cells_final;
        flips += sum.flips;
        divisions += sum.divisions;
    }
    double ns = (double)n;
    printf("%s: %ld sample(s) x %ld steps (dt = %g min) in %.2f s, %.0f steps/s\n",
           cellclutch_model_name(h), n, cellclutch_model_steps(h), cellclutch_model_dt(h),
           cellclutch_result_wall_seconds(r), cellclutch_result_steps_per_second(r));
    printf("  mean per sample: centre-of-mass shift %.3f um, %.1f cells at the end, %.1f "
           "flips, %.1f divisions\n",
           com_shift / ns, (double)cells / ns, (double)flips / ns, (double)divisions / ns);
    if (rq->output_path) printf("  output: %s\n", rq->output_path);
    if (rq->summary_path) printf("  summary: %s\n", rq->summary_path);
}

/* Whether the model (with its --set options) has a sweep: block, or one
 * that cannot be read (cc_cli_sweep_check then reports why). */
static int has_sweep(const cc_model *m, const cc_cli_options *o)
{
    cc_sweep sw;
    cc_diag sd = {0};
    int read = cc_sweep_read(&sw, m->source, m->text, o->sets, o->n_sets, &sd) == 0;
    int present = !read || sw.present;
    cc_sweep_free(&sw);
    cc_diag_free(&sd);
    return present;
}

/* `run MODEL --ablate cil,division`: the model and each ablation (that
 * mechanism switched off: the kinds table's off_plugin) as the points of one sweep, run by
 * `sweep` with the same options and a --set that gives the sweep block;
 * `analyze OUT.h5 --what KIND` then has a row per point, `analyze OUT.h5
 * OUT.h5 --point 0,I` sets the base and ablation I side by side. */
static int ablate(const cc_cli_options *o, const cellclutch_model *h, int argc, char **argv)
{
    if (has_sweep(&h->model, o)) {
        fprintf(stderr,
                "cellclutch: --ablate: %s has a sweep: block; ablate by adding the mechanisms "
                "to it (mechanisms.KIND: [BASE, none]) and run `cellclutch sweep`\n",
                h->model.source);
        return CC_EXIT_USAGE;
    }
    char *list = strdup(o->ablate);
    const char *kinds[CC_KIND_COUNT], *bases[CC_KIND_COUNT], *offs[CC_KIND_COUNT];
    size_t n = 0;
    int code = list ? 0 : CC_EXIT_FAILURE;
    for (char *save = NULL, *k = list ? strtok_r(list, ",", &save) : NULL; k && code == 0;
         k = strtok_r(NULL, ",", &save)) {
        int kind = cc_kind_from_name(k);
        if (kind < 0 || n == CC_KIND_COUNT) {
            char names[256];
            fprintf(stderr, "cellclutch: --ablate: '%s' is not a mechanism kind; expected %s\n", k,
                    cc_kind_list(names, sizeof names, ", "));
            code = CC_EXIT_USAGE;
            break;
        }
        const cc_kind_info *info = cc_kind_info_of((cc_kind)kind);
        if (!info->off_plugin) {
            fprintf(stderr, "cellclutch: --ablate: the %s mechanism cannot be switched off\n", k);
            code = CC_EXIT_USAGE;
            break;
        }
        kinds[n] = info->name;
        offs[n] = info->off_plugin;
        bases[n++] = h->model.mechanism[kind].descriptor->name;
    }
    if (code == 0 && n == 0) {
        fprintf(stderr, "cellclutch: --ablate needs KIND[,KIND]... (e.g. --ablate cil,division)\n");
        code = CC_EXIT_USAGE;
    }
    cc_diag d = {0};
    char *set = code == 0 ? cc_sweep_ablation_set(h->model.source, h->model.text, o->sets,
                                                  o->n_sets, kinds, bases, offs, n, &d)
                          : NULL;
    if (code == 0 && !set) code = CC_EXIT_USAGE;
    fputs(cc_diag_text(&d), stderr);
    cc_diag_free(&d);
    /* the same arguments but --ablate, then the sweep block */
    char **args = code == 0 ? calloc((size_t)argc + 3, sizeof *args) : NULL;
    if (code == 0 && !args) code = CC_EXIT_FAILURE;
    if (code == 0) {
        int m = 0;
        for (int i = 0; i < argc; i++) {
            if (!strcmp(argv[i], "--ablate")) {
                i++;
                continue;
            }
            if (!strncmp(argv[i], "--ablate=", 9)) continue;
            args[m++] = argv[i];
        }
        args[m++] = "--set";
        args[m++] = set;
        code = cc_cli_sweep(m, args);
        if (code == 0 && !o->quiet)
            printf("  point 0 is the model; point I the ablation of the I-th kind: `cellclutch "
                   "analyze OUT.h5 OUT.h5 --what speed --point 0,I` sets them side by side\n");
    }
    free(args);
    free(set);
    free(list);
    return code;
}

/* `cellclutch run`: the options made into a request of the library's. */
int cc_cli_run(int argc, char **argv)
{
    cc_cli_options o;
    int done;
    int code = cc_cli_parse("run", &cc_cli_run_spec, argc, argv, &o, &done);
    if (code || done) {
        free(o.sets);
        return code;
    }
    cellclutch_model *h = NULL;
    if ((code = load_model(&o, &h)) != 0) {
        free(o.sets);
        return code;
    }
    if (o.ablate) {
        code = ablate(&o, h, argc, argv);
        cellclutch_model_free(h);
        free(o.sets);
        return code;
    }
    warn_of_sweep(&h->model, &o);
    const char *name = cellclutch_model_name(h);
    char default_path[4096];
    cellclutch_run_request rq;
    cellclutch_run_request_init(&rq);
    rq.seed = o.seed;
    rq.seed_given = o.seed_given;
    rq.samples = o.samples;
    rq.check_invariants = o.check_invariants;
    rq.progress_line = !o.quiet && isatty(STDERR_FILENO);
    rq.threads = o.threads;
    rq.summary_path = o.summary_path;
    if (!o.no_output) {
        if (o.output_path) {
            rq.output_path = o.output_path;
        } else if (cellclutch_model_output_path(h)) {
            rq.output_path = cellclutch_model_output_path(h);
        } else {
            snprintf(default_path, sizeof default_path, "cellclutch-out/%s.h5", name);
            rq.output_path = default_path;
            if (cc_make_parent_folder(default_path) != 0) {
                fprintf(stderr, "cellclutch: cannot create the folder for %s: %s\n", default_path,
                        strerror(errno));
                cellclutch_model_free(h);
                free(o.sets);
                return CC_EXIT_FAILURE;
            }
        }
    }
    char checkpoint_path[4096];
    if (o.checkpoint_every > 0) {
        rq.checkpoint_every = o.checkpoint_every;
        rq.checkpoint_path = o.checkpoint_path;
        if (!rq.checkpoint_path) { /* beside the output */
            const char *base = rq.output_path ? rq.output_path : rq.summary_path;
            snprintf(checkpoint_path, sizeof checkpoint_path, "%s.ckpt", base ? base : name);
            rq.checkpoint_path = checkpoint_path;
        }
    }
    cellclutch_result *r = NULL;
    cellclutch_messages *msg = NULL;
    int status = cellclutch_run(h, &rq, &r, &msg);
    if (status == CELLCLUTCH_BAD_INPUT) {
        print_messages("cellclutch: error: ", msg);
        code = CC_EXIT_USAGE;
    } else if (status == CELLCLUTCH_FAILED) {
        print_messages("cellclutch: ", msg);
        code = CC_EXIT_FAILURE;
    } else if (status == CELLCLUTCH_STOPPED) {
        code =
            cc_cli_report_interrupted(&h->model, rq.output_path, rq.summary_path,
                                      rq.checkpoint_every > 0 ? rq.checkpoint_path : NULL, &r->run);
    } else {
        if (!o.quiet) print_run(h, &rq, r);
        code = CC_EXIT_OK;
    }
    cellclutch_result_free(r);
    cellclutch_messages_free(msg);
    cellclutch_model_free(h);
    free(o.sets);
    return code;
}

int cc_cli_check(int argc, char **argv)
{
    cc_cli_options o;
    int done;
    int code = cc_cli_parse("check", &cc_cli_check_spec, argc, argv, &o, &done);
    if (code || done) {
        free(o.sets);
        return code;
    }
    cc_plugin_registry *reg = cc_registry_new(NULL);
    cc_model m;
    if ((code = load(&o, reg, &m)) == 0) {
        code = o.list_keys ? (cc_cli_list_keys(&m), 0) : probe(&m, m.seed);
        /* a sweep: every point must load; its errors and warnings name it */
        int sweep = code == 0 && !o.list_keys && o.model_path && has_sweep(&m, &o);
        if (sweep) code = cc_cli_sweep_check(&o, reg, 0);
        if (code == 0 && !o.quiet && !o.list_keys) {
            printf("%s: ok\n", o.model_path ? o.model_path : "<embedded>");
            printf("  %ld cells, %ld steps of %g min, %ld sample(s), seed %llu, %s probabilities, "
                   "%s integrator\n",
                   m.n_cells, m.steps, m.dt, m.samples, m.seed,
                   m.probability == CC_PROBABILITY_LINEAR ? "linear" : "exact",
                   m.integrator == CC_INTEGRATOR_MIDSTEP ? "midstep" : "held");
            for (int k = 0; k < CC_KIND_COUNT; k++)
                printf("  %-10s %s (%s)\n", cc_kind_name((cc_kind)k),
                       m.mechanism[k].descriptor->name, m.mechanism[k].path);
        }
        if (sweep && code == 0) code = cc_cli_sweep_check(&o, reg, 1); /* the points */
        cc_model_free(&m);
    }
    cc_registry_free(reg);
    free(o.sets);
    return code;
}
