/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The command-line layer (cli_table.h): getopt_long over each subcommand's
 * table of options, its help, the global help, the man page and the bash
 * completion script, all printed from the same tables. */
#include <ctype.h>
#include <getopt.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cellclutch/cellclutch.h"
#include "cli.h"
#include "cli_table.h"
#include "plugin_kinds.h"

const cc_cli_command *cc_cli_find_command(const char *name)
{
    for (size_t i = 0; i < cc_cli_n_commands; i++)
        if (!strcmp(cc_cli_commands[i].name, name)) return &cc_cli_commands[i];
    return NULL;
}

/* A row the help, the man page and the completion leave out. */
static int hidden(const cc_cli_command *c)
{
    return c->name[0] == '_';
}

/* ---- did you mean ------------------------------------------------------------ */

static int same_letter(char a, char b)
{
    return a == b || ((a | 0x20) == (b | 0x20) && ((a | 0x20) >= 'a' && (a | 0x20) <= 'z'));
}

/* The optimal-string-alignment distance: insertions, deletions,
 * substitutions and swaps of neighbours, one edit each; case is free. */
static size_t edit_distance(const char *a, const char *b)
{
    size_t n = strlen(a), m = strlen(b);
    if (n > 64 || m > 64) return (size_t)-1;
    size_t d[65][65];
    for (size_t i = 0; i <= n; i++)
        d[i][0] = i;
    for (size_t j = 0; j <= m; j++)
        d[0][j] = j;
    for (size_t i = 1; i <= n; i++)
        for (size_t j = 1; j <= m; j++) {
            size_t cost = same_letter(a[i - 1], b[j - 1]) ? 0 : 1;
            size_t best = d[i - 1][j - 1] + cost;
            if (d[i - 1][j] + 1 < best) best = d[i - 1][j] + 1;
            if (d[i][j - 1] + 1 < best) best = d[i][j - 1] + 1;
            if (i > 1 && j > 1 && same_letter(a[i - 1], b[j - 2]) &&
                same_letter(a[i - 2], b[j - 1]) && d[i - 2][j - 2] + 1 < best)
                best = d[i - 2][j - 2] + 1;
            d[i][j] = best;
        }
    return d[n][m];
}

const char *cc_cli_suggest(const char *word, const char *const *candidates, size_t n)
{
    const char *best = NULL;
    size_t best_d = (size_t)-1, len = strlen(word);
    for (size_t i = 0; i < n; i++) {
        size_t d = edit_distance(word, candidates[i]);
        if (d < best_d) {
            best_d = d;
            best = candidates[i];
        }
    }
    size_t limit = len <= 3 ? 1 : len <= 6 ? 2 : 3;
    return best && best_d <= limit && best_d < len ? best : NULL;
}

/* ---- parsing ----------------------------------------------------------------- */

static size_t count_options(const cc_cli_spec *spec)
{
    size_t n = 0;
    while (spec && spec->options && spec->options[n].name)
        n++;
    return n;
}

static int is_letter(int id)
{
    return (id >= 'a' && id <= 'z') || (id >= 'A' && id <= 'Z');
}

int cc_cli_parser_init(cc_cli_parser *p, const char *command, const cc_cli_spec *spec, int argc,
                       char **argv)
{
    memset(p, 0, sizeof *p);
    p->command = command;
    p->spec = spec;
    size_t n = count_options(spec);
    struct option *lo = calloc(n + 2, sizeof *lo);
    p->shortopts = calloc(3 * n + 5, 1);
    p->argv = calloc((size_t)argc + 2, sizeof *p->argv);
    p->longopts = lo;
    if (!lo || !p->shortopts || !p->argv) {
        fprintf(stderr, "cellclutch: out of memory\n");
        cc_cli_parser_free(p);
        return -1;
    }
    /* '-' first: operands come back in order, mixed with the options,
     * whatever POSIXLY_CORRECT says; ':' next: a missing value is told
     * apart from an unknown option */
    char *s = p->shortopts;
    *s++ = '-';
    *s++ = ':';
    for (size_t i = 0; i < n; i++) {
        const cc_cli_option *o = &spec->options[i];
        lo[i] = (struct option){o->name, o->arg ? required_argument : no_argument, NULL, o->id};
        if (is_letter(o->id)) {
            *s++ = (char)o->id;
            if (o->arg) *s++ = ':';
        }
    }
    lo[n] = (struct option){"help", no_argument, NULL, 'h'};
    *s++ = 'h';
    p->argv[0] = (char *)command;
    for (int i = 0; i < argc; i++)
        p->argv[i + 1] = argv[i];
    p->argc = argc + 1;
    p->caller_argv = argv;
    optind = 0; /* start afresh: cellclutch_main may be called more than once */
    opterr = 0;
    return 0;
}

