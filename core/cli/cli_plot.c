/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `cellclutch plot OUT.h5 --what KIND [--sample N] [-o FILE]`: draws one
 * figure (plot.h) to PNG, SVG or PDF; by default OUT-KIND.png beside the
 * HDF5 file (OUT-KIND-sN.png for a sample N other than 0). The chart kinds
 * read a CSV file instead (`cellclutch plot CHART.csv --what scatter`,
 * written by models/reproduce_report.py) and default to CHART.png. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "cli_table.h"
#include "h5_read.h"
#include "paths.h"
#include "plot.h"
#include "temp_file.h"

enum { OPT_WHAT = 256, OPT_SAMPLE };

static void plot_kinds(FILE *out)
{
    fputs("polarity half-length tension traction spring-tension com traction-profile "
          "tension-profile scatter errorbar histogram",
          out);
}

static const cc_cli_option plot_options[] = {
    {"what", OPT_WHAT, "KIND", "what to draw (below); required", plot_kinds},
    {"sample", OPT_SAMPLE, "N", "the sample of a kymograph (default 0)", NULL},
    {"output", 'o', "FILE", "the picture, .png, .svg or .pdf (default below)", NULL},
    {0}};

const cc_cli_spec cc_cli_plot_spec = {
    "OUT.h5 --what KIND [--sample N] [-o FILE.png|.svg|.pdf]\n"
    "       cellclutch plot CHART.csv --what CHART [-o FILE.png|.svg|.pdf]",
    "draw a kymograph, the centre of mass or a per-cell profile of a run, or a chart",
    plot_options,
    "  KIND: polarity | half-length | tension | traction | spring-tension (kymographs of\n"
    "        one sample, default 0) | com (centre of mass, mean \xc2\xb1 1 SD over samples) |\n"
    "        traction-profile | tension-profile (per cell from the edges, mean \xc2\xb1 SE\n"
    "        over samples, second half of the run)\n"
    "  CHART: scatter | errorbar | histogram, of a CSV file with '# title: ...', '# x: ...',\n"
    "        '# y: ...' (and '# diagonal: yes' for a y = x line) lines, the header\n"
    "        'series,x,y,yerr' and one row per point (models/reproduce_report.py writes them)\n"
    "  default output: OUT-KIND.png beside OUT.h5, CHART.png beside CHART.csv\n",
    "files",
    NULL};

static const char kinds_text[] = "polarity, half-length, tension, traction, spring-tension, com, "
                                 "traction-profile, tension-profile (of an HDF5 output), "
                                 "scatter, errorbar, histogram (of a chart CSV)";

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    return n >= m && !strcmp(s + n - m, suffix);
}

/* The input is a file that can be read to its end: a FIFO, a device or a
 * folder is refused before anything opens it (opening a FIFO would wait
 * for a writer); so is a missing file. All are bad input (2). */
static int input_status(const char *path)
{
    struct stat st;
    if (stat(path, &st) != 0) {
        fprintf(stderr, "cellclutch plot: %s: cannot open: %s\n", path, strerror(errno));
        return CC_EXIT_USAGE;
    }
    if (!S_ISREG(st.st_mode)) {
        fprintf(stderr, "cellclutch plot: %s: not a regular file (a folder, FIFO or device)\n",
                path);
        return CC_EXIT_USAGE;
    }
    return CC_EXIT_OK;
}

/* The picture may be written: a regular file or a new name (not a device,
 * FIFO, socket or folder) and not the input itself under another name. */
static int output_ok(const char *input, const char *out)
{
    cc_error err = {{0}};
    const cc_named_path paths[2] = {{"input", input, 0}, {"picture", out, 1}};
    if (cc_output_target_check("picture", out, &err) != 0 ||
        cc_paths_distinct(paths, 2, &err) != 0) {
        fprintf(stderr, "cellclutch plot: %s\n", err.message);
        return 0;
    }
    return 1;
}

/* The exit status of a drawing function's result: data that cannot be
 * drawn is bad input, anything else a failure. */
static int finish(int rc, const char *out, const cc_error *err)
{
    if (rc == 0) {
        printf("wrote %s\n", out);
        return CC_EXIT_OK;
    }
    fprintf(stderr, "cellclutch plot: %s\n", err->message);
    return rc == CC_PLOT_BAD_DATA ? CC_EXIT_USAGE : CC_EXIT_FAILURE;
}

/* An HDF5 file that does not open as an output, is missing or cannot be
 * read is bad input. */
