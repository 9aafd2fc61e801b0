/* SPDX-License-Identifier: GPL-3.0-or-later */
/* cellclutch: the command line (cellclutch_main, engine.h); dispatches to a
 * subcommand. The executable is core/cli/program.c. */
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "cellclutch/cellclutch.h"
#include "cellclutch/engine.h"
#include "cli.h"
#include "cli_table.h"
#include "h5_util.h"

/* The commands, in the order of the help. A new subcommand is one file
 * (core/cli/cli_NAME.c, with its options table and cc_cli_spec) and one row
 * here. Rows whose name begins with '_' are internal (left out of the help,
 * the man page and the completion). */
const cc_cli_command cc_cli_commands[] = {
    {"run", cc_cli_run, &cc_cli_run_spec},
    {"check", cc_cli_check, &cc_cli_check_spec},
    {"sweep", cc_cli_sweep, &cc_cli_sweep_spec},
    {"resume", cc_cli_resume, &cc_cli_resume_spec},
    {"merge", cc_cli_merge, &cc_cli_merge_spec},
    {"plugins", cc_cli_plugins, &cc_cli_plugins_spec},
    {"new-plugin", cc_cli_new_plugin, &cc_cli_new_plugin_spec},
    {"plugin-check", cc_cli_plugin_check, &cc_cli_plugin_check_spec},
    {"plot", cc_cli_plot, &cc_cli_plot_spec},
    {"analyze", cc_cli_analyze, &cc_cli_analyze_spec},
    {"schema", cc_cli_schema, &cc_cli_schema_spec},
    {"__complete", cc_cli_complete, NULL},
};
const size_t cc_cli_n_commands = sizeof cc_cli_commands / sizeof cc_cli_commands[0];

static int print_version(void)
{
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

/* A word that is no command: "unknown command 'rnu'; did you mean 'run'?". */
static int unknown_command(const char *cmd)
{
    const char *names[64];
    size_t n = 0;
    for (size_t i = 0; i < cc_cli_n_commands && n < 60; i++)
        if (cc_cli_commands[i].name[0] != '_') names[n++] = cc_cli_commands[i].name;
    int option = cmd[0] == '-';
    if (option) {
        n = 0;
        static const char *const globals[] = {"--help", "--version", "--man", "--completion"};
        for (size_t i = 0; i < sizeof globals / sizeof globals[0]; i++)
            names[n++] = globals[i];
    }
    const char *near = cc_cli_suggest(cmd, names, n);
    if (near)
        fprintf(stderr, "cellclutch: unknown %s '%s'; did you mean '%s'?\n",
                option ? "option" : "command", cmd, near);
    else
        fprintf(stderr, "cellclutch: unknown %s '%s' (see cellclutch --help)\n",
                option ? "option" : "command", cmd);
    return CC_EXIT_USAGE;
}

/* `cellclutch help [COMMAND]`: what COMMAND --help prints. */
static int help(int argc, char **argv)
{
    if (argc < 1) {
        cc_cli_print_global_help(stdout);
        return CC_EXIT_OK;
    }
    if (argc > 1) {
        fprintf(stderr, "cellclutch help: one command at a time (see cellclutch --help)\n");
        return CC_EXIT_USAGE;
    }
    const cc_cli_command *c = cc_cli_find_command(argv[0]);
    if (!c || c->name[0] == '_') return unknown_command(argv[0]);
    if (!c->spec) {
        char *args[] = {(char *)"--help", NULL};
        return c->main(1, args);
    }
    cc_cli_print_help(stdout, c->name, c->spec);
    return CC_EXIT_OK;
}

static int dispatch(int argc, char **argv)
{
    if (argc < 2) {
        cc_cli_print_global_help(stderr);
        return CC_EXIT_USAGE;
    }
    const char *cmd = argv[1];
    if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h")) {
        cc_cli_print_global_help(stdout);
        return CC_EXIT_OK;
    }
    if (!strcmp(cmd, "help")) return help(argc - 2, argv + 2);
    if (!strcmp(cmd, "--version")) return print_version();
    if (!strcmp(cmd, "--man")) {
        cc_cli_print_man(stdout);
        return CC_EXIT_OK;
    }
    if (!strcmp(cmd, "--completion")) {
        cc_cli_print_completion(stdout);
        return CC_EXIT_OK;
    }
    const cc_cli_command *c = cc_cli_find_command(cmd);
    if (!c) return unknown_command(cmd);
    return c->main(argc - 2, argv + 2);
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