void cc_cli_parser_free(cc_cli_parser *p)
{
    free(p->longopts);
    free(p->shortopts);
    free(p->argv);
    p->longopts = NULL;
    p->shortopts = NULL;
    p->argv = NULL;
}

int cc_cli_usage_error(const char *command, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "cellclutch %s: ", command);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fprintf(stderr, " (see cellclutch %s --help)\n", command);
    return CC_EXIT_USAGE;
}

int cc_cli_stop_code(int result)
{
    return result == CC_CLI_HELP ? CC_EXIT_OK : CC_EXIT_USAGE;
}

/* The option `text` ("--name" or "--name=value") could not be taken. */
static int bad_long_option(cc_cli_parser *p, const char *text)
{
    const char *name = text + 2;
    size_t len = strcspn(name, "=");
    size_t n = count_options(p->spec);
    const char *candidates[130];
    size_t nc = 0, prefixed = 0;
    for (size_t i = 0; i < n && nc < 128; i++) {
        const cc_cli_option *o = &p->spec->options[i];
        if (strlen(o->name) == len && !strncmp(o->name, name, len)) {
            if (!o->arg) return cc_cli_usage_error(p->command, "--%s takes no value", o->name);
        }
        if (len > 0 && !strncmp(o->name, name, len)) prefixed++;
        candidates[nc++] = o->name;
    }
    candidates[nc++] = "help";
    char word[128];
    snprintf(word, sizeof word, "%.*s", (int)len, name);
    if (prefixed > 1) {
        fprintf(stderr, "cellclutch %s: option '--%s' is ambiguous; it begins", p->command, word);
        for (size_t i = 0; i < n; i++)
            if (!strncmp(p->spec->options[i].name, name, len))
                fprintf(stderr, " --%s", p->spec->options[i].name);
        fprintf(stderr, " (see cellclutch %s --help)\n", p->command);
        return CC_EXIT_USAGE;
    }
    const char *near = cc_cli_suggest(word, candidates, nc);
    if (near)
        fprintf(stderr, "cellclutch %s: unknown option '--%s'; did you mean '--%s'?\n", p->command,
                word, near);
    else
        fprintf(stderr, "cellclutch %s: unknown option '--%s' (see cellclutch %s --help)\n",
                p->command, word, p->command);
    return CC_EXIT_USAGE;
}

int cc_cli_next(cc_cli_parser *p, const char **arg)
{
    *arg = NULL;
    int c;
    /* the operands, in order, to the front of the caller's argv: they stay
     * there after cc_cli_parser_free (a slot is written only after getopt
     * has read the argument it held, from the copy) */
    while ((c = getopt_long(p->argc, p->argv, p->shortopts, p->longopts, NULL)) == 1)
        p->caller_argv[p->n_operands++] = optarg;
    if (c == -1) {
        /* after "--", the rest are operands */
        while (optind < p->argc)
            p->caller_argv[p->n_operands++] = p->argv[optind++];
        p->operands = p->caller_argv;
        return CC_CLI_END;
    }
    const char *text = optind > 0 && optind <= p->argc ? p->argv[optind - 1] : "";
    if (c == 'h') {
        cc_cli_print_help(stdout, p->command, p->spec);
        return CC_CLI_HELP;
    }
    if (c == ':') {
        const char *opt = text;
        char shortname[3] = {'-', (char)optopt, 0};
        if (strncmp(text, "--", 2) != 0) opt = shortname;
        const cc_cli_option *o = NULL;
        for (size_t i = 0; i < count_options(p->spec); i++)
            if (p->spec->options[i].id == optopt) o = &p->spec->options[i];
        fprintf(stderr, "cellclutch %s: %s needs a value%s%s%s (see cellclutch %s --help)\n",
                p->command, opt, o ? " (" : "", o ? o->arg : "", o ? ")" : "", p->command);
        return CC_CLI_BAD;
    }
    if (c == '?') {
        if (strncmp(text, "--", 2) != 0) {
            cc_cli_usage_error(p->command, "unknown option '-%c'", optopt ? optopt : '?');
            return CC_CLI_BAD;
        }
        bad_long_option(p, text);
        return CC_CLI_BAD;
    }
    *arg = optarg;
    return c;
}

/* ---- help -------------------------------------------------------------------- */

/* "-o, --output OUT.h5" or "    --seed N". */
static void option_label(char *buf, size_t size, const cc_cli_option *o)
{
    char shortname[8] = "    ";
    if (is_letter(o->id)) snprintf(shortname, sizeof shortname, "-%c, ", o->id);
    snprintf(buf, size, "%s--%s%s%s", shortname, o->name, o->arg ? " " : "", o->arg ? o->arg : "");
}

