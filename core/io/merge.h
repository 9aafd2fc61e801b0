/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The shards of a sweep (run with --shard I/N) combined into the file a
 * single run would have written (README "MPI and shards"). */
#ifndef CC_MERGE_H
#define CC_MERGE_H

#include <stddef.h>

#include "cellclutch/error.h"
#include "summary_json.h"

/* cc_merge's result when the inputs are not the shards of one sweep, or a
 * path is given twice (bad input) */
#define CC_MERGE_BAD_SHARDS (-2)

/* Check every shard, then write out_path (and, when summary is not NULL,
 * the sweep summary rebuilt from the merged file) under temporary names,
 * published only when complete. Returns 0, CC_MERGE_BAD_SHARDS or -1 (an
 * I/O failure), with a message. */
int cc_merge(const char *out_path, const char *summary, const char *const *shard_paths, size_t n,
             cc_error *err);
/* What gives the merged summary its observables: those of the n_points
 * points of the merged file at h5_path, as values[p] (malloc'd, samples x
 * obs->n) and obs (the command line's cc_sweep_observe). */
typedef void (*cc_merge_observer)(const char *h5_path, size_t n_points, double **values,
                                  cc_summary_observables *obs);
/* cc_merge, the summary with the observables `observe` gives (NULL: none). */
int cc_merge_observed(const char *out_path, const char *summary, const char *const *shard_paths,
                      size_t n, cc_merge_observer observe, cc_error *err);

#endif
