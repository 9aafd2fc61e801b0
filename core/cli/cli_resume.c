/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `cellclutch resume`, and what run and resume say when a signal stopped
 * them.
 *
 * Every path resume writes or removes comes from its command line, never
 * from the checkpoint: the output is the checkpoint's name without ".ckpt"
 * (that of `run -o OUT.h5`'s default checkpoint OUT.h5.ckpt) unless -o
 * names it, the summary is written only with --summary, and the checkpoint
 * named is the one rewritten and, when the run completes, removed. The
 * names the run had are only compared and shown as hints. */
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "checkpoint.h"
#include "cli.h"
#include "cli_table.h"
#include "interrupt.h"
#include "model_load.h"
#include "paths.h"
#include "plugin_registry.h"
#include "run.h"
#include "temp_file.h"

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

enum { OPT_NO_OUTPUT = 256, OPT_SUMMARY, OPT_NO_SUMMARY };

static const cc_cli_option resume_options[] = {
    {"output", 'o', "OUT.h5",
     "the output (default: CHECKPOINT without .ckpt, when that is the\nname the run wrote)", NULL},
    {"no-output", OPT_NO_OUTPUT, NULL, "write no HDF5 file", NULL},
    {"summary", OPT_SUMMARY, "OUT.json", "write the JSON summary here", NULL},
    {"no-summary", OPT_NO_SUMMARY, NULL, "drop the summary the run would have written", NULL},
    {"quiet", 'q', NULL, "print nothing but errors and warnings", NULL},
    {0}};

const cc_cli_spec cc_cli_resume_spec = {
    "CHECKPOINT [-o OUT.h5 | --no-output] [--summary OUT.json | --no-summary] [--quiet]",
    "continue a checkpointed run",
    resume_options,
    "Its output is the one an uninterrupted run writes. Every path written\n"
    "comes from this command line, never from the checkpoint.\n",
    NULL,
    NULL};

typedef struct resume_args {
    const char *checkpoint;
    const char *output, *summary;
    int no_output, no_summary, quiet;
} resume_args;

/* 0, or the exit code; *done after the help. */
static int parse_args(int argc, char **argv, resume_args *a, int *done)
{
    cc_cli_parser p;
    *done = 0;
    if (cc_cli_parser_init(&p, "resume", &cc_cli_resume_spec, argc, argv) != 0)
        return CC_EXIT_FAILURE;
    const char *value;
    int c;
    while ((c = cc_cli_next(&p, &value)) >= 0) {
        if (c == 'q') a->quiet = 1;
        if (c == 'o') a->output = value;
        if (c == OPT_SUMMARY) a->summary = value;
        if (c == OPT_NO_OUTPUT) a->no_output = 1;
        if (c == OPT_NO_SUMMARY) a->no_summary = 1;
    }
    int n = p.n_operands;
    char **ops = p.operands;
    cc_cli_parser_free(&p);
    if (c != CC_CLI_END) {
        *done = 1;
        return cc_cli_stop_code(c);
    }
    if (n > 1) return cc_cli_usage_error("resume", "more than one checkpoint given");
    if (n == 0) return cc_cli_usage_error("resume", "no checkpoint given");
    a->checkpoint = ops[0];
    if ((a->output && a->no_output) || (a->summary && a->no_summary)) {
        fprintf(stderr, "cellclutch resume: give a path or --no-output/--no-summary, not both\n");
        return CC_EXIT_USAGE;
    }
    return 0;
}

static const char *base_name(const char *path)
{
    const char *slash = strrchr(path, '/');
    return slash ? slash + 1 : path;
}

/* The output: -o, none, or the checkpoint's name without ".ckpt" when the
 * run's output had that name. *out is malloc'd (NULL: none). */
static int choose_output(const resume_args *a, const cc_checkpoint *c, char **out)
{
    const char *had = cc_checkpoint_output(c);
    *out = NULL;
    if (a->no_output) return 0;
    if (!had) {
        fprintf(stderr,
                "cellclutch resume: error: the run of '%s' wrote no output, so it holds no frames "
                "to write%s%s%s; pass --no-output\n",
                a->checkpoint, a->output ? " into '" : "", a->output ? a->output : "",
                a->output ? "'" : "");
        return CC_EXIT_USAGE;
    }
    if (a->output) return (*out = strdup(a->output)) ? 0 : CC_EXIT_FAILURE;
    size_t n = strlen(a->checkpoint), suffix = strlen(".ckpt");
    int derivable = n > suffix && strcmp(a->checkpoint + n - suffix, ".ckpt") == 0 &&
                    a->checkpoint[n - suffix - 1] != '/';
    if (derivable && !(*out = strndup(a->checkpoint, n - suffix))) return CC_EXIT_FAILURE;
    if (derivable && strcmp(base_name(*out), base_name(had)) == 0) return 0;
    fprintf(stderr,
            "cellclutch resume: error: name the output of '%s' with -o OUT.h5 (or pass "
            "--no-output): resume writes CHECKPOINT without .ckpt only when that is the name the "
            "run wrote (it wrote '%s')\n",
            a->checkpoint, had);
    free(*out);
    *out = NULL;
    return CC_EXIT_USAGE;
}

/* The summary: --summary or none; refused when the run wrote one and
 * neither --summary nor --no-summary says what to do with it. */
static int choose_summary(const resume_args *a, const cc_checkpoint *c, const char **out)
{
    const char *had = cc_checkpoint_summary(c);
    *out = a->summary;
    if (a->summary || a->no_summary || !had) return 0;
    fprintf(stderr,
            "cellclutch resume: error: the run of '%s' wrote a summary ('%s'): pass --summary "
            "PATH to write it (e.g. --summary %s), or --no-summary to drop it\n",
            a->checkpoint, had, had);
    return CC_EXIT_USAGE;
}

/* Outputs that can be written and are distinct files: from each other and
 * from the checkpoint (which is rewritten as the run goes on). */
static int check_targets(const cc_resume_paths *p)
{
    cc_error err = {{0}};
    cc_named_path named[] = {
        {"checkpoint", p->checkpoint, 1}, {"output", p->output, 1}, {"summary", p->summary, 1}};
    int bad = cc_temp_check_writable("checkpoint", p->checkpoint, &err) != 0 ||
              (p->output && cc_temp_check_writable("output", p->output, &err) != 0) ||
              (p->summary && cc_temp_check_writable("summary", p->summary, &err) != 0) ||
              cc_paths_distinct(named, 3, &err) != 0;
    if (!bad) return 0;
    fprintf(stderr, "cellclutch resume: error: %s\n", err.message);
    return CC_EXIT_USAGE;
}

/* The model stored in c, with its --set options; relative plugin paths in
 * it are taken from the folder resume runs in. */
static int load_model(const cc_checkpoint *c, const char *path, cc_plugin_registry *reg,
                      cc_model *m)
{
    size_t n_sets;
    const char *const *sets = cc_checkpoint_sets(c, &n_sets);
    cc_diag diag = {0};
    int status = cc_model_load_text(m, cc_checkpoint_source(c), cc_checkpoint_text(c), sets, n_sets,
                                    reg, &diag);
    fputs(cc_diag_text(&diag), stderr);
    cc_diag_free(&diag);
    if (status == 0) return 0;
    fprintf(stderr,
            "cellclutch resume: error: the model stored in '%s' no longer loads (plugin paths in "
            "it are taken from this folder; the run was started in '%s')\n",
            path, cc_checkpoint_folder(c));
    return CC_EXIT_USAGE;
}

/* The saved state against the model and the plugins against the run's. */
static int check_checkpoint(cc_checkpoint *c, const cc_model *m)
{
    cc_error err = {{0}};
    if (cc_checkpoint_check(c, m, &err) == 0 && cc_checkpoint_check_plugins(c, m, &err) == 0)
        return 0;
    fprintf(stderr, "cellclutch resume: error: %s\n", err.message);
    return CC_EXIT_USAGE;
}

static int run_resume(const resume_args *a, cc_checkpoint *c, const cc_model *m,
                      const cc_resume_paths *paths)
{
    long sample = cc_checkpoint_sample(c), step = cc_checkpoint_step(c);
    cc_run_result result;
    cc_error err = {{0}};
    int code = cc_checkpoint_resume(m, c, paths, &result, &err);
    if (code < 0) {
        fprintf(stderr, "cellclutch resume: %s\n", err.message);
        return CC_EXIT_FAILURE;
    }
    if (code == CC_RUN_INTERRUPTED) {
        code = cc_cli_report_interrupted(m, paths->output, paths->summary, a->checkpoint, &result);
        free(result.samples);
        return code;
    }
    if (!a->quiet) {
        printf("%s: resumed at sample %ld, step %ld; %ld sample(s) x %ld steps done, %.2f s in "
               "all\n",
               m->name, sample, step, result.n_samples, m->steps, result.wall_seconds);
        if (paths->output) printf("  output: %s\n", paths->output);
        if (paths->summary) printf("  summary: %s\n", paths->summary);
    }
    free(result.samples);
    return CC_EXIT_OK;
}

int cc_cli_resume(int argc, char **argv)
{
    resume_args a = {0};
    int done;
    int code = parse_args(argc, argv, &a, &done);
    if (code != 0 || done) return code;
    cc_error err = {{0}};
    cc_checkpoint *c = cc_checkpoint_read(a.checkpoint, &err);
    if (!c) {
        fprintf(stderr, "cellclutch resume: error: %s\n", err.message);
        return CC_EXIT_USAGE;
    }
    char *output = NULL;
    const char *summary = NULL;
    if ((code = choose_output(&a, c, &output)) != 0 ||
        (code = choose_summary(&a, c, &summary)) != 0) {
        cc_checkpoint_free(c);
        free(output);
        return code;
    }
    cc_resume_paths paths = {.checkpoint = a.checkpoint, .output = output, .summary = summary};
    cc_plugin_registry *reg = NULL;
    cc_model m;
    int loaded = 0;
    if ((code = check_targets(&paths)) == 0 && !(reg = cc_registry_new(NULL))) {
        fprintf(stderr, "cellclutch resume: error: out of memory\n");
        code = CC_EXIT_FAILURE;
    }
    if (code == 0 && (code = load_model(c, a.checkpoint, reg, &m)) == 0) {
        loaded = 1;
        if ((code = check_checkpoint(c, &m)) == 0) code = run_resume(&a, c, &m, &paths);
    }
    if (loaded) cc_model_free(&m);
    cc_registry_free(reg);
    cc_checkpoint_free(c);
    free(output);
    return code;
}
