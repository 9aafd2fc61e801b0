/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `cellclutch plot FILE.h5... --what KIND [options]`: draws one figure
 * (plot.h) to PNG, SVG or PDF; by default FILE-KIND.png beside the first
 * file (FILE-KIND-sN.png for a sample N other than 0, FILE-KIND-pN.png for
 * a sweep's point N). A sweep or merged-sweep file is a set of runs, one per
 * point: --point N picks one, and without it the curves and profiles have
 * one curve per point. Several files overlay their curves or profiles,
 * labelled by what differs between them (or --label). The chart kinds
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

enum {
    OPT_WHAT = 256,
    OPT_SAMPLE,
    OPT_POINT,
    OPT_LABEL,
    OPT_SIZE,
    OPT_DPI,
    OPT_FONT_SIZE,
    OPT_TITLE,
    OPT_NO_TITLE,
    OPT_LOGY
};

static void plot_kinds(FILE *out)
{
    fputs("polarity half-length tension traction spring-tension substrate-displacement "
          "strain-energy com speed traction-profile tension-profile scatter errorbar histogram",
          out);
}

static const cc_cli_option plot_options[] = {
    {"what", OPT_WHAT, "KIND", "what to draw (below); required", plot_kinds},
    {"sample", OPT_SAMPLE, "N", "the sample of a kymograph (default 0)", NULL},
    {"point", OPT_POINT, "N", "the point of a sweep file (default: every point, as curves)", NULL},
    {"label", OPT_LABEL, "TEXT",
     "the legend's label of the next curve, once per curve (default: what differs)", NULL},
    {"output", 'o', "FILE", "the picture, .png, .svg or .pdf (default below)", NULL},
    {"size", OPT_SIZE, "WxH", "the page, in in, cm or px, e.g. 6x4in (default 960x640px)", NULL},
    {"dpi", OPT_DPI, "N", "pixels per inch of a PNG (default 96)", NULL},
    {"font-size", OPT_FONT_SIZE, "PT", "the tick labels' size in points; the layout scales (9)",
     NULL},
    {"title", OPT_TITLE, "TEXT", "the title instead of the figure's own", NULL},
    {"no-title", OPT_NO_TITLE, NULL, "draw no title", NULL},
    {"logy", OPT_LOGY, NULL, "a logarithmic y axis (com, speed, profiles, scatter, errorbar)",
     NULL},
    {0}};

const cc_cli_spec cc_cli_plot_spec = {
    "FILE.h5... --what KIND [--sample N] [--point N] [--label TEXT]... [-o FILE.png|.svg|.pdf]\n"
    "       [--size WxH] [--dpi N] [--font-size PT] [--title TEXT | --no-title] [--logy]\n"
    "       cellclutch plot CHART.csv --what CHART [-o FILE.png|.svg|.pdf] [figure options]",
    "draw a kymograph, the centre of mass or a per-cell profile of runs, or a chart",
    plot_options,
    "  KIND: polarity | half-length | tension | traction | spring-tension |\n"
    "        substrate-displacement | strain-energy (kymographs of one sample, default 0;\n"
    "        the last two of an elastic substrate) | com (centre of mass, mean \xc2\xb1 1 SD\n"
    "        over samples) | speed (centre-of-mass speed) | traction-profile |\n"
    "        tension-profile (per cell from the edges, mean \xc2\xb1 SE over samples, second\n"
    "        half of the run)\n"
    "  FILE: the output of run, or of sweep or merge: a sweep draws its point --point N,\n"
    "        or for com, speed and the profiles one curve per point; several files\n"
    "        overlay their curves, labelled by what differs between them\n"
    "  CHART: scatter | errorbar | histogram, of a CSV file with '# title: ...', '# x: ...',\n"
    "        '# y: ...' (and '# diagonal: yes' for a y = x line) lines, the header\n"
    "        'series,x,y,yerr' and one row per point (models/reproduce_report.py writes them)\n"
    "  default output: FILE-KIND.png beside the first FILE.h5, CHART.png beside CHART.csv\n",
    "files",
    NULL};

static const char kinds_text[] = "polarity, half-length, tension, traction, spring-tension, "
                                 "substrate-displacement, strain-energy, com, speed, "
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
 * FIFO, socket or folder) and none of the inputs under another name. */
