/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `cellclutch merge OUT.h5 SHARD.h5... [--summary OUT.json] [--quiet]`:
 * the command line of cc_merge (merge.h). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_table.h"
#include "merge.h"
#include "sweep_observables.h"

enum { OPT_SUMMARY = 256 };

static const cc_cli_option merge_options[] = {
    {"summary", OPT_SUMMARY, "OUT.json", "also write the merged JSON summary", NULL},
    {"quiet", 'q', NULL, "print nothing but errors", NULL},
    {0}};

const cc_cli_spec cc_cli_merge_spec = {
    "OUT.h5 SHARD.h5... [OPTION]...",
    "combine the shards of a sweep into the file one run would have written",
    merge_options,
    NULL,
    NULL,
    NULL};

int cc_cli_merge(int argc, char **argv)
{
    const char *out = NULL, *summary = NULL;
    int quiet = 0;
    cc_cli_parser p;
    if (cc_cli_parser_init(&p, "merge", &cc_cli_merge_spec, argc, argv) != 0)
        return CC_EXIT_FAILURE;
    const char *value;
    int c;
    while ((c = cc_cli_next(&p, &value)) >= 0) {
        if (c == OPT_SUMMARY) summary = value;
        if (c == 'q') quiet = 1;
    }
    size_t n = p.n_operands > 0 ? (size_t)p.n_operands - 1 : 0;
    const char **shards = calloc(n + 1, sizeof *shards);
    if (p.n_operands > 0) out = p.operands[0];
    for (size_t i = 0; shards && i < n; i++)
        shards[i] = p.operands[i + 1];
    cc_cli_parser_free(&p);
    if (!shards) return CC_EXIT_FAILURE;
    if (c != CC_CLI_END || !out || n == 0) {
        free(shards);
        if (c != CC_CLI_END) return cc_cli_stop_code(c);
        return cc_cli_usage_error("merge", "expected OUT.h5 and at least one SHARD.h5");
    }
    cc_error err = {{0}};
    int rc = cc_merge_observed(out, summary, shards, n, cc_sweep_observe, &err);
    free(shards);
    if (rc != 0) {
        fprintf(stderr, "cellclutch: merge: %s\n", err.message);
        return rc == CC_MERGE_BAD_SHARDS ? CC_EXIT_USAGE : CC_EXIT_FAILURE;
    }
    if (!quiet && (printf("merged %zu shard(s) into %s%s%s\n", n, out, summary ? ", summary " : "",
                          summary ? summary : "") < 0 ||
                   fflush(stdout) != 0)) {
        fprintf(stderr, "cellclutch: merge: cannot write to standard output\n");
        return CC_EXIT_FAILURE;
    }
    return CC_EXIT_OK;
}
