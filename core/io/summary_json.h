/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The --summary JSON file (keys in README "Summary"). Written to a temporary
 * name and renamed when complete. */
#ifndef CC_SUMMARY_JSON_H
#define CC_SUMMARY_JSON_H

#include <stddef.h>

#include "cellclutch/error.h"
#include "model.h"
#include "record.h"

int cc_summary_write(const char *path, const cc_model *model, unsigned long long seed,
                     double wall_seconds, const cc_sample_summary *samples, size_t n_samples,
                     cc_error *err);
/* The same for a run that `signal` stopped early (0: it was not): the
 * samples it wrote, with "interrupted": true and the signal. */
int cc_summary_write_run(const char *path, const cc_model *model, unsigned long long seed,
                         double wall_seconds, const cc_sample_summary *samples, size_t n_samples,
                         int signal, cc_error *err);

/* One point of a sweep as the summary sees it. */
typedef struct cc_summary_point {
    long point;
    const char *const *values; /* n_keys YAML texts, one per swept key */
    unsigned long long seed;
    long samples_total;               /* samples the point has in all (all shards) */
    const cc_sample_summary *samples; /* the samples written here, in order */
    size_t n_samples;
    /* n_samples x the observables' count, sample by sample (NaN: none);
     * NULL when the sweep has no observables */
    const double *observables;
} cc_summary_point;

/* The paper's observables of a sweep's samples, computed by `analyze`'s
 * code from the recorded file (the io room does not compute them). */
typedef struct cc_summary_observables {
    const char *const *names; /* n keys ("v1", ...); NULL: none, see note */
    size_t n;
    const char *source; /* the file they were read from */
    double transient, static_speed;
    const char *note; /* why there are none (names NULL) */
} cc_summary_observables;

/* The sweep summary: one row per (point, sample) with the point's values,
 * and per point the mean, standard error and count of each statistic.
 * shard_count 0: not a shard. wall_seconds NAN writes null. */
int cc_summary_write_sweep(const char *path, const cc_model *base, double wall_seconds,
                           const char *const *keys, size_t n_keys, const cc_summary_point *points,
                           size_t n_points, long shard_index, long shard_count, cc_error *err);
/* The same with the observables (obs NULL: as cc_summary_write_sweep,
 * "observables": null): per (point, sample) row an object observables
 * {NAME: value}, per point observables {NAME: {mean, se, n}}, and at the
 * top observables {transient, static_speed, keys} or null with
 * observables_note. */
int cc_summary_write_sweep_observed(const char *path, const cc_model *base, double wall_seconds,
                                    const char *const *keys, size_t n_keys,
                                    const cc_summary_point *points, size_t n_points,
                                    long shard_index, long shard_count,
                                    const cc_summary_observables *obs, cc_error *err);

#endif
