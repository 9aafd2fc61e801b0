/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `cellclutch analyze OUT.h5 [B.h5] --what KIND [--point N[,M]] [--json]`:
 * the paper's observables (analyze.h) of a run, of a sweep's points (one
 * row per point), or of two runs side by side (analyze_files.h), as a
 * readable table or as JSON for scripts. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "analyze.h"
#include "analyze_files.h"
#include "cli.h"
#include "cli_table.h"
#include "h5_read.h"
#include "observables.h"

enum {
    OPT_WHAT = 256,
    OPT_JSON,
    OPT_INCOMPLETE,
    OPT_TRANSIENT,
    OPT_TIMES,
    OPT_CELLS,
    OPT_V1,
    OPT_T_CYCLE,
    OPT_STALLED,
    OPT_STATIC_SPEED,
    OPT_POINT
};

static void analyze_kinds(FILE *out);
static void analyze_observables(FILE *out);

static const cc_cli_option analyze_options_table[] = {
    {"what", OPT_WHAT, "KIND", "the observable (below); required", analyze_kinds},
    {"json", OPT_JSON, NULL, "print one JSON object instead of a table", NULL},
    {"point", OPT_POINT, "N[,M]",
     "of a sweep file, point N only (default: every point, one row each);\n"
     "comparing two files, point N of the first and M of the second (N alone:\n"
     "point N of each that is a sweep's)",
     NULL},
    {"incomplete", OPT_INCOMPLETE, NULL, "also read the output of a run stopped by a signal", NULL},
    {"transient", OPT_TRANSIENT, "MIN", "speed: time left out at the start (default 10 min)", NULL},
    {"times", OPT_TIMES, "N", "com: rows of the table (default 11)", NULL},
    {"cells", OPT_CELLS, "N",
     "traction-profile, tension-profile: cells from each edge (default 12)", NULL},
    {"v1", OPT_V1, "V", "release-wave: single-cell speed for the theories, um/min", NULL},
    {"t-cycle", OPT_T_CYCLE, "T",
     "release-wave, division-wave: cycle time for the division-wave\n"
     "estimate (l0 + T_s/k + 2 L0)/T_cycle, min",
     NULL},
    {"stalled", OPT_STALLED, "MIN",
     "division-wave: a cell counts when it has not protruded for this\n"
     "long before the division (default 2 min)",
     NULL},
    {"static-speed", OPT_STATIC_SPEED, "V",
     "domains: a sample is static when its centre of mass moves slower\n"
     "than V over the last quarter of the run (default 0.5 um/min)",
     NULL},
    {0}};

const cc_cli_spec cc_cli_analyze_spec = {"OUT.h5 [B.h5] --what KIND [--json] [OPTION]...",
                                         "the paper's observables of a run, of a sweep's points "
                                         "or of two runs side by side, as a table or JSON",
                                         analyze_options_table,
                                         NULL,
                                         "files",
                                         analyze_observables};

typedef struct analyze_options {
    const char *path, *path_b, *what;
    long point, point_b; /* CC_ANALYZE_EVERY_POINT: not given */
    int json;
    cc_analyze_options an; /* what the observable reads (observables.h) */
} analyze_options;

static int parse_number(const char *opt, const char *text, double *out)
{
    char *end;
    double v = text ? strtod(text, &end) : 0;
    if (!text || end == text || *end || !isfinite(v)) {
        fprintf(stderr, "cellclutch analyze: --%s needs a number, got '%s'\n", opt,
                text ? text : "");
        return CC_EXIT_USAGE;
    }
    *out = v;
    return 0;
}

/* "N" or "N,M": whole numbers >= 0 (M defaults to N). */
static int parse_points(const char *text, long *a, long *b)
{
    char *end;
    errno = 0;
    long n = text ? strtol(text, &end, 10) : -1;
    long m = n;
    if (text && end != text && *end == ',') {
        const char *second = end + 1;
        m = strtol(second, &end, 10);
        if (end == second) m = -1;
    }
    if (!text || end == text || *end || errno || n < 0 || m < 0) {
        fprintf(stderr,
                "cellclutch analyze: --point needs N or N,M (whole numbers >= 0), got '%s'\n",
                text ? text : "");
        return -1;
    }
    *a = n;
    *b = m;
    return 0;
}

