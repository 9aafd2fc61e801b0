/* Parsing of the options that run and check share. */
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "model_schema.h"

/* The decimal digits of `text` as a number: 0, or -1 when it has anything
 * else (a sign, a space, an exponent) or exceeds ULLONG_MAX. */
static int decimal_value(const char *text, unsigned long long *out)
{
    unsigned long long v = 0;
    if (!*text) return -1;
    for (const char *p = text; *p; p++) {
        if (*p < '0' || *p > '9') return -1;
        unsigned d = (unsigned)(*p - '0');
        if (v > (ULLONG_MAX - d) / 10) return -1;
        v = v * 10 + d;
    }
    *out = v;
    return 0;
}

/* An integer option in [min, max]; one message for junk, negative numbers,
 * overflow and values out of range. */
static int parse_integer(const char *option, const char *text, unsigned long long min,
                         unsigned long long max, unsigned long long *out)
{
    unsigned long long v;
    if (decimal_value(text, &v) != 0 || v < min || v > max) {
        fprintf(stderr, "cellclutch: %s %s: expected an integer in [%llu, %llu]\n", option, text,
                min, max);
        return CC_EXIT_USAGE;
    }
    *out = v;
    return 0;
}

/* --shard I/N: two decimal numbers with 0 <= I < N <= CC_MAX_SHARDS. */
static int parse_shard(const char *text, unsigned long long *index, unsigned long long *count)
{
    const char *slash = strchr(text, '/');
    if (!slash || slash == text) return -1;
    char first[32];
    size_t len = (size_t)(slash - text);
    if (len >= sizeof first) return -1;
    memcpy(first, text, len);
    first[len] = '\0';
    if (decimal_value(first, index) != 0 || decimal_value(slash + 1, count) != 0) return -1;
    return *count >= 1 && *count <= CC_MAX_SHARDS && *index < *count ? 0 : -1;
}

/* The largest value the model file accepts for run.KEY, so that an option
 * and the key it overrides have one limit. */
static unsigned long long run_key_max(const char *key)
{
    const cc_field *f = cc_block_field(cc_model_block("run"), key);
    return f ? (unsigned long long)f->max : 0;
}

int cc_cli_parse(int argc, char **argv, int allow_run_options, cc_cli_options *o)
{
    memset(o, 0, sizeof *o);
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
            unsigned long long v;
            if (parse_integer(a, value, 0, ULLONG_MAX, &v)) return CC_EXIT_USAGE;
            o->seed = v;
            o->seed_given = 1;
        } else if (allow_run_options && !strcmp(a, "--samples")) {
            NEEDS_VALUE
            unsigned long long v;
            if (parse_integer(a, value, 1, run_key_max("samples"), &v)) return CC_EXIT_USAGE;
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
            unsigned long long v;
            if (parse_integer(a, value, 0, CC_MAX_THREADS, &v)) return CC_EXIT_USAGE;
            o->threads = (int)v;
        } else if (allow_run_options == 2 && !strcmp(a, "--shard")) {
            NEEDS_VALUE
            unsigned long long si, n;
            if (parse_shard(value, &si, &n) != 0) {
                fprintf(stderr,
                        "cellclutch: --shard %s: expected I/N with 0 <= I < N <= %d (e.g. "
                        "--shard 0/4)\n",
                        value, CC_MAX_SHARDS);
                return CC_EXIT_USAGE;
            }
            o->shard_index = (long)si;
            o->shard_count = (long)n;
        } else if (allow_run_options && !strcmp(a, "--checkpoint-every")) {
            NEEDS_VALUE
            unsigned long long v;
            if (parse_integer(a, value, 1, run_key_max("steps"), &v)) return CC_EXIT_USAGE;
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
