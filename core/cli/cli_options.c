/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Parsing of the options that run and check share. */
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_table.h"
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

/* The ids of the long-only options. */
enum {
    OPT_SET = 256,
    OPT_SEED,
    OPT_SAMPLES,
    OPT_NO_OUTPUT,
    OPT_SUMMARY,
    OPT_THREADS,
    OPT_SHARD,
    OPT_CHECKPOINT_EVERY,
    OPT_CHECKPOINT,
    OPT_CHECK_INVARIANTS,
    OPT_LIST_KEYS,
    OPT_ABLATE
};

#define ROW_SET                                                                                    \
    {                                                                                              \
        "set", OPT_SET, "KEY=VALUE",                                                               \
            "override one key of the model (repeatable), e.g. params.k=2 or\n"                     \
            "mechanisms.cil.plugin=none",                                                          \
            NULL                                                                                   \
    }
#define ROW_RUN                                                                                    \
    {"seed", OPT_SEED, "N", "the seed of sample 0 (default: the model's run.seed)", NULL},         \
        {"samples", OPT_SAMPLES, "N", "how many samples (default: the model's run.samples)",       \
         NULL},                                                                                    \
        {"threads", OPT_THREADS, "N",                                                              \
         "samples run in parallel on N threads (default: every core)", NULL},                      \
        {"output", 'o', "OUT.h5",                                                                  \
         "the HDF5 output (default: the model's output.path, else\ncellclutch-out/NAME.h5)",       \
         NULL},                                                                                    \
        {"no-output", OPT_NO_OUTPUT, NULL, "write no HDF5 file", NULL},                            \
        {"summary", OPT_SUMMARY, "OUT.json", "also write a JSON summary of every sample", NULL},   \
    {                                                                                              \
        "check-invariants", OPT_CHECK_INVARIANTS, NULL,                                            \
            "verify force balance, order and finiteness after every stage", NULL                   \
    }
#define ROW_QUIET                                                                                  \
    {                                                                                              \
        "quiet", 'q', NULL, "print nothing but errors and warnings", NULL                          \
    }

static const cc_cli_option run_options[] = {
    ROW_SET,
    ROW_RUN,
    {"checkpoint-every", OPT_CHECKPOINT_EVERY, "N", "save the whole state every N steps", NULL},
    {"checkpoint", OPT_CHECKPOINT, "PATH",
     "where the checkpoint goes (default OUT.h5.ckpt; needs\n--checkpoint-every)", NULL},
    {"ablate", OPT_ABLATE, "KIND[,KIND]...",
     "run the model and, for each KIND, the model with that mechanism\n"
     "switched off, as the points of one sweep file",
     NULL},
    ROW_QUIET,
    {0}};

static const cc_cli_option sweep_options[] = {
    ROW_SET,
    ROW_RUN,
    {"shard", OPT_SHARD, "I/N", "run shard I of N of the (point, sample) list (0 <= I < N)", NULL},
    {"checkpoint-every", OPT_CHECKPOINT_EVERY, "N",
     "refused: a sweep takes no checkpoints; run its points as shards", NULL},
    {"checkpoint", OPT_CHECKPOINT, "PATH", "refused, as --checkpoint-every", NULL},
    ROW_QUIET,
    {0}};

static const cc_cli_option check_options[] = {
    ROW_SET,
    {"list-keys", OPT_LIST_KEYS, NULL,
     "print every key --set accepts for this model (the plugins' own\nparameters included) and "
     "exit",
     NULL},
    ROW_QUIET,
    {0}};

const cc_cli_spec cc_cli_run_spec = {
    "[MODEL.yaml] [OPTION]...",
    "run a model (without MODEL: the embedded 50-cell default)",
    run_options,
    "Samples run in parallel; the same model, seed and sample index give\n"
    "bit-identical output. A progress bar appears on a terminal only.\n",
    "models",
    NULL};

const cc_cli_spec cc_cli_sweep_spec = {
    "[MODEL.yaml] [OPTION]...",
    "run every point of the model's sweep: block",
    sweep_options,
    "Every point is loaded and validated before anything runs. Shards are\n"
    "combined by `cellclutch merge`. Without MODEL: the embedded default,\n"
    "whose sweep block a --set gives (--set 'sweep.product={params.k: [1, 2]}').\n",
    "models",
    NULL};

