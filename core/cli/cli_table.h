/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The command-line layer: each subcommand describes its options in one
 * table (name, argument, help), and that table is parsed with getopt_long
 * and printed as `cellclutch COMMAND --help`, `cellclutch help COMMAND`, the
 * man page and the completion script. Unknown commands and options get a
 * did-you-mean by edit distance. */
#ifndef CC_CLI_TABLE_H
#define CC_CLI_TABLE_H

#include <stddef.h>
#include <stdio.h>

/* One option. `id` is what cc_cli_next returns for it: a letter (then the
 * option also has that short form, e.g. 'o' for -o) or a value >= 256 for a
 * long-only option. `arg` names the option's value in the help ("N",
 * "PATH"); NULL for a flag. A table ends with a row whose name is NULL. */
typedef struct cc_cli_option {
    const char *name; /* without the leading "--" */
    int id;
    const char *arg;
    const char *help;
    /* NULL, or the words the option's value completes to (the completion
     * script); otherwise an argument naming a file (ending in a suffix
     * like ".h5", or PATH, FILE, DIR) completes to file names and KEY=VALUE
     * to the keys --set accepts. */
    void (*values)(FILE *out);
} cc_cli_option;

/* A subcommand's help: `cellclutch NAME USAGE`, a one-line summary (also in
 * the global help), its options and an optional text after them. */
typedef struct cc_cli_spec {
    const char *usage;   /* operands and options after the command name */
    const char *summary; /* one line, no final period */
    const cc_cli_option *options;
    const char *details; /* NULL, or lines printed after the options */
    /* NULL, or what the command completes its operands with (for the
     * completion script): "kinds", "models", "files", "h5", "plugin-file" */
    const char *operands;
    void (*more)(FILE *out); /* NULL, or prints more lines after the details */
} cc_cli_spec;

/* One row of the command table (main.c): the name, the function called
 * with the arguments after the name, and its help (NULL when the command
 * parses and documents its own arguments). */
typedef struct cc_cli_command {
    const char *name;
    int (*main)(int argc, char **argv);
    const cc_cli_spec *spec;
} cc_cli_command;

extern const cc_cli_command cc_cli_commands[];
extern const size_t cc_cli_n_commands;

/* The row named `name`, or NULL. */
const cc_cli_command *cc_cli_find_command(const char *name);

/* What cc_cli_next returns besides an option's id. */
enum {
    CC_CLI_END = -1,  /* no options left; the operands are in the parser */
    CC_CLI_HELP = -2, /* --help or -h: the help is printed, exit 0 */
    CC_CLI_BAD = -3   /* the message is printed, exit 2 */
};

typedef struct cc_cli_parser {
    const char *command;
    const cc_cli_spec *spec;
    int argc;
    char **argv;    /* a copy: argv[0] the command, then its arguments */
    void *longopts; /* struct option[] */
    char *shortopts;
    char **caller_argv;
    char **operands; /* after CC_CLI_END: the front of the caller's argv */
    int n_operands;
} cc_cli_parser;

/* Parse argv (the arguments after the command name) by the table of spec;
 * returns 0, or -1 when out of memory (with a message). */
int cc_cli_parser_init(cc_cli_parser *p, const char *command, const cc_cli_spec *spec, int argc,
                       char **argv);
/* The next option: its id with *arg its value (NULL for a flag), or one of
 * CC_CLI_END, CC_CLI_HELP, CC_CLI_BAD. */
int cc_cli_next(cc_cli_parser *p, const char **arg);
void cc_cli_parser_free(cc_cli_parser *p);

/* The exit code for a result of cc_cli_next that ends parsing early
 * (CC_CLI_HELP: 0, CC_CLI_BAD: 2). */
int cc_cli_stop_code(int result);

/* "cellclutch COMMAND: MESSAGE (see cellclutch COMMAND --help)" on stderr;
 * returns 2 (bad input). */
int cc_cli_usage_error(const char *command, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* `cellclutch COMMAND --help` to out. */
void cc_cli_print_help(FILE *out, const char *command, const cc_cli_spec *spec);
/* `cellclutch --help` to out. */
void cc_cli_print_global_help(FILE *out);
/* The man page, roff, to out. */
void cc_cli_print_man(FILE *out);
/* The bash completion script to out. */
void cc_cli_print_completion(FILE *out);

/* The candidate closest to `word` by edit distance (a transposition counts
 * as one edit) when close enough to be a likely typo, else NULL. */
const char *cc_cli_suggest(const char *word, const char *const *candidates, size_t n);

#endif
