/* `cellclutch merge OUT.h5 SHARD.h5... [--summary OUT.json] [--quiet]`:
 * the command line of cc_merge (merge.h). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "merge.h"

int cc_cli_merge(int argc, char **argv)
{
    const char *out = NULL, *summary = NULL;
    int quiet = 0;
    const char **shards = calloc((size_t)argc + 1, sizeof *shards);
    size_t n = 0;
    if (!shards) return CC_EXIT_FAILURE;
    for (int i = 0; i < argc; i++) {
        if (!strcmp(argv[i], "--summary")) {
            if (i + 1 >= argc) {
                fprintf(stderr, "cellclutch: --summary needs a value\n");
                free(shards);
                return CC_EXIT_USAGE;
            }
            summary = argv[++i];
        } else if (!strcmp(argv[i], "--quiet") || !strcmp(argv[i], "-q")) {
            quiet = 1;
        } else if (argv[i][0] == '-' && argv[i][1]) {
            fprintf(stderr, "cellclutch: unknown option '%s' for merge\n", argv[i]);
            free(shards);
            return CC_EXIT_USAGE;
        } else if (!out) {
            out = argv[i];
        } else {
            shards[n++] = argv[i];
        }
    }
    if (!out || n == 0) {
        fprintf(stderr, "usage: cellclutch merge OUT.h5 SHARD.h5... [--summary OUT.json]\n");
        free(shards);
        return CC_EXIT_USAGE;
    }
    cc_error err = {{0}};
    int rc = cc_merge(out, summary, shards, n, &err);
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
