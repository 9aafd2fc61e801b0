/* The command-line interface (README "Command line"): one function per
 * subcommand, each returning the process exit code (0 success, 1 runtime
 * failure, 2 bad input). */
#ifndef CC_CLI_H
#define CC_CLI_H

#include <stddef.h>
#include <stdio.h>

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
} cc_cli_options;

/* Parse argv (after the subcommand) into o; returns 0, or CC_EXIT_USAGE with
 * a message printed. o->sets points into a new array the caller frees.
 * allow_run_options: 1 for run's options, 2 for sweep's (run's and --shard). */
int cc_cli_parse(int argc, char **argv, int allow_run_options, cc_cli_options *o);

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
int cc_cli_merge(int argc, char **argv);
int cc_cli_schema(int argc, char **argv); /* cli_schema.c */
/* The lines --version prints after its first: the build's provenance, the
 * fields every output records (cli_version.c). */
void cc_cli_print_provenance(FILE *out);

#endif
