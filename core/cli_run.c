/* `cellclutch run` and `cellclutch check`. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "model.h"
#include "model_warnings.h"
#include "plugin_registry.h"
#include "run.h"
#include "sim.h"
#include "sweep.h"
#include "paths.h"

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

int cc_cli_run(int argc, char **argv)
{
    cc_cli_options o;
    int code = cc_cli_parse(argc, argv, 1, &o);
    if (code) {
        free(o.sets);
        return code;
    }
    cc_plugin_registry *reg = cc_registry_new(NULL);
    cc_model m;
    if ((code = load(&o, reg, &m)) != 0) {
        cc_registry_free(reg);
        free(o.sets);
        return code;
    }
    unsigned long long seed = o.seed_given ? o.seed : m.seed;
    if ((code = probe(&m, seed)) != 0) {
        cc_model_free(&m);
        cc_registry_free(reg);
        free(o.sets);
        return code;
    }
    /* A sweep: block is for `cellclutch sweep`; run runs the base model. */
    cc_sweep sw;
    cc_diag sd = {0};
    int sweep_ok = cc_sweep_read(&sw, m.source, m.text, o.sets, o.n_sets, &sd) == 0;
    if (!sweep_ok || sw.present)
        fprintf(stderr,
                "%s: warning: the sweep: block (%zu point%s) is ignored by run, which runs the "
                "model without it; use `cellclutch sweep %s` to run every point\n",
                m.source, sweep_ok ? sw.n_points : 0, sweep_ok && sw.n_points == 1 ? "" : "s",
                m.source);
    cc_sweep_free(&sw);
    cc_diag_free(&sd);
    char default_path[4096];
    cc_run_options ro = {
        .seed = seed,
        .samples = o.samples > 0 ? o.samples : m.samples,
        .check_invariants = o.check_invariants,
        .progress = !o.quiet && isatty(STDERR_FILENO),
        .threads = o.threads,
        .summary_path = o.summary_path,
        .model_path = o.model_path,
    };
    for (int k = 0; k < CC_KIND_COUNT; k++)
        ro.plugin_paths[k] = m.mechanism[k].path; /* the files an output may not replace */
    if (!o.no_output) {
        if (o.output_path) {
            ro.output_path = o.output_path;
        } else if (m.output_path) {
            ro.output_path = m.output_path;
        } else {
            snprintf(default_path, sizeof default_path, "cellclutch-out/%s.h5", m.name);
            ro.output_path = default_path;
            if (cc_make_parent_folder(default_path) != 0) {
                fprintf(stderr, "cellclutch: cannot create the folder for %s: %s\n", default_path,
                        strerror(errno));
                cc_model_free(&m);
                cc_registry_free(reg);
                free(o.sets);
                return CC_EXIT_FAILURE;
            }
        }
    }
    char checkpoint_path[4096];
    if (o.checkpoint_every > 0) {
        ro.checkpoint_every = o.checkpoint_every;
        ro.sets = o.sets;
        ro.n_sets = o.n_sets;
        ro.checkpoint_path = o.checkpoint_path;
        if (!ro.checkpoint_path) { /* beside the output */
            const char *base = ro.output_path ? ro.output_path : ro.summary_path;
            snprintf(checkpoint_path, sizeof checkpoint_path, "%s.ckpt", base ? base : m.name);
            ro.checkpoint_path = checkpoint_path;
        }
    }
    cc_run_result result;
    cc_error err = {{0}};
    if (cc_run_check_outputs(&ro, &err) != 0) {
        fprintf(stderr, "cellclutch: error: %s\n", err.message);
        code = CC_EXIT_USAGE;
    } else if ((code = cc_run(&m, &ro, &result, &err)) < 0) {
        fprintf(stderr, "cellclutch: %s\n", err.message);
        code = CC_EXIT_FAILURE;
    } else if (code == CC_RUN_INTERRUPTED) {
        code =
            cc_cli_report_interrupted(&m, ro.output_path, ro.summary_path,
                                      ro.checkpoint_every > 0 ? ro.checkpoint_path : NULL, &result);
        free(result.samples);
    } else {
        if (!o.quiet) {
            double com_shift = 0;
            long cells = 0, flips = 0, divisions = 0;
            for (long s = 0; s < result.n_samples; s++) {
                com_shift += result.samples[s].com_final - result.samples[s].com_initial;
                cells += result.samples[s].cells_final;
                flips += result.samples[s].flips;
                divisions += result.samples[s].divisions;
            }
            double ns = (double)result.n_samples;
            printf("%s: %ld sample(s) x %ld steps (dt = %g min) in %.2f s, %.0f steps/s\n", m.name,
                   result.n_samples, m.steps, m.dt, result.wall_seconds, result.steps_per_second);
            printf("  mean per sample: centre-of-mass shift %.3f um, %.1f cells at the end, %.1f "
                   "flips, %.1f divisions\n",
                   com_shift / ns, (double)cells / ns, (double)flips / ns, (double)divisions / ns);
            if (ro.output_path) printf("  output: %s\n", ro.output_path);
            if (ro.summary_path) printf("  summary: %s\n", ro.summary_path);
        }
        free(result.samples);
    }
    cc_model_free(&m);
    cc_registry_free(reg);
    free(o.sets);
    return code;
}

int cc_cli_check(int argc, char **argv)
{
    cc_cli_options o;
    int code = cc_cli_parse(argc, argv, 0, &o);
    if (code) {
        free(o.sets);
        return code;
    }
    cc_plugin_registry *reg = cc_registry_new(NULL);
    cc_model m;
    if ((code = load(&o, reg, &m)) == 0) {
        code = probe(&m, m.seed);
        if (code == 0 && !o.quiet) {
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
        cc_model_free(&m);
    }
    cc_registry_free(reg);
    free(o.sets);
    return code;
}