void cc_cli_print_help(FILE *out, const char *command, const cc_cli_spec *spec)
{
    fprintf(out, "usage: cellclutch %s %s\n\n%c%s.\n", command, spec->usage,
            toupper((unsigned char)spec->summary[0]), spec->summary + 1);
    fprintf(out, "\noptions:\n");
    size_t n = count_options(spec);
    for (size_t i = 0; i <= n; i++) {
        static const cc_cli_option help = {"help", 'h', NULL, "print this help and exit", NULL};
        const cc_cli_option *o = i < n ? &spec->options[i] : &help;
        char label[96];
        option_label(label, sizeof label, o);
        if (strlen(label) <= 26)
            fprintf(out, "  %-26s  ", label);
        else
            fprintf(out, "  %s\n  %-26s  ", label, "");
        /* continuation lines of the help line up with its first */
        for (const char *h = o->help; *h; h++) {
            fputc(*h, out);
            if (*h == '\n') fprintf(out, "  %-26s  ", "");
        }
        fputc('\n', out);
    }
    if (spec->details || spec->more) fputc('\n', out);
    if (spec->details) fputs(spec->details, out);
    if (spec->more) spec->more(out);
}

static const char exit_status_text[] =
    "Exit status: 0 success, 1 runtime failure, 2 bad input (an unknown command or\n"
    "option, a wrong value, an invalid model, a missing or invalid input file);\n"
    "130 or 143 when SIGINT or SIGTERM stopped a run (what it computed is kept,\n"
    "marked incomplete).\n";

void cc_cli_print_global_help(FILE *out)
{
    fprintf(out, "usage: cellclutch COMMAND [ARGS]\n"
                 "       cellclutch help COMMAND      the options of COMMAND (or COMMAND --help)\n"
                 "\ncommands:\n");
    for (size_t i = 0; i < cc_cli_n_commands; i++) {
        const cc_cli_command *c = &cc_cli_commands[i];
        if (hidden(c) || !c->spec) continue;
        fprintf(out, "  %s %.*s\n        %s\n", c->name, (int)strcspn(c->spec->usage, "\n"),
                c->spec->usage, c->spec->summary);
    }
    fprintf(out,
            "\n"
            "  --version     print the version and exit\n"
            "  --help, -h    print this help and exit\n"
            "  --man         print the man page (roff)\n"
            "  --completion  print the bash completion script\n"
            "\n%s",
            exit_status_text);
}

/* ---- the man page -------------------------------------------------------------- */

/* Text in roff: backslashes and dashes escaped, a line's leading '.' or '\''
 * made literal. */
static void roff_text(FILE *out, const char *s)
{
    int line_start = 1;
    for (; *s; s++) {
        if (line_start && (*s == '.' || *s == '\'')) fputs("\\&", out);
        line_start = *s == '\n';
        if (*s == '\\')
            fputs("\\e", out);
        else if (*s == '-')
            fputs("\\-", out);
        else
            fputc(*s, out);
    }
}

