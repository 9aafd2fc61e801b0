/* `cellclutch plot OUT.h5 --what KIND [--sample N] [-o FILE]`: draws one
 * figure (plot.h) to PNG, SVG or PDF; by default OUT-KIND.png beside the
 * HDF5 file (OUT-KIND-sN.png for a sample N other than 0). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "h5_read.h"
#include "plot.h"

static const char plot_usage[] =
    "usage: cellclutch plot OUT.h5 --what KIND [--sample N] [-o FILE.png|.svg|.pdf]\n"
    "  KIND: polarity | half-length | tension | traction | spring-tension (kymographs of\n"
    "        one sample, default 0) | com (centre of mass, mean ± 1 SD over samples)\n"
    "  default output: OUT-KIND.png beside OUT.h5\n";

int cc_cli_plot(int argc, char **argv)
{
    const char *path = NULL, *what = NULL, *out = NULL;
    long sample = 0;
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i], *next = i + 1 < argc ? argv[i + 1] : NULL;
        if ((!strcmp(a, "--what") || !strcmp(a, "-o") || !strcmp(a, "--output") ||
             !strcmp(a, "--sample")) &&
            !next) {
            fprintf(stderr, "cellclutch plot: %s needs a value\n\n%s", a, plot_usage);
            return CC_EXIT_USAGE;
        }
        if (!strcmp(a, "--what")) {
            what = argv[++i];
        } else if (!strcmp(a, "-o") || !strcmp(a, "--output")) {
            out = argv[++i];
        } else if (!strcmp(a, "--sample")) {
            char *end;
            sample = strtol(next, &end, 10);
            if (end == next || *end || sample < 0) {
                fprintf(stderr, "cellclutch plot: --sample needs a whole number >= 0, got '%s'\n",
                        next);
                return CC_EXIT_USAGE;
            }
            i++;
        } else if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            fputs(plot_usage, stdout);
            return CC_EXIT_OK;
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "cellclutch plot: unknown option '%s'\n\n%s", a, plot_usage);
            return CC_EXIT_USAGE;
        } else if (!path) {
            path = a;
        } else {
            fprintf(stderr, "cellclutch plot: more than one file ('%s', '%s')\n", path, a);
            return CC_EXIT_USAGE;
        }
    }
    if (!path || !what) {
        fprintf(stderr, "cellclutch plot: %s\n\n%s",
                !path ? "no output file given" : "--what KIND is required", plot_usage);
        return CC_EXIT_USAGE;
    }
    char default_out[4096];
    if (!out) {
        size_t len = strlen(path);
        if (len > 3 && !strcmp(path + len - 3, ".h5")) len -= 3;
        char suffix[32] = "";
        if (sample != 0) snprintf(suffix, sizeof suffix, "-s%ld", sample);
        if (snprintf(default_out, sizeof default_out, "%.*s-%s%s.png", (int)len, path, what,
                     suffix) >= (int)sizeof default_out) {
            fprintf(stderr, "cellclutch plot: file name too long\n");
            return CC_EXIT_USAGE;
        }
        out = default_out;
    } else if (cc_plot_format_of(out) < 0) {
        fprintf(stderr, "cellclutch plot: -o %s: the name must end in .png, .svg or .pdf\n", out);
        return CC_EXIT_USAGE;
    }
    static const char *const kinds[] = {"polarity", "half-length",    "tension",
                                        "traction", "spring-tension", "com"};
    int known = 0;
    for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++)
        known |= !strcmp(what, kinds[k]);
    if (!known) {
        fprintf(stderr,
                "cellclutch plot: unknown --what '%s'; expected one of polarity, half-length, "
                "tension, traction, spring-tension, com\n",
                what);
        return CC_EXIT_USAGE;
    }
    cc_error err = {{0}};
    cc_h5r *r = cc_h5r_open(path, &err);
    if (!r) {
        fprintf(stderr, "cellclutch plot: %s\n", err.message);
        return CC_EXIT_FAILURE;
    }
    if (sample >= cc_h5r_get_info(r)->samples) {
        fprintf(stderr, "cellclutch plot: --sample %ld: %s holds samples 0 ... %ld\n", sample, path,
                cc_h5r_get_info(r)->samples - 1);
        cc_h5r_close(r);
        return CC_EXIT_USAGE;
    }
    int rc = cc_plot_figure(r, what, sample, out, &err);
    cc_h5r_close(r);
    cc_plot_release_caches();
    if (rc != 0) {
        fprintf(stderr, "cellclutch plot: %s\n", err.message);
        return CC_EXIT_FAILURE;
    }
    printf("wrote %s\n", out);
    return CC_EXIT_OK;
}
