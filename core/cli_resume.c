/* `cellclutch resume`, and what run and resume say when a signal stopped
 * them. */
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "checkpoint.h"
#include "cli.h"
#include "interrupt.h"
#include "model.h"
#include "plugin_registry.h"
#include "run.h"

int cc_cli_report_interrupted(const cc_model *m, const char *output_path, const char *summary_path,
                              const char *checkpoint, const cc_run_result *r)
{
    const char *name = r->signal == SIGINT    ? "SIGINT"
                       : r->signal == SIGTERM ? "SIGTERM"
                                              : "a signal";
    fprintf(stderr, "cellclutch: %s: stopped by %s", m->name, name);
    if (r->n_samples > 0)
        fprintf(stderr, " at step %ld of %ld in sample %ld", r->samples[r->n_samples - 1].steps,
                m->steps, r->samples[r->n_samples - 1].sample);
    else
        fprintf(stderr, " before any sample started");
    fprintf(stderr, "; %ld sample(s) kept\n", r->n_samples);
    if (output_path)
        fprintf(stderr, "  output: %s (incomplete: complete = 0, stopped_at_step per sample)\n",
                output_path);
    if (summary_path) fprintf(stderr, "  summary: %s (\"interrupted\": true)\n", summary_path);
    if (checkpoint) fprintf(stderr, "  continue with: cellclutch resume %s\n", checkpoint);
    return cc_interrupt_exit_code(r->signal);
}

int cc_cli_resume(int argc, char **argv)
{
    const char *path = NULL;
    int quiet = 0;
    for (int i = 0; i < argc; i++) {
        if (!strcmp(argv[i], "--quiet") || !strcmp(argv[i], "-q")) {
            quiet = 1;
        } else if (argv[i][0] == '-' && argv[i][1]) {
            fprintf(stderr, "cellclutch resume: unknown option '%s'\n", argv[i]);
            return CC_EXIT_USAGE;
        } else if (!path) {
            path = argv[i];
        } else {
            fprintf(stderr, "cellclutch resume: more than one checkpoint given\n");
            return CC_EXIT_USAGE;
        }
    }
    if (!path) {
        fprintf(stderr, "usage: cellclutch resume CHECKPOINT [--quiet]\n");
        return CC_EXIT_USAGE;
    }
    cc_error err = {{0}};
    cc_checkpoint *c = cc_checkpoint_read(path, &err);
    if (!c) {
        fprintf(stderr, "cellclutch resume: error: %s\n", err.message);
        return CC_EXIT_USAGE;
    }
    /* the run's paths (and plugin paths in its model) are relative to its
     * working folder */
    if (chdir(cc_checkpoint_folder(c)) != 0) {
        fprintf(stderr, "cellclutch resume: error: cannot enter the run's folder '%s': %s\n",
                cc_checkpoint_folder(c), strerror(errno));
        cc_checkpoint_free(c);
        return CC_EXIT_FAILURE;
    }
    size_t n_sets;
    const char *const *sets = cc_checkpoint_sets(c, &n_sets);
    cc_plugin_registry *reg = cc_registry_new(NULL);
    cc_model m;
    cc_diag diag = {0};
    int status = cc_model_load_text(&m, cc_checkpoint_source(c), cc_checkpoint_text(c), sets,
                                    n_sets, reg, &diag);
    fputs(cc_diag_text(&diag), stderr);
    cc_diag_free(&diag);
    if (status != 0) {
        fprintf(stderr, "cellclutch resume: error: the model stored in '%s' no longer loads\n",
                path);
        cc_registry_free(reg);
        cc_checkpoint_free(c);
        return CC_EXIT_USAGE;
    }
    long sample = cc_checkpoint_sample(c), step = cc_checkpoint_step(c);
    cc_run_result result;
    int code = cc_checkpoint_resume(&m, c, 0, &result, &err);
    if (code < 0) {
        fprintf(stderr, "cellclutch resume: %s\n", err.message);
        code = CC_EXIT_FAILURE;
    } else if (code == CC_RUN_INTERRUPTED) {
        code = cc_cli_report_interrupted(&m, cc_checkpoint_output(c), cc_checkpoint_summary(c),
                                         path, &result);
        free(result.samples);
    } else {
        if (!quiet)
            printf("%s: resumed at sample %ld, step %ld; %ld sample(s) x %ld steps done, %.2f s "
                   "in all\n",
                   m.name, sample, step, result.n_samples, m.steps, result.wall_seconds);
        if (!quiet && cc_checkpoint_output(c)) printf("  output: %s\n", cc_checkpoint_output(c));
        if (!quiet && cc_checkpoint_summary(c)) printf("  summary: %s\n", cc_checkpoint_summary(c));
        free(result.samples);
        code = CC_EXIT_OK;
    }
    cc_model_free(&m);
    cc_registry_free(reg);
    cc_checkpoint_free(c);
    return code;
}