static int output_ok(char **inputs, int n, const char *out)
{
    cc_error err = {{0}};
    cc_named_path *paths = calloc((size_t)n + 1, sizeof *paths);
    if (!paths) {
        fprintf(stderr, "cellclutch plot: out of memory\n");
        return 0;
    }
    for (int i = 0; i < n; i++)
        paths[i] = (cc_named_path){"input", inputs[i], 0};
    paths[n] = (cc_named_path){"picture", out, 1};
    int ok = cc_output_target_check("picture", out, &err) == 0 &&
             cc_paths_distinct(paths, (size_t)n + 1, &err) == 0;
    free(paths);
    if (!ok) fprintf(stderr, "cellclutch plot: %s\n", err.message);
    return ok;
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

typedef struct plot_args {
    const char *what, *out, *size;
    long sample, point; /* point -1: every point */
    const char *label[CC_PLOT_MAX_CURVES];
    int n_labels;
    cc_plot_style style;
} plot_args;

/* A number of an option: a whole number >= 0 (whole) or a finite one > 0. */
static int number_of(const char *option, const char *value, int whole, double *v)
{
    char *end;
    errno = 0;
    *v = whole ? (double)strtol(value, &end, 10) : strtod(value, &end);
    if (end == value || *end || errno || (whole ? *v < 0 : !(*v > 0)))
        return cc_cli_usage_error("plot", "%s needs %s, got '%s'", option,
                                  whole ? "a whole number >= 0" : "a number > 0", value);
    return 0;
}

/* The options into a; the operands (files) into *files, *n_files. An exit
 * status to return now, or -1 to go on. */
static int parse(int argc, char **argv, plot_args *a, char ***files, int *n_files)
{
    memset(a, 0, sizeof *a);
    a->point = -1;
    cc_cli_parser p;
    if (cc_cli_parser_init(&p, "plot", &cc_cli_plot_spec, argc, argv) != 0) return CC_EXIT_FAILURE;
    const char *value;
    int c, rc = -1;
    double v;
    while (rc < 0 && (c = cc_cli_next(&p, &value)) >= 0) {
        if (c == OPT_WHAT) a->what = value;
        if (c == 'o') a->out = value;
        if (c == OPT_SIZE) a->size = value;
        if (c == OPT_TITLE) a->style.title = value;
        if (c == OPT_NO_TITLE) a->style.no_title = 1;
        if (c == OPT_LOGY) a->style.logy = 1;
        if (c == OPT_LABEL) {
            if (a->n_labels == CC_PLOT_MAX_CURVES)
                rc = cc_cli_usage_error("plot", "more than %d --label", CC_PLOT_MAX_CURVES);
            else
                a->label[a->n_labels++] = value;
        }
        if (c == OPT_SAMPLE || c == OPT_POINT) {
            if (number_of(c == OPT_SAMPLE ? "--sample" : "--point", value, 1, &v) != 0)
                rc = CC_EXIT_USAGE;
            else
                *(c == OPT_SAMPLE ? &a->sample : &a->point) = (long)v;
        }
        if (c == OPT_DPI || c == OPT_FONT_SIZE) {
            if (number_of(c == OPT_DPI ? "--dpi" : "--font-size", value, 0, &v) != 0)
                rc = CC_EXIT_USAGE;
            else
                *(c == OPT_DPI ? &a->style.dpi : &a->style.font_size) = v;
        }
    }
    *n_files = p.n_operands;
    *files = p.operands;
    cc_cli_parser_free(&p);
    if (rc >= 0) return rc;
    if (c != CC_CLI_END) return cc_cli_stop_code(c);
    if (*n_files == 0 || !a->what)
        return cc_cli_usage_error(
            "plot", "%s", *n_files == 0 ? "no output file given" : "--what KIND is required");
    cc_error err = {{0}};
    if (a->size &&
        cc_plot_parse_size(a->size, a->style.dpi, &a->style.width, &a->style.height, &err) != 0)
        return cc_cli_usage_error("plot", "%s", err.message);
    if (cc_plot_style_check(&a->style, &a->style, &err) != 0)
        return cc_cli_usage_error("plot", "%s", err.message);
    return -1;
}

/* The default picture: FILE-KIND[-pN][-sN].png beside the first file,
 * CHART.png beside a chart. 0, or an exit status. */
static int default_name(const plot_args *a, const char *path, char *buf, size_t size)
{
    size_t len = strlen(path);
    int chart = ends_with(path, ".csv");
    if (chart) len -= 4;
    if (!chart && len > 3 && !strcmp(path + len - 3, ".h5")) len -= 3;
    char suffix[64] = "";
    if (!chart && a->point >= 0) snprintf(suffix, sizeof suffix, "-p%ld", a->point);
    if (!chart && a->sample != 0)
        snprintf(suffix + strlen(suffix), sizeof suffix - strlen(suffix), "-s%ld", a->sample);
    if (snprintf(buf, size, "%.*s%s%s%s.png", (int)len, path, chart ? "" : "-",
                 chart ? "" : a->what, suffix) >= (int)size) {
        fprintf(stderr, "cellclutch plot: file name too long\n");
        return CC_EXIT_USAGE;
    }
    return 0;
}

static int draw_chart(const plot_args *a, const char *path, const char *out)
{
    if (a->sample != 0 || a->point >= 0 || a->n_labels > 0) {
        fprintf(stderr, "cellclutch plot: %s does not apply to a chart\n",
                a->sample != 0  ? "--sample"
                : a->point >= 0 ? "--point"
                                : "--label");
        return CC_EXIT_USAGE;
    }
    cc_error err = {{0}};
    int rc = cc_plot_chart_style(path, a->what, out, &a->style, &err);
    cc_plot_release_caches();
    return finish(rc, out, &err);
}

/* The runs drawn: every file, a sweep's point --point or all its points. */
typedef struct inputs {
    int n;
    cc_plot_source src[CC_PLOT_MAX_CURVES];
    cc_plot_facts *facts; /* n */
    char label[CC_PLOT_MAX_CURVES][CC_PLOT_LABEL_SIZE];
    char name[1024];
} inputs;

static void inputs_free(inputs *in)
{
    for (int i = 0; i < in->n; i++)
        cc_h5r_close(in->src[i].r);
    free(in->facts);
    in->n = 0;
}

/* Open the runs of files[0 .. n_files-1] into in: 0, or an exit status. */
static int open_inputs(const plot_args *a, char **files, int n_files, inputs *in)
{
    int kymo = cc_plot_is_kymograph(a->what);
    cc_error err = {{0}};
    in->facts = calloc(CC_PLOT_MAX_CURVES, sizeof *in->facts);
    if (!in->facts) {
        fprintf(stderr, "cellclutch plot: out of memory\n");
        return CC_EXIT_FAILURE;
    }
    for (int k = 0; k < n_files; k++) {
        const char *path = files[k];
        long points = cc_h5r_points(path, &err);
        if (points < 0) return open_failed(&err);
        if (points == 0 && a->point >= 0) {
            fprintf(stderr,
                    "cellclutch plot: --point %ld: %s is the file of one run, not a sweep\n",
                    a->point, path);
            return CC_EXIT_USAGE;
        }
        if (points > 0 && a->point >= points) {
            fprintf(stderr, "cellclutch plot: --point %ld: %s holds points 0 ... %ld\n", a->point,
                    path, points - 1);
            return CC_EXIT_USAGE;
        }
        if (points > 0 && a->point < 0 && kymo) {
            fprintf(stderr,
                    "cellclutch plot: %s is a sweep of %ld points; a kymograph draws one: choose "
                    "it with --point N (0 ... %ld)\n",
                    path, points, points - 1);
            return CC_EXIT_USAGE;
        }
        long first = points == 0 ? -1 : a->point >= 0 ? a->point : 0;
        long last = points == 0 ? -1 : a->point >= 0 ? a->point : points - 1;
        for (long pt = first; pt <= last; pt++) {
            if (in->n == CC_PLOT_MAX_CURVES) {
                fprintf(stderr,
                        "cellclutch plot: more than %d runs to draw (files and sweep points); "
                        "choose a point with --point N or fewer files\n",
                        CC_PLOT_MAX_CURVES);
                return CC_EXIT_USAGE;
            }
            cc_h5r *r = pt < 0 ? cc_h5r_open(path, &err) : cc_h5r_open_point(path, pt, 0, &err);
            if (!r) return open_failed(&err);
            in->src[in->n] = (cc_plot_source){r, path, NULL, NULL};
            in->n++;
            int rc = cc_plot_facts_read(&in->facts[in->n - 1], path, r, &err);
            if (rc != 0) {
                fprintf(stderr, "cellclutch plot: %s\n", err.message);
                return rc == CC_PLOT_BAD_DATA ? CC_EXIT_USAGE : CC_EXIT_FAILURE;
            }
        }
    }
    return 0;
}

int cc_cli_plot(int argc, char **argv)
{
    plot_args a;
    char **files;
    int n_files;
    int rc = parse(argc, argv, &a, &files, &n_files);
    if (rc >= 0) return rc;
    const char *what = a.what, *path = files[0];
    char default_out[4096];
    if (!a.out) {
        if ((rc = default_name(&a, path, default_out, sizeof default_out)) != 0) return rc;
        a.out = default_out;
    }
    int known = cc_plot_is_profile(what) || cc_plot_is_chart(what) || cc_plot_is_kymograph(what) ||
                cc_plot_is_curve(what);
    if (!known) {
        fprintf(stderr, "cellclutch plot: unknown --what '%s'; expected one of %s\n", what,
                kinds_text);
        return CC_EXIT_USAGE;
    }
    int chart = cc_plot_is_chart(what);
    for (int k = 0; k < n_files; k++) {
        int csv = ends_with(files[k], ".csv");
        if (chart != csv) {
            fprintf(stderr,
                    chart ? "cellclutch plot: --what %s draws a chart CSV file (NAME.csv), not "
                            "'%s'\n"
                          : "cellclutch plot: --what %s draws an HDF5 output of `cellclutch "
                            "run`, not the CSV file '%s'\n",
                    what, files[k]);
            return CC_EXIT_USAGE;
        }
        int input = input_status(files[k]);
        if (input != CC_EXIT_OK) return input;
    }
    if (chart && n_files > 1)
        return cc_cli_usage_error("plot", "a chart draws one CSV file ('%s', '%s')", files[0],
                                  files[1]);
    if (a.style.logy && (cc_plot_is_kymograph(what) || !strcmp(what, "histogram")))
        return cc_cli_usage_error("plot", "--logy does not apply to --what %s", what);
    if (!output_ok(files, n_files, a.out)) return CC_EXIT_USAGE;
    if (cc_plot_format_of(a.out) < 0) {
        fprintf(stderr, "cellclutch plot: -o %s: the name must end in .png, .svg or .pdf\n", a.out);
        return CC_EXIT_USAGE;
    }
    if (chart) return draw_chart(&a, path, a.out);

    inputs in = {0};
    rc = open_inputs(&a, files, n_files, &in);
    if (rc == 0 && in.n > 1 && cc_plot_is_kymograph(what)) {
        fprintf(stderr, "cellclutch plot: a kymograph draws one run; --what com, speed, "
                        "traction-profile and tension-profile overlay several\n");
        rc = CC_EXIT_USAGE;
    }
    if (rc == 0 && a.n_labels > 0 && a.n_labels != in.n) {
        fprintf(stderr, "cellclutch plot: %d --label for %d curve(s): give one per curve\n",
                a.n_labels, in.n);
        rc = CC_EXIT_USAGE;
    }
    if (rc == 0 && a.sample >= cc_h5r_get_info(in.src[0].r)->samples) {
        fprintf(stderr, "cellclutch plot: --sample %ld: %s holds samples 0 ... %ld\n", a.sample,
                path, cc_h5r_get_info(in.src[0].r)->samples - 1);
        rc = CC_EXIT_USAGE;
    }
    if (rc != 0) {
        inputs_free(&in);
        return rc;
    }
    cc_plot_title_name(in.facts, in.n, in.name, sizeof in.name);
    const char *names[CC_PLOT_MAX_CURVES];
    for (int i = 0; i < in.n; i++)
        names[i] = in.src[i].file;
    cc_plot_labels(in.facts, in.n, names, in.label);
    for (int i = 0; i < in.n; i++) {
        if (a.n_labels > 0) snprintf(in.label[i], sizeof in.label[i], "%s", a.label[i]);
        in.src[i].label = in.label[i];
        if (in.n == 1) in.src[i].name = in.name;
    }
    cc_error err = {{0}};
    if (cc_plot_is_curve(what))
        rc = cc_plot_curves(in.src, in.n, in.name, what, a.out, &a.style, &err);
    else if (cc_plot_is_profile(what))
        rc = cc_plot_profiles(in.src, in.n, in.name, what, a.out, &a.style, &err);
    else
        rc = cc_plot_figure_style(&in.src[0], what, a.sample, a.out, &a.style, &err);
    if (rc == 0 && cc_plot_is_substrate(what) &&
        cc_plot_substrate_rigid(&in.src[0], a.sample, &err) == 1)
        fprintf(stderr, "cellclutch plot: warning: %s: %s (every value drawn is 0)\n", path,
                CC_PLOT_RIGID_NOTE);
    inputs_free(&in);
    cc_plot_release_caches();
    return finish(rc, a.out, &err);
}