const cc_cli_spec cc_cli_check_spec = {
    "[MODEL.yaml] [OPTION]...",
    "validate a model and print its resolved plugins; run nothing",
    check_options,
    "Every problem found is reported in one pass: the model's keys and values\n"
    "and the plugins it names.\n",
    "models",
    NULL};

int cc_cli_parse(const char *command, const cc_cli_spec *spec, int argc, char **argv,
                 cc_cli_options *o, int *done)
{
    memset(o, 0, sizeof *o);
    *done = 0;
    o->sets = calloc((size_t)argc + 1, sizeof *o->sets);
    cc_cli_parser p;
    if (!o->sets || cc_cli_parser_init(&p, command, spec, argc, argv) != 0) {
        fprintf(stderr, "cellclutch: out of memory\n");
        return CC_EXIT_FAILURE;
    }
    int c;
    const char *value;
    unsigned long long v, si, n;
    char name[64];
    while ((c = cc_cli_next(&p, &value)) >= 0) {
        name[0] = '\0';
        for (size_t i = 0; spec->options[i].name; i++)
            if (spec->options[i].id == c)
                snprintf(name, sizeof name, "--%s", spec->options[i].name);
        switch (c) {
        case OPT_SET: /* the loader reports a KEY=VALUE without '=' */
            o->sets[o->n_sets++] = value;
            break;
        case OPT_SEED:
            if (parse_integer(name, value, 0, ULLONG_MAX, &v)) goto bad;
            o->seed = v;
            o->seed_given = 1;
            break;
        case OPT_SAMPLES:
            if (parse_integer(name, value, 1, run_key_max("samples"), &v)) goto bad;
            o->samples = (long)v;
            break;
        case 'o':
            o->output_path = value;
            break;
        case OPT_NO_OUTPUT:
            o->no_output = 1;
            break;
        case OPT_SUMMARY:
            o->summary_path = value;
            break;
        case OPT_THREADS:
            if (parse_integer(name, value, 0, CC_MAX_THREADS, &v)) goto bad;
            o->threads = (int)v;
            break;
        case OPT_SHARD:
            if (parse_shard(value, &si, &n) != 0) {
                fprintf(stderr,
                        "cellclutch: --shard %s: expected I/N with 0 <= I < N <= %d (e.g. "
                        "--shard 0/4)\n",
                        value, CC_MAX_SHARDS);
                goto bad;
            }
            o->shard_index = (long)si;
            o->shard_count = (long)n;
            break;
        case OPT_CHECKPOINT_EVERY:
            if (parse_integer(name, value, 1, run_key_max("steps"), &v)) goto bad;
            o->checkpoint_every = (long)v;
            break;
        case OPT_CHECKPOINT:
            o->checkpoint_path = value;
            break;
        case OPT_CHECK_INVARIANTS:
            o->check_invariants = 1;
            break;
        case OPT_LIST_KEYS:
            o->list_keys = 1;
            break;
        case OPT_ABLATE:
            o->ablate = value;
            break;
        case 'q':
            o->quiet = 1;
            break;
        default:
            break;
        }
    }
    if (c != CC_CLI_END) {
        cc_cli_parser_free(&p);
        *done = 1;
        return cc_cli_stop_code(c);
    }
    if (p.n_operands > 1) {
        cc_cli_usage_error(command, "more than one model file given ('%s', '%s')", p.operands[0],
                           p.operands[1]);
        goto bad;
    }
    if (p.n_operands == 1) o->model_path = p.operands[0];
    cc_cli_parser_free(&p);
    if (o->checkpoint_path && o->checkpoint_every == 0) {
        fprintf(stderr, "cellclutch %s: --checkpoint %s needs --checkpoint-every N\n", command,
                o->checkpoint_path);
        return CC_EXIT_USAGE;
    }
    return 0;
bad:
    cc_cli_parser_free(&p);
    return CC_EXIT_USAGE;
}
