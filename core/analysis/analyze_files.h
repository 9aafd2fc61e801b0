/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The documents of `cellclutch analyze` (and cellclutch_analyze_json) for
 * whole files: the file of one run, one point of a sweep or merged-sweep
 * file, every point of one (a table with a row per point), and the
 * comparison of two runs (side by side, with the difference and its
 * standard error). Each run's numerically unsound settings are named
 * (recorded_warnings.h): the warnings `run` gives for its values. */
#ifndef CC_ANALYZE_FILES_H
#define CC_ANALYZE_FILES_H

#include <stdio.h>

#include "cellclutch/error.h"
#include "observables.h"

/* Which run of a file: CC_ANALYZE_EVERY_POINT, or a sweep's point >= 0. */
#define CC_ANALYZE_EVERY_POINT (-1L)

/* `ob` for the file at path into out, as JSON (json != 0) or a table:
 * - a run's file: as cc_analyze_write, its warnings on warn (NULL: none);
 * - point >= 0 of a sweep file: the same for that point (its document
 *   also has point and sweep);
 * - a sweep file with CC_ANALYZE_EVERY_POINT: JSON {file, model, what,
 *   n_points, interrupted, points: [{point, sweep, n_samples, warnings,
 *   and the observable's members}, ...]}; as text one row per point with
 *   the observable's headline numbers (mean ± SE, n), its note when it
 *   has one, and the points' warnings under the table.
 * 0, CC_ANALYZE_BAD_INPUT (err names the file and point) or
 * CC_ANALYZE_OUTPUT_FAILED. */
int cc_analyze_path(const char *path, long point, const cc_observable *ob,
                    const cc_analyze_options *o, int json, FILE *out, FILE *warn, cc_error *err);

/* Two runs side by side: A's run (a run's file, or point point_a >= 0 of
 * a sweep) and B's, each headline number of `ob` with mean ± SE and n,
 * and B - A with the standard error of a difference of independent means,
 * sqrt(SE_A^2 + SE_B^2). JSON: {what, a: {file, point, sweep, model,
 * n_samples, warnings, and note when the observable has one (a rigid
 * substrate)}, b: {...}, rows: [{name, unit, a: {n, mean, se}, b: {...},
 * difference, difference_se}]}. point -1: a run's file. */
int cc_analyze_compare(const char *path_a, long point_a, const char *path_b, long point_b,
                       const cc_observable *ob, const cc_analyze_options *o, int json, FILE *out,
                       FILE *warn, cc_error *err);

#endif