static int parse(int argc, char **argv, analyze_options *o, int *done)
{
    *done = 0;
    *o = (analyze_options){.point = CC_ANALYZE_EVERY_POINT, .point_b = CC_ANALYZE_EVERY_POINT};
    cc_analyze_options_init(&o->an);
    cc_cli_parser p;
    if (cc_cli_parser_init(&p, "analyze", &cc_cli_analyze_spec, argc, argv) != 0)
        return CC_EXIT_FAILURE;
    const char *next;
    int c;
    while ((c = cc_cli_next(&p, &next)) >= 0) {
        double v = 0;
        const char *a = "";
        for (size_t i = 0; analyze_options_table[i].name; i++)
            if (analyze_options_table[i].id == c) a = analyze_options_table[i].name;
        if (c == OPT_JSON) {
            o->json = 1;
        } else if (c == OPT_INCOMPLETE) {
            o->an.incomplete = 1;
        } else if (c == OPT_WHAT) {
            o->what = next;
        } else if (c == OPT_POINT) {
            if (parse_points(next, &o->point, &o->point_b) != 0) {
                c = CC_CLI_BAD;
                break;
            }
        } else {
            if (parse_number(a, next, &v) != 0) break;
            if (c == OPT_TRANSIENT) o->an.transient = v;
            if (c == OPT_V1) o->an.v1 = v;
            if (c == OPT_T_CYCLE) o->an.t_cycle = v;
            if (c == OPT_STALLED) o->an.stalled = v;
            if (c == OPT_STATIC_SPEED) o->an.static_speed = v;
            /* physical quantities: a speed or a cycle time must be positive, a
             * duration or a threshold not negative */
            int positive = c == OPT_V1 || c == OPT_T_CYCLE;
            if ((positive && !(v > 0)) || (!positive && v < 0)) {
                fprintf(stderr, "cellclutch analyze: --%s needs a number %s 0, got '%s'\n", a,
                        positive ? ">" : ">=", next);
                c = CC_CLI_BAD;
                break;
            }
            if ((c == OPT_TIMES || c == OPT_CELLS) && (v < 1 || v != floor(v))) {
                fprintf(stderr, "cellclutch analyze: --%s needs a whole number >= 1\n", a);
                c = CC_CLI_BAD;
                break;
            }
            if (c == OPT_TIMES) o->an.times = (long)v;
            if (c == OPT_CELLS) o->an.cells = (long)v;
        }
    }
    int n_operands = p.n_operands;
    char **operands = p.operands;
    cc_cli_parser_free(&p);
    if (c >= 0) return CC_EXIT_USAGE; /* a bad number */
    if (c != CC_CLI_END) {
        *done = 1;
        return cc_cli_stop_code(c);
    }
    if (n_operands > 2)
        return cc_cli_usage_error("analyze", "more than two files ('%s', '%s', '%s')", operands[0],
                                  operands[1], operands[2]);
    if (n_operands >= 1) o->path = operands[0];
    if (n_operands == 2) o->path_b = operands[1];
    if (!o->path || !o->what)
        return cc_cli_usage_error("analyze", "%s",
                                  !o->path ? "no output file given" : "--what KIND is required");
    return 0;
}

/* The table or JSON reached standard output (a full disk, a closed pipe or
 * /dev/full is a failure, exit 1); code otherwise. */
static int stdout_flushed(int code)
{
    if (fflush(stdout) == 0 && !ferror(stdout)) return code;
    fprintf(stderr, "cellclutch analyze: cannot write to standard output: %s\n", strerror(errno));
    return CC_EXIT_FAILURE;
}

static void analyze_kinds(FILE *out)
{
    for (size_t i = 0; i < cc_n_observables; i++)
        fprintf(out, "%s%s", i ? " " : "", cc_observables[i].name);
}

static void analyze_observables(FILE *out)
{
    fprintf(out, "KIND:\n");
    for (size_t i = 0; i < cc_n_observables; i++)
        fprintf(out, "  %-17s %s\n", cc_observables[i].name, cc_observables[i].help);
}

/* The row named what, or NULL with the message printed. */
static const cc_observable *find_observable(const char *what)
{
    const cc_observable *ob = cc_observable_find(what);
    if (ob) return ob;
    const char *names[16];
    for (size_t i = 0; i < cc_n_observables; i++) {
        names[i] = cc_observables[i].name;
    }
    const char *near = cc_cli_suggest(what, names, cc_n_observables);
    fprintf(stderr, "cellclutch analyze: unknown --what '%s'; ", what);
    if (near) fprintf(stderr, "did you mean '%s'? ", near);
    fprintf(stderr, "expected one of ");
    for (size_t i = 0; i < cc_n_observables; i++)
        fprintf(stderr, "%s%s", i ? ", " : "", names[i]);
    fputc('\n', stderr);
    return NULL;
}

/* Say so when the file is of a run (or sweep) stopped by a signal. */
static void warn_interrupted(const analyze_options *o)
{
    if (!o->an.incomplete) return;
    cc_error err = {{0}};
    long points = cc_h5r_points(o->path, &err);
    cc_h5r *r = points > 0 ? cc_h5r_open_point(o->path, o->point >= 0 ? o->point : 0, 1, &err)
                           : cc_h5r_open_ex(o->path, 1, &err);
    if (r && cc_h5r_get_info(r)->interrupted)
        fprintf(stderr,
                "cellclutch analyze: warning: %s is the incomplete output of a run stopped by "
                "signal %d; its last samples end early\n",
                o->path, cc_h5r_get_info(r)->signal);
    cc_h5r_close(r);
}

int cc_cli_analyze(int argc, char **argv)
{
    analyze_options o;
    int done;
    int code = parse(argc, argv, &o, &done);
    if (code || done) return code;
    const cc_observable *what = find_observable(o.what);
    if (!what) return CC_EXIT_USAGE;
    cc_error err = {{0}};
    int rc;
    if (o.path_b) {
        /* --point N (one number) picks a point of each file that is a sweep's */
        if (o.point == o.point_b && o.point >= 0) {
            if (cc_h5r_points(o.path, &err) == 0) o.point = CC_ANALYZE_EVERY_POINT;
            if (cc_h5r_points(o.path_b, &err) == 0) o.point_b = CC_ANALYZE_EVERY_POINT;
        }
        rc = cc_analyze_compare(o.path, o.point, o.path_b, o.point_b, what, &o.an, o.json, stdout,
                                stderr, &err);
    } else {
        if (o.point_b != o.point) {
            fprintf(stderr, "cellclutch analyze: --point N,M is for two files; one was given\n");
            return CC_EXIT_USAGE;
        }
        warn_interrupted(&o);
        rc = cc_analyze_path(o.path, o.point, what, &o.an, o.json, stdout, stderr, &err);
    }
    /* a file that is missing, unreadable or no valid output is bad input */
    code = rc == 0 ? CC_EXIT_OK : rc == CC_ANALYZE_OUTPUT_FAILED ? CC_EXIT_FAILURE : CC_EXIT_USAGE;
    if (rc == CC_ANALYZE_BAD_INPUT && err.message[0])
        fprintf(stderr, "cellclutch analyze: %s\n", err.message);
    return stdout_flushed(code);
}
