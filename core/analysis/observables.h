/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The observables of `cellclutch analyze` and of libcellclutch's
 * cellclutch_analyze_json, one table (name, what it computes, help) that
 * drives the CLI's usage, dispatch and errors and the library's dispatch,
 * and one writer of each observable's table and JSON, so the command line
 * and the library print the same document. The computations are in
 * analyze.h. */
#ifndef CC_OBSERVABLES_H
#define CC_OBSERVABLES_H

#include <stdio.h>

#include "analyze.h"
#include "cellclutch/error.h"
#include "h5_read.h"
#include "json_writer.h"

/* The options of every observable, with the defaults of
 * cc_analyze_options_init (the CLI's flags and the library's KEY=VALUE
 * options set them). */
typedef struct cc_analyze_options {
    double transient;    /* speed: min left out at the start (10) */
    double v1, t_cycle;  /* release-wave, division-wave: um/min, min (NAN: not given) */
    double stalled;      /* division-wave: min without a protrusion (2) */
    double static_speed; /* domains: um/min (0.5) */
    long times;          /* com: rows (11; 0: every frame) */
    long cells;          /* traction-profile, tension-profile: cells from each edge (12) */
    int incomplete;      /* also read the output of an interrupted run */
} cc_analyze_options;

void cc_analyze_options_init(cc_analyze_options *o);

/* What an observable's writer returns besides 0. */
#define CC_ANALYZE_BAD_INPUT     (-1) /* the file cannot give it (message in err) */
#define CC_ANALYZE_OUTPUT_FAILED (-2) /* the output could not be written */

/* One number that stands for an observable: its mean, SE and count over
 * samples (fits, for division-wave). A row of a sweep's table and of a
 * comparison of two files shows these. */
typedef struct cc_headline {
    char name[48];    /* "v1", "left edge traction", ... */
    const char *unit; /* "um/min"; "" when none */
    cc_stat stat;
    /* on the first headline: what the numbers need said with them (e.g. that
     * the substrate is rigid), shown beside a sweep's row and a comparison's
     * side; NULL when nothing */
    const char *note;
} cc_headline;
#define CC_MAX_HEADLINES 8

typedef struct cc_observable {
    const char *name; /* what --what and cellclutch_analyze_json take */
    /* The observable of r into j (JSON members) when j is not NULL, else
     * as a readable table into out. */
    int (*write)(cc_h5r *r, const cc_analyze_options *o, cc_json *j, FILE *out, cc_error *err);
    /* Its headline numbers into h (at most CC_MAX_HEADLINES): how many, or
     * CC_ANALYZE_BAD_INPUT with err set. */
    int (*headline)(cc_h5r *r, const cc_analyze_options *o, cc_headline *h, cc_error *err);
    const char *help; /* one line, with the options it reads */
} cc_observable;

extern const cc_observable cc_observables[];
extern const size_t cc_n_observables;

/* The row named `name`; NULL when none is. */
const cc_observable *cc_observable_find(const char *name);

/* The whole document of `ob` for the file `path` (open as r) into out: as
 * JSON (json != 0: one object with file, model, what, n_samples,
 * interrupted, for a sweep's point also point and sweep (its label), and
 * the observable's members, and a newline) or as a table. 0,
 * CC_ANALYZE_BAD_INPUT or CC_ANALYZE_OUTPUT_FAILED. */
int cc_analyze_write(cc_h5r *r, const char *path, const cc_observable *ob,
                     const cc_analyze_options *o, int json, FILE *out, cc_error *err);

#endif
