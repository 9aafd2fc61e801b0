/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The command-line interface (README "Command line"): one function per
 * subcommand, each returning the process exit code (0 success, 1 runtime
 * failure, 2 bad input). */
#ifndef CC_CLI_H
#define CC_CLI_H

#include <stddef.h>
#include <stdio.h>

struct cc_cli_spec;
struct cc_model;

enum { CC_EXIT_OK = 0, CC_EXIT_FAILURE = 1, CC_EXIT_USAGE = 2 };

/* The largest --threads and --shard counts accepted. */
#define CC_MAX_THREADS 4096
#define CC_MAX_SHARDS  1000000

/* Options shared by run and check. */
typedef struct cc_cli_options {
    const char *model_path; /* NULL: the embedded default */
    const char **sets;
    size_t n_sets;
    const char *output_path;
    int no_output;
    const char *summary_path;
    unsigned long long seed; /* with seed_given; else the model's */
    int seed_given;
    long samples; /* <= 0: the model's */
    int check_invariants;
    int quiet;
    int threads;      /* <= 0: every core */
    long shard_index; /* --shard I/N (sweep only); shard_count 0 when not given */
    long shard_count;
    long checkpoint_every;       /* --checkpoint-every N (run only); 0 when not given */
    const char *checkpoint_path; /* --checkpoint PATH */
    int list_keys;               /* check --list-keys */
    const char *ablate;          /* run --ablate KIND[,KIND]...; NULL when not given */
} cc_cli_options;

/* Parse argv (after the subcommand `command`) by the options table of spec
 * into o; returns 0, or the exit code with a message (or the help)
 * printed: CC_EXIT_OK after --help, CC_EXIT_USAGE for bad input.
 * o->sets points into a new array the caller frees. The caller returns on
 * any nonzero result, and also when *done (the help was printed). */
int cc_cli_parse(const char *command, const struct cc_cli_spec *spec, int argc, char **argv,
                 cc_cli_options *o, int *done);

int cc_cli_run(int argc, char **argv);
int cc_cli_resume(int argc, char **argv); /* cli_resume.c */

/* Say on stderr that a signal stopped the run of `model`, where its samples
 * so far went, and (checkpoint not NULL) how to resume it; returns the exit
 * status, 128 + the signal. */
struct cc_model;
struct cc_run_result;
int cc_cli_report_interrupted(const struct cc_model *model, const char *output_path,
                              const char *summary_path, const char *checkpoint,
                              const struct cc_run_result *result);
int cc_cli_check(int argc, char **argv);
int cc_cli_plugins(int argc, char **argv);
int cc_cli_plugin_check(int argc, char **argv);
int cc_cli_new_plugin(int argc, char **argv);
int cc_cli_plot(int argc, char **argv);    /* cli_plot.c */
int cc_cli_analyze(int argc, char **argv); /* cli_analyze.c */
int cc_cli_sweep(int argc, char **argv);
/* For check on a model with a sweep: block (cli_sweep.c): load every
 * point and print its errors and numerical warnings, each with the point's
 * values (stderr); with `list`, print the list of points instead (stdout,
 * unless o->quiet). Returns the exit code. */
struct cc_plugin_registry;
int cc_cli_sweep_check(const cc_cli_options *o, struct cc_plugin_registry *reg, int list);
int cc_cli_merge(int argc, char **argv);
/* `cellclutch __complete keys [MODEL]` and `__complete plugins KIND`: the
 * words of the completion script (cli_complete.c). */
int cc_cli_complete(int argc, char **argv);
/* Every key `--set` accepts for m, one a line on stdout. */
void cc_cli_list_keys(const struct cc_model *m);

/* Each command's options and help (cli_table.h), next to its function. */
extern const struct cc_cli_spec cc_cli_run_spec, cc_cli_check_spec, cc_cli_sweep_spec,
    cc_cli_resume_spec, cc_cli_merge_spec, cc_cli_plugins_spec, cc_cli_new_plugin_spec,
    cc_cli_plugin_check_spec, cc_cli_plot_spec, cc_cli_analyze_spec, cc_cli_schema_spec;
int cc_cli_schema(int argc, char **argv); /* cli_schema.c */
/* The lines --version prints after its first: the build's provenance, the
 * fields every output records (cli_version.c). */
void cc_cli_print_provenance(FILE *out);

#endif
