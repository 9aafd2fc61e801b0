/* cellclutch: the command line (cellclutch_main, engine.h); dispatches to a
 * subcommand. The executable is core/cli/program.c. */
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "cellclutch/cellclutch.h"
#include "cellclutch/engine.h"
#include "cli.h"
#include "h5_util.h"

static const char usage[] =
    "usage: cellclutch COMMAND [ARGS]\n"
    "\n"
    "  run [MODEL.yaml] [--set KEY=VALUE]... [--seed N] [--samples N]\n"
    "      [--threads N] [-o OUT.h5 | --no-output] [--summary OUT.json] [--check-invariants]\n"
    "      [--quiet]\n"
    "      [--checkpoint-every N [--checkpoint PATH]]\n"
    "        run a model (without MODEL: the embedded 50-cell default); samples run\n"
    "        in parallel on N threads (default: every core); with --checkpoint-every\n"
    "        the whole state is saved every N steps (default PATH: OUT.h5.ckpt)\n"
    "  resume CHECKPOINT [-o OUT.h5 | --no-output] [--summary OUT.json | --no-summary] [--quiet]\n"
    "        continue a checkpointed run; its output is the one an uninterrupted run writes\n"
    "  sweep MODEL.yaml [same options] [--shard I/N]\n"
    "        run every point of the model's sweep: block (or shard I of N of them)\n"
    "  merge OUT.h5 SHARD.h5... [--summary OUT.json]\n"
    "        combine the shards of a sweep into the file one run would have written\n"
    "  check MODEL.yaml [--set KEY=VALUE]...   validate a model, run nothing\n"
    "  plugins [KIND] [--markdown]             list plugins with their parameters\n"
    "  new-plugin KIND NAME [DIR]              write DIR/NAME.c, a starting plugin file\n"
    "  plugin-check PATH.so [--set KEY=VALUE]...  run the conformance checks on a plugin\n"
    "  plot OUT.h5 --what KIND [--sample N] [-o FILE.png|.svg|.pdf]\n"
    "        kymograph (polarity, half-length, tension, traction, spring-tension) or com\n"
    "  analyze OUT.h5 --what KIND [--json]\n"
    "        speed, com, traction-profile, release-wave, domains, tension-profile,\n"
    "        division-wave or ring\n"
    "  --version, --help\n"
    "\n"
    "Exit status: 0 success, 1 runtime failure, 2 bad input; 130 or 143 when SIGINT or\n"
    "SIGTERM stopped a run (what it computed is kept, marked incomplete).\n";

static int dispatch(int argc, char **argv)
{
    if (argc < 2) {
        fputs(usage, stderr);
        return CC_EXIT_USAGE;
    }
    const char *cmd = argv[1];
    if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h") || !strcmp(cmd, "help")) {
        fputs(usage, stdout);
        return CC_EXIT_OK;
    }
    if (!strcmp(cmd, "--version")) {
        printf("cellclutch %s (plugin ABI %d%s%s)\n", CELLCLUTCH_VERSION, CC_ABI_MAJOR,
#ifdef _OPENMP
               ", OpenMP",
#else
               "",
#endif
#ifdef CC_HAVE_MPI
               ", MPI"
#else
               ""
#endif
        );
        cc_cli_print_provenance(stdout);
        return CC_EXIT_OK;
    }
    if (!strcmp(cmd, "run")) return cc_cli_run(argc - 2, argv + 2);
    if (!strcmp(cmd, "resume")) return cc_cli_resume(argc - 2, argv + 2);
    if (!strcmp(cmd, "sweep")) return cc_cli_sweep(argc - 2, argv + 2);
    if (!strcmp(cmd, "merge")) return cc_cli_merge(argc - 2, argv + 2);
    if (!strcmp(cmd, "check")) return cc_cli_check(argc - 2, argv + 2);
    if (!strcmp(cmd, "plugins")) return cc_cli_plugins(argc - 2, argv + 2);
    if (!strcmp(cmd, "new-plugin")) return cc_cli_new_plugin(argc - 2, argv + 2);
    if (!strcmp(cmd, "plugin-check")) return cc_cli_plugin_check(argc - 2, argv + 2);
    if (!strcmp(cmd, "plot")) return cc_cli_plot(argc - 2, argv + 2);
    if (!strcmp(cmd, "analyze")) return cc_cli_analyze(argc - 2, argv + 2);
    if (!strcmp(cmd, "schema")) return cc_cli_schema(argc - 2, argv + 2);
    fprintf(stderr, "cellclutch: unknown command '%s'\n\n%s", cmd, usage);
    return CC_EXIT_USAGE;
}

int cellclutch_main(int argc, char **argv)
{
    /* A file-size limit makes a write fail with EFBIG, reported and cleaned
     * up like any failed write, instead of killing the process with SIGXFSZ. */
    signal(SIGXFSZ, SIG_IGN);
    int code = dispatch(argc, argv);
    if (cc_h5u_poisoned()) {
        /* An output file failed to write and was removed; HDF5 may crash
         * closing it again in its exit handler, so leave without it. */
        fflush(stdout);
        fflush(stderr);
        _exit(code);
    }
    return code;
}