void cc_cli_print_man(FILE *out)
{
    fprintf(out,
            ".\\\" Generated by `cellclutch --man` from the tables of the command line; do not "
            "edit.\n");
    fprintf(out, ".TH CELLCLUTCH 1 \"\" \"cellclutch %s\" \"User Commands\"\n", CELLCLUTCH_VERSION);
    fprintf(out, ".SH NAME\ncellclutch \\- collective cell motility with the 1\\-D "
                 "molecular\\-clutch model\n");
    fprintf(out, ".SH SYNOPSIS\n.B cellclutch\n.I COMMAND\n[\\fIARGS\\fR]\n.br\n.B cellclutch "
                 "help\n.I COMMAND\n");
    fprintf(out, ".SH DESCRIPTION\ncellclutch simulates collective cell motility in one dimension "
                 "with the molecular\\-clutch model of Deng, Levine, Mao and Sander (2021). A "
                 "model is a YAML file; every swappable mechanism is a plugin.\n");
    fprintf(out, ".SH COMMANDS\n");
    for (size_t i = 0; i < cc_cli_n_commands; i++) {
        const cc_cli_command *c = &cc_cli_commands[i];
        if (hidden(c) || !c->spec) continue;
        fprintf(out, ".SS ");
        roff_text(out, c->name);
        fprintf(out, "\n.nf\n\\fBcellclutch ");
        roff_text(out, c->name);
        fprintf(out, "\\fR ");
        /* a usage of several lines: each line as it is, without the indent */
        for (const char *u = c->spec->usage; *u;) {
            size_t n = strcspn(u, "\n");
            char line[512];
            snprintf(line, sizeof line, "%.*s", (int)n, u);
            roff_text(out, line);
            fputc('\n', out);
            u += n;
            while (*u == '\n' || *u == ' ')
                u++;
        }
        fprintf(out, ".fi\n");
        roff_text(out, c->spec->summary);
        fprintf(out, ".\n");
        for (size_t k = 0; k < count_options(c->spec); k++) {
            const cc_cli_option *o = &c->spec->options[k];
            fprintf(out, ".TP\n");
            if (is_letter(o->id)) fprintf(out, "\\fB\\-%c\\fR, ", o->id);
            fprintf(out, "\\fB\\-\\-");
            roff_text(out, o->name);
            fprintf(out, "\\fR");
            if (o->arg) {
                fprintf(out, " \\fI");
                roff_text(out, o->arg);
                fprintf(out, "\\fR");
            }
            fputc('\n', out);
            roff_text(out, o->help);
            fputc('\n', out);
        }
        if (c->spec->details || c->spec->more) {
            fprintf(out, ".PP\n.nf\n");
            if (c->spec->details) roff_text(out, c->spec->details);
            if (c->spec->more) {
                char *text = NULL;
                size_t len = 0;
                FILE *mem = open_memstream(&text, &len);
                if (mem) {
                    c->spec->more(mem);
                    fclose(mem);
                    if (text) roff_text(out, text);
                    free(text);
                }
            }
            fprintf(out, ".fi\n");
        }
    }
    fprintf(out, ".SH OPTIONS\n.TP\n\\fB\\-\\-version\\fR\nprint the version and exit\n"
                 ".TP\n\\fB\\-\\-help\\fR, \\fB\\-h\\fR\nprint the commands (after a command: its "
                 "options) and exit\n"
                 ".TP\n\\fB\\-\\-man\\fR\nprint this manual page\n"
                 ".TP\n\\fB\\-\\-completion\\fR\nprint the bash completion script\n");
    fprintf(out, ".SH EXIT STATUS\n");
    roff_text(out, exit_status_text);
    fprintf(out, ".SH SEE ALSO\nThe README.md of the cellclutch sources, and models/MODEL.md for "
                 "the model.\n");
}

/* ---- bash completion ------------------------------------------------------------ */

/* What an option's value completes to: "keys", "files" or "" (nothing). */
static const char *value_kind(const cc_cli_option *o)
{
    if (!o->arg) return "";
    if (!strcmp(o->arg, "KEY=VALUE")) return "keys";
    if (strchr(o->arg, '.') || strstr(o->arg, "PATH") || strstr(o->arg, "FILE") ||
        strstr(o->arg, "DIR"))
        return "files";
    return "";
}