static int open_failed(const cc_error *err)
{
    fprintf(stderr, "cellclutch plot: %s\n", err->message);
    return CC_EXIT_USAGE;
}

int cc_cli_plot(int argc, char **argv)
{
    const char *path = NULL, *what = NULL, *out = NULL;
    long sample = 0;
    cc_cli_parser p;
    if (cc_cli_parser_init(&p, "plot", &cc_cli_plot_spec, argc, argv) != 0) return CC_EXIT_FAILURE;
    const char *value;
    int c;
    while ((c = cc_cli_next(&p, &value)) >= 0) {
        if (c == OPT_WHAT) what = value;
        if (c == 'o') out = value;
        if (c == OPT_SAMPLE) {
            char *end;
            sample = strtol(value, &end, 10);
            if (end == value || *end || sample < 0) {
                cc_cli_parser_free(&p);
                return cc_cli_usage_error("plot", "--sample needs a whole number >= 0, got '%s'",
                                          value);
            }
        }
    }
    int n_operands = p.n_operands;
    char **operands = p.operands;
    cc_cli_parser_free(&p);
    if (c != CC_CLI_END) return cc_cli_stop_code(c);
    if (n_operands > 1)
        return cc_cli_usage_error("plot", "more than one file ('%s', '%s')", operands[0],
                                  operands[1]);
    if (n_operands == 1) path = operands[0];
    if (!path || !what)
        return cc_cli_usage_error("plot", "%s",
                                  !path ? "no output file given" : "--what KIND is required");
    char default_out[4096];
    if (!out) {
        size_t len = strlen(path);
        int chart = ends_with(path, ".csv");
        if (chart) len -= 4;
        if (len > 3 && !strcmp(path + len - 3, ".h5")) len -= 3;
        char suffix[32] = "";
        if (sample != 0) snprintf(suffix, sizeof suffix, "-s%ld", sample);
        if (snprintf(default_out, sizeof default_out, "%.*s%s%s%s.png", (int)len, path,
                     chart ? "" : "-", chart ? "" : what, suffix) >= (int)sizeof default_out) {
            fprintf(stderr, "cellclutch plot: file name too long\n");
            return CC_EXIT_USAGE;
        }
        out = default_out;
    }
    static const char *const kinds[] = {"polarity", "half-length",    "tension",
                                        "traction", "spring-tension", "com"};
    int known = cc_plot_is_profile(what) || cc_plot_is_chart(what);
    for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++)
        known |= !strcmp(what, kinds[k]);
    if (!known) {
        fprintf(stderr, "cellclutch plot: unknown --what '%s'; expected one of %s\n", what,
                kinds_text);
        return CC_EXIT_USAGE;
    }
    int chart = cc_plot_is_chart(what), csv = ends_with(path, ".csv");
    if (chart != csv) {
        fprintf(stderr,
                chart ? "cellclutch plot: --what %s draws a chart CSV file (NAME.csv), not '%s'\n"
                      : "cellclutch plot: --what %s draws an HDF5 output of `cellclutch run`, "
                        "not the CSV file '%s'\n",
                what, path);
        return CC_EXIT_USAGE;
    }
    int input = input_status(path);
    if (input != CC_EXIT_OK) return input;
    if (!output_ok(path, out)) return CC_EXIT_USAGE;
    if (cc_plot_format_of(out) < 0) {
        fprintf(stderr, "cellclutch plot: -o %s: the name must end in .png, .svg or .pdf\n", out);
        return CC_EXIT_USAGE;
    }
    cc_error err = {{0}};
    if (chart) {
        if (sample != 0) {
            fprintf(stderr, "cellclutch plot: --sample does not apply to a chart\n");
            return CC_EXIT_USAGE;
        }
        int rc = cc_plot_chart(path, what, out, &err);
        cc_plot_release_caches();
        return finish(rc, out, &err);
    }
    cc_h5r *r = cc_h5r_open(path, &err);
    if (!r) return open_failed(&err);
    if (sample >= cc_h5r_get_info(r)->samples) {
        fprintf(stderr, "cellclutch plot: --sample %ld: %s holds samples 0 ... %ld\n", sample, path,
                cc_h5r_get_info(r)->samples - 1);
        cc_h5r_close(r);
        return CC_EXIT_USAGE;
    }
    int rc = cc_plot_is_profile(what) ? cc_plot_profile(r, path, what, out, &err)
                                      : cc_plot_figure(r, path, what, sample, out, &err);
    cc_h5r_close(r);
    cc_plot_release_caches();
    return finish(rc, out, &err);
}
