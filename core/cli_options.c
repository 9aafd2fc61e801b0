/* Parsing of the options that run and check share. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static int parse_long(const char *option, const char *text, long long min, long long *out)
{
    char *end;
    errno = 0;
    long long v = strtoll(text, &end, 10);
    if (errno || end == text || *end || v < min) {
        fprintf(stderr, "cellclutch: %s %s: expected an integer >= %lld\n", option, text, min);
        return CC_EXIT_USAGE;
    }
    *out = v;
    return 0;
}

int cc_cli_parse(int argc, char **argv, int allow_run_options, cc_cli_options *o)
{
    memset(o, 0, sizeof *o);
    o->seed = -1;
    o->sets = calloc((size_t)argc + 1, sizeof *o->sets);
    if (!o->sets) {
        fprintf(stderr, "cellclutch: out of memory\n");
        return CC_EXIT_FAILURE;
    }
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        const char *value = i + 1 < argc ? argv[i + 1] : NULL;
#define NEEDS_VALUE                                                                                \
    if (!value) {                                                                                  \
        fprintf(stderr, "cellclutch: %s needs a value\n", a);                                      \
        return CC_EXIT_USAGE;                                                                      \
    }                                                                                              \
    i++;
        if (!strcmp(a, "--set")) {
            NEEDS_VALUE
            if (!strchr(value, '=')) {
                fprintf(stderr, "cellclutch: --set %s: expected KEY=VALUE (e.g. params.k=2)\n",
                        value);
                return CC_EXIT_USAGE;
            }
            o->sets[o->n_sets++] = value;
        } else if (!strncmp(a, "--set=", 6)) {
            o->sets[o->n_sets++] = a + 6;
        } else if (allow_run_options && !strcmp(a, "--seed")) {
            NEEDS_VALUE
            long long v;
            if (parse_long(a, value, 0, &v)) return CC_EXIT_USAGE;
            o->seed = v;
        } else if (allow_run_options && !strcmp(a, "--samples")) {
            NEEDS_VALUE
            long long v;
            if (parse_long(a, value, 1, &v)) return CC_EXIT_USAGE;
            o->samples = (long)v;
        } else if (allow_run_options && (!strcmp(a, "-o") || !strcmp(a, "--output"))) {
            NEEDS_VALUE
            o->output_path = value;
        } else if (allow_run_options && !strcmp(a, "--no-output")) {
            o->no_output = 1;
        } else if (allow_run_options && !strcmp(a, "--summary")) {
            NEEDS_VALUE
            o->summary_path = value;
        } else if (allow_run_options && !strcmp(a, "--threads")) {
            NEEDS_VALUE
            long long v;
            if (parse_long(a, value, 0, &v)) return CC_EXIT_USAGE;
            if (v > 4096) {
                fprintf(stderr, "cellclutch: --threads %s: expected at most 4096 (0: every core)\n",
                        value);
                return CC_EXIT_USAGE;
            }
            o->threads = (int)v;
        } else if (allow_run_options == 2 && !strcmp(a, "--shard")) {
            NEEDS_VALUE
            char *end;
            errno = 0;
            long si = strtol(value, &end, 10), n = 0;
            if (errno == 0 && end != value && *end == '/' && end[1]) {
                char *end2;
                n = strtol(end + 1, &end2, 10);
                if (errno || *end2) n = 0;
            }
            if (n < 1 || si < 0 || si >= n) {
                fprintf(stderr,
                        "cellclutch: --shard %s: expected I/N with 0 <= I < N (e.g. --shard 0/4)\n",
                        value);
                return CC_EXIT_USAGE;
            }
            o->shard_index = si;
            o->shard_count = n;
        } else if (allow_run_options && !strcmp(a, "--checkpoint-every")) {
            NEEDS_VALUE
            long long v;
            if (parse_long(a, value, 1, &v)) return CC_EXIT_USAGE;
            o->checkpoint_every = (long)v;
        } else if (allow_run_options && !strcmp(a, "--checkpoint")) {
            NEEDS_VALUE
            o->checkpoint_path = value;
        } else if (allow_run_options && !strcmp(a, "--check-invariants")) {
            o->check_invariants = 1;
        } else if (!strcmp(a, "--quiet") || !strcmp(a, "-q")) {
            o->quiet = 1;
        } else if (a[0] == '-' && a[1] != '\0') {
            fprintf(stderr, "cellclutch: unknown option '%s' (see cellclutch --help)\n", a);
            return CC_EXIT_USAGE;
        } else if (!o->model_path) {
            o->model_path = a;
        } else {
            fprintf(stderr, "cellclutch: more than one model file given ('%s', '%s')\n",
                    o->model_path, a);
            return CC_EXIT_USAGE;
        }
#undef NEEDS_VALUE
    }
    if (o->checkpoint_path && o->checkpoint_every == 0) {
        fprintf(stderr, "cellclutch: --checkpoint %s needs --checkpoint-every N\n",
                o->checkpoint_path);
        return CC_EXIT_USAGE;
    }
    return 0;
}