void cc_cli_print_completion(FILE *out)
{
    fprintf(out,
            "# bash completion for cellclutch; generated by `cellclutch --completion` from the\n"
            "# tables of the command line. Install as\n"
            "# share/bash-completion/completions/cellclutch, or source it.\n"
            "\n"
            "# The keys --set accepts (of the model named on the line, else the default), and\n"
            "# after mechanisms.KIND.plugin= the plugins of KIND.\n"
            "_cellclutch_set() {\n"
            "    local exe=$1 cur=$2 model=$3 key\n"
            "    if [[ $cur == *=* ]]; then\n"
            "        key=${cur%%%%=*}\n"
            "        if [[ $key == mechanisms.*.plugin ]]; then\n"
            "            local kind=${key#mechanisms.}\n"
            "            kind=${kind%%.plugin}\n"
            "            COMPREPLY=($(compgen -P \"$key=\" -W \"$(\"$exe\" __complete plugins "
            "\"$kind\" 2>/dev/null)\" -- \"${cur#*=}\"))\n"
            "        fi\n"
            "        return\n"
            "    fi\n"
            "    COMPREPLY=($(compgen -W \"$(\"$exe\" __complete keys ${model:+\"$model\"} "
            "2>/dev/null)\" -- "
            "\"$cur\"))\n"
            "    [ ${#COMPREPLY[@]} -gt 0 ] && type compopt >/dev/null 2>&1 && compopt -o nospace "
            "2>/dev/null\n"
            "    return 0\n"
            "}\n"
            "\n"
            "_cellclutch() {\n"
            "    local cur=${COMP_WORDS[COMP_CWORD]} prev=\"\" exe=${COMP_WORDS[0]} model=\"\" w\n"
            "    [ \"$COMP_CWORD\" -gt 0 ] && prev=${COMP_WORDS[COMP_CWORD-1]}\n"
            "    COMPREPLY=()\n"
            "    command -v \"$exe\" >/dev/null 2>&1 || exe=cellclutch\n"
            "    if [ \"$COMP_CWORD\" -le 1 ]; then\n"
            "        COMPREPLY=($(compgen -W \"");
    for (size_t i = 0; i < cc_cli_n_commands; i++)
        if (!hidden(&cc_cli_commands[i])) fprintf(out, "%s ", cc_cli_commands[i].name);
    fprintf(out,
            "help --help --version\" -- \"$cur\"))\n"
            "        return 0\n"
            "    fi\n"
            "    for w in \"${COMP_WORDS[@]:2}\"; do\n"
            "        case $w in *.yaml | *.yml) model=$w ;; esac\n"
            "    done\n"
            "    # KEY=VALUE split at '=' by COMP_WORDBREAKS: --set KEY = VALUE\n"
            "    if [ \"$prev\" = \"=\" ] && [ \"$COMP_CWORD\" -ge 3 ] &&\n"
            "        [ \"${COMP_WORDS[COMP_CWORD-3]}\" = --set ]; then\n"
            "        _cellclutch_set \"$exe\" \"${COMP_WORDS[COMP_CWORD-2]}=$cur\" \"$model\"\n"
            "        COMPREPLY=(\"${COMPREPLY[@]#*=}\")\n"
            "        return 0\n"
            "    fi\n"
            "    case ${COMP_WORDS[1]} in\n");
    fprintf(out, "    help)\n        COMPREPLY=($(compgen -W \"");
    for (size_t i = 0; i < cc_cli_n_commands; i++)
        if (!hidden(&cc_cli_commands[i])) fprintf(out, "%s ", cc_cli_commands[i].name);
    fprintf(out, "\" -- \"$cur\"))\n        ;;\n");
    for (size_t i = 0; i < cc_cli_n_commands; i++) {
        const cc_cli_command *c = &cc_cli_commands[i];
        if (hidden(c) || !c->spec) continue;
        fprintf(out, "    %s)\n        case $prev in\n", c->name);
        size_t n = count_options(c->spec);
        for (size_t k = 0; k < n; k++) {
            const cc_cli_option *o = &c->spec->options[k];
            if (!o->arg) continue;
            fprintf(out, "        --%s", o->name);
            if (is_letter(o->id)) fprintf(out, " | -%c", o->id);
            fprintf(out, ")\n");
            const char *kind = value_kind(o);
            if (o->values) {
                fprintf(out, "            COMPREPLY=($(compgen -W \"");
                o->values(out);
                fprintf(out, "\" -- \"$cur\"))\n");
            } else if (!strcmp(kind, "keys")) {
                fprintf(out, "            _cellclutch_set \"$exe\" \"$cur\" \"$model\"\n");
            } else if (!strcmp(kind, "files")) {
                fprintf(out, "            COMPREPLY=($(compgen -f -- \"$cur\"))\n");
            }
            fprintf(out, "            return 0\n            ;;\n");
        }
        fprintf(out, "        esac\n        if [[ $cur == -* ]]; then\n"
                     "            COMPREPLY=($(compgen -W \"");
        for (size_t k = 0; k < n; k++) {
            const cc_cli_option *o = &c->spec->options[k];
            fprintf(out, "--%s ", o->name);
        }
        fprintf(out, "--help\" -- \"$cur\"))\n");
        const char *ops = c->spec->operands ? c->spec->operands : "files";
        fprintf(out, "        else\n");
        if (!strcmp(ops, "kinds")) {
            fprintf(out, "            COMPREPLY=($(compgen -W \"");
            for (int k = 0; k < CC_KIND_COUNT; k++)
                fprintf(out, "%s ", cc_kind_name((cc_kind)k));
            fprintf(out, "\" -- \"$cur\"))\n");
        } else if (!strcmp(ops, "models")) {
            fprintf(out, "            COMPREPLY=($(compgen -f -X '!*.y*ml' -- \"$cur\") "
                         "$(compgen -d -- \"$cur\"))\n");
        } else if (!strcmp(ops, "plugin-file")) {
            fprintf(out, "            COMPREPLY=($(compgen -f -X '!*.so' -- \"$cur\") "
                         "$(compgen -d -- \"$cur\"))\n");
        } else {
            fprintf(out, "            COMPREPLY=($(compgen -f -- \"$cur\"))\n");
        }
        fprintf(out, "        fi\n        ;;\n");
    }
    fprintf(out, "    esac\n    return 0\n}\n"
                 "complete -F _cellclutch cellclutch\n");
}
