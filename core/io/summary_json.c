/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The --summary JSON file (summary_json.h; keys in README "Summary"): the
 * run's identity, every sample's scalars, and their mean and standard error
 * over samples. */
#include "summary_json.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cellclutch/cellclutch.h"
#include "json_writer.h"
#include "plugin_kinds.h"
#include "provenance.h"
#include "temp_file.h"

/* The scalars averaged over samples, in the order they are written. */
enum {
    STAT_COM_SHIFT,
    STAT_MEAN_SPEED,
    STAT_CELLS_FINAL,
    STAT_PROTRUSIONS,
    STAT_MEAN_CYCLE_TIME,
    STAT_FLIPS,
    STAT_FIRST_FLIP_TIME,
    STAT_DIVISIONS,
    STAT_COUNT
};

static const char *const stat_names[STAT_COUNT] = {
    "com_shift",       "mean_speed", "cells_final",     "protrusions",
    "mean_cycle_time", "flips",      "first_flip_time", "divisions"};

/* Sample s's value of each statistic; NAN where it has none. */
static void sample_stats(const cc_sample_summary *s, double v[STAT_COUNT])
{
    double shift = s->com_final - s->com_initial;
    v[STAT_COM_SHIFT] = shift;
    v[STAT_MEAN_SPEED] = s->time_final > 0 ? shift / s->time_final : NAN;
    v[STAT_CELLS_FINAL] = (double)s->cells_final;
    v[STAT_PROTRUSIONS] = (double)s->protrusions;
    v[STAT_MEAN_CYCLE_TIME] = s->mean_cycle_time;
    v[STAT_FLIPS] = (double)s->flips;
    v[STAT_FIRST_FLIP_TIME] = s->first_flip_time;
    v[STAT_DIVISIONS] = (double)s->divisions;
}

/* Mean, standard error of the mean and count of the finite values of each
 * statistic over all samples (two passes, for accuracy). Mean is NAN when
 * no sample has a value; sem is NAN when fewer than two do. */
static void aggregate(const cc_sample_summary *samples, size_t n_samples, double mean[STAT_COUNT],
                      double sem[STAT_COUNT], long count[STAT_COUNT])
{
    double sum[STAT_COUNT] = {0}, ss[STAT_COUNT] = {0};
    for (int k = 0; k < STAT_COUNT; k++)
        count[k] = 0;
    for (size_t i = 0; i < n_samples; i++) {
        double v[STAT_COUNT];
        sample_stats(&samples[i], v);
        for (int k = 0; k < STAT_COUNT; k++)
            if (isfinite(v[k])) {
                sum[k] += v[k];
                count[k]++;
            }
    }
    for (int k = 0; k < STAT_COUNT; k++)
        mean[k] = count[k] > 0 ? sum[k] / (double)count[k] : NAN;
    for (size_t i = 0; i < n_samples; i++) {
        double v[STAT_COUNT];
        sample_stats(&samples[i], v);
        for (int k = 0; k < STAT_COUNT; k++)
            if (isfinite(v[k])) ss[k] += (v[k] - mean[k]) * (v[k] - mean[k]);
    }
    for (int k = 0; k < STAT_COUNT; k++)
        sem[k] = count[k] >= 2 ? sqrt(ss[k] / (double)(count[k] - 1) / (double)count[k]) : NAN;
}

/* "provenance": the build, the libraries' versions (the fields the HDF5
 * file and --version carry) and, for a run (model not NULL), each plugin
 * file's SHA-256 (README "Summary"). A sweep's points may each load other
 * plugins: their digests are in the HDF5 file, point by point. */
static void write_provenance(cc_json *j, const cc_model *model)
{
    cc_provenance p;
    cc_provenance_get(&p);
    cc_json_key(j, "provenance");
    cc_json_begin_object(j);
    for (int i = 0; i < CC_PROVENANCE_FIELDS; i++) {
        cc_json_key(j, p.key[i]);
        cc_json_string(j, p.value[i]);
    }
    if (!model) {
        cc_json_end_object(j);
        return;
    }
    cc_json_key(j, "plugins");
    cc_json_begin_array(j);
    for (int k = 0; k < CC_KIND_COUNT; k++) {
        const cc_mechanism *m = &model->mechanism[k];
        if (!m->descriptor) continue;
        char hex[CC_SHA256_HEX_SIZE];
        cc_provenance_plugin_sha256(m->path, hex);
        cc_json_begin_object(j);
        cc_json_key(j, "kind");
        cc_json_string(j, cc_kind_name((cc_kind)k));
        cc_json_key(j, "plugin");
        cc_json_string(j, m->descriptor->name);
        cc_json_key(j, "path");
        cc_json_string(j, m->path);
        cc_json_key(j, "sha256");
        cc_json_string(j, hex);
        cc_json_end_object(j);
    }
    cc_json_end_array(j);
    cc_json_end_object(j);
}

static void write_sets(cc_json *j, const char *sets)
{
    cc_json_begin_array(j);
    if (sets) {
        const char *p = sets;
        while (*p) {
            const char *nl = strchr(p, '\n');
            size_t n = nl ? (size_t)(nl - p) : strlen(p);
            if (n > 0) {
                char *one = malloc(n + 1);
                if (!one) {
                    j->failed = 1;
                    break;
                }
                memcpy(one, p, n);
                one[n] = '\0';
                cc_json_string(j, one);
                free(one);
            }
            p += n;
            if (*p == '\n') p++;
        }
    }
    cc_json_end_array(j);
}

static void write_sample_fields(cc_json *j, const cc_sample_summary *s);

static void write_sample(cc_json *j, const cc_sample_summary *s)
{
    cc_json_begin_object(j);
    write_sample_fields(j, s);
    cc_json_end_object(j);
}

static void write_sample_fields(cc_json *j, const cc_sample_summary *s)
{
    double v[STAT_COUNT];
    sample_stats(s, v);
    cc_json_key(j, "sample");
    cc_json_long(j, s->sample);
    cc_json_key(j, "steps");
    cc_json_long(j, s->steps);
    cc_json_key(j, "time_final");
    cc_json_double(j, s->time_final);
    cc_json_key(j, "cells_initial");
    cc_json_long(j, s->cells_initial);
    cc_json_key(j, "cells_final");
    cc_json_long(j, s->cells_final);
    cc_json_key(j, "com_initial");
    cc_json_double(j, s->com_initial);
    cc_json_key(j, "com_final");
    cc_json_double(j, s->com_final);
    cc_json_key(j, "com_shift");
    cc_json_double(j, v[STAT_COM_SHIFT]);
    cc_json_key(j, "mean_speed");
    cc_json_double(j, v[STAT_MEAN_SPEED]);
    cc_json_key(j, "protrusions");
    cc_json_long(j, s->protrusions);
    cc_json_key(j, "mean_cycle_time");
    cc_json_double(j, s->mean_cycle_time);
    cc_json_key(j, "flips");
    cc_json_long(j, s->flips);
    cc_json_key(j, "first_flip_time");
    cc_json_double(j, s->first_flip_time);
    cc_json_key(j, "divisions");
    cc_json_long(j, s->divisions);
}

static void write_stats(cc_json *j, const char *key, const double *v)
{
    cc_json_key(j, key);
    cc_json_begin_object(j);
    for (int k = 0; k < STAT_COUNT; k++) {
        cc_json_key(j, stat_names[k]);
        cc_json_double(j, v[k]);
    }
    cc_json_end_object(j);
}

/* Open the temporary file of `path`; NULL with a message. */
static FILE *open_temp(const char *path, cc_temp *tmp, cc_error *err)
{
    if (cc_temp_open(tmp, "summary", path, err) != 0) return NULL;
    FILE *f = cc_temp_stream(tmp, err);
    if (!f) cc_temp_discard(tmp);
    return f;
}

/* Close, and publish under `path` when everything was written. */
static int close_temp(FILE *f, cc_temp *tmp, const char *path, const cc_json *j, cc_error *err)
{
    /* errno of the first failed write is long gone (later calls set it):
     * flushing the stream again repeats the failure and says why */
    int failed = cc_json_failed(j);
    int e = 0;
    if (fflush(f) != 0) {
        failed = 1;
        e = errno;
    }
    if (fclose(f) != 0) {
        failed = 1;
        if (!e) e = errno;
    }
    if (failed) {
        cc_temp_discard(tmp);
        return cc_error_set(err, "cannot write summary '%s': %s", path, strerror(e ? e : EIO));
    }
    return cc_temp_publish(tmp, err);
}

/* A swept value: a JSON number when the YAML text is a plain number, true
 * or false for a boolean, else the text as a string. */
static void write_value(cc_json *j, const char *text)
{
    char *end;
    errno = 0;
    long long i = strtoll(text, &end, 10);
    if (text[0] && !*end && errno == 0) {
        cc_json_long(j, i);
        return;
    }
    double d = strtod(text, &end);
    if (text[0] && !*end && isfinite(d)) {
        cc_json_double(j, d);
        return;
    }
    cc_json_string(j, text);
}

static void write_counts(cc_json *j, const long *count)
{
    cc_json_key(j, "n");
    cc_json_begin_object(j);
    for (int k = 0; k < STAT_COUNT; k++) {
        cc_json_key(j, stat_names[k]);
        cc_json_long(j, count[k]);
    }
    cc_json_end_object(j);
}

/* The members every summary starts with: the version, the provenance (with
 * the plugins of `plugins_of`; NULL: none), the model's name, source and
 * --set options. */
static void write_head(cc_json *j, const cc_model *m, const cc_model *plugins_of)
{
    cc_json_key(j, "cellclutch_version");
    cc_json_string(j, CELLCLUTCH_VERSION);
    write_provenance(j, plugins_of);
    cc_json_key(j, "model");
    cc_json_string(j, m->name);
    cc_json_key(j, "source");
    cc_json_string(j, m->source);
    cc_json_key(j, "sets");
    write_sets(j, m->sets);
}

int cc_summary_write_sweep(const char *path, const cc_model *base, double wall_seconds,
                           const char *const *keys, size_t n_keys, const cc_summary_point *points,
                           size_t n_points, long shard_index, long shard_count, cc_error *err)
{
    cc_summary_observables none = {
        .note = "not computed here: `cellclutch analyze FILE.h5 --what overview` gives them"};
    return cc_summary_write_sweep_observed(path, base, wall_seconds, keys, n_keys, points, n_points,
                                           shard_index, shard_count, &none, err);
}

/* The observables' header: where they come from, or why there are none. */
static void write_observables_head(cc_json *j, const cc_summary_observables *obs)
{
    cc_json_key(j, "observables");
    if (!obs->names) {
        cc_json_null(j);
        cc_json_key(j, "observables_note");
        cc_json_string(j, obs->note);
        return;
    }
    cc_json_begin_object(j);
    cc_json_key(j, "transient");
    cc_json_double(j, obs->transient);
    cc_json_key(j, "static_speed");
    cc_json_double(j, obs->static_speed);
    cc_json_key(j, "keys");
    cc_json_begin_array(j);
    for (size_t q = 0; q < obs->n; q++)
        cc_json_string(j, obs->names[q]);
    cc_json_end_array(j);
    cc_json_end_object(j);
}

/* Sample i's observables, as one object. */
static void write_sample_observables(cc_json *j, const cc_summary_observables *obs,
                                     const cc_summary_point *pt, size_t i)
{
    if (!obs->names || !pt->observables) return;
    cc_json_key(j, "observables");
    cc_json_begin_object(j);
    for (size_t q = 0; q < obs->n; q++) {
        cc_json_key(j, obs->names[q]);
        cc_json_double(j, pt->observables[i * obs->n + q]);
    }
    cc_json_end_object(j);
}

/* Per point, each observable's mean, standard error and count over its
 * finite values (NaN mean when none, NaN se below two). */
static void write_point_observables(cc_json *j, const cc_summary_observables *obs,
                                    const cc_summary_point *pt)
{
    if (!obs->names || !pt->observables) return;
    cc_json_key(j, "observables");
    cc_json_begin_object(j);
    for (size_t q = 0; q < obs->n; q++) {
        double sum = 0, ss = 0;
        long n = 0;
        for (size_t i = 0; i < pt->n_samples; i++) {
            double v = pt->observables[i * obs->n + q];
            if (isfinite(v)) {
                sum += v;
                n++;
            }
        }
        double mean = n ? sum / (double)n : NAN;
        for (size_t i = 0; i < pt->n_samples; i++) {
            double v = pt->observables[i * obs->n + q];
            if (isfinite(v)) ss += (v - mean) * (v - mean);
        }
        cc_json_key(j, obs->names[q]);
        cc_json_begin_object(j);
        cc_json_key(j, "mean");
        cc_json_double(j, mean);
        cc_json_key(j, "se");
        cc_json_double(j, n > 1 ? sqrt(ss / (double)(n - 1) / (double)n) : NAN);
        cc_json_key(j, "n");
        cc_json_long(j, n);
        cc_json_end_object(j);
    }
    cc_json_end_object(j);
}

int cc_summary_write_sweep_observed(const char *path, const cc_model *base, double wall_seconds,
                                    const char *const *keys, size_t n_keys,
                                    const cc_summary_point *points, size_t n_points,
                                    long shard_index, long shard_count,
                                    const cc_summary_observables *obs, cc_error *err)
{
    static const cc_summary_observables none = {.note = "not computed"};
    if (!obs) obs = &none;
    if (!path || !base || (n_points > 0 && !points))
        return cc_error_set(err, "summary: missing path, model or points");
    cc_temp tmp;
    FILE *f = open_temp(path, &tmp, err);
    if (!f) return -1;
    cc_json j;
    cc_json_init(&j, f);
    cc_json_begin_object(&j);
    write_head(&j, base, NULL);
    cc_json_key(&j, "wall_seconds");
    cc_json_double(&j, wall_seconds);
    cc_json_key(&j, "shard");
    if (shard_count > 0) {
        cc_json_begin_object(&j);
        cc_json_key(&j, "index");
        cc_json_long(&j, shard_index);
        cc_json_key(&j, "count");
        cc_json_long(&j, shard_count);
        cc_json_end_object(&j);
    } else {
        cc_json_null(&j);
    }
    cc_json_key(&j, "keys");
    cc_json_begin_array(&j);
    for (size_t k = 0; k < n_keys; k++)
        cc_json_string(&j, keys[k]);
    cc_json_end_array(&j);
    size_t total = 0;
    for (size_t p = 0; p < n_points; p++)
        total += points[p].n_samples;
    cc_json_key(&j, "n_points");
    cc_json_long(&j, (long long)n_points);
    cc_json_key(&j, "n_samples");
    cc_json_long(&j, (long long)total);
    write_observables_head(&j, obs);
    /* One row per (point, sample), flat so that it reads as a table. */
    cc_json_key(&j, "samples");
    cc_json_begin_array(&j);
    for (size_t p = 0; p < n_points; p++)
        for (size_t i = 0; i < points[p].n_samples; i++) {
            cc_json_begin_object(&j);
            cc_json_key(&j, "point");
            cc_json_long(&j, points[p].point);
            for (size_t k = 0; k < n_keys; k++) {
                cc_json_key(&j, keys[k]);
                write_value(&j, points[p].values[k]);
            }
            cc_json_key(&j, "seed");
            cc_json_ulong(&j, points[p].seed);
            write_sample_fields(&j, &points[p].samples[i]);
            write_sample_observables(&j, obs, &points[p], i);
            cc_json_end_object(&j);
        }
    cc_json_end_array(&j);
    cc_json_key(&j, "points");
    cc_json_begin_array(&j);
    for (size_t p = 0; p < n_points; p++) {
        const cc_summary_point *pt = &points[p];
        double mean[STAT_COUNT], sem[STAT_COUNT];
        long count[STAT_COUNT];
        aggregate(pt->samples, pt->n_samples, mean, sem, count);
        cc_json_begin_object(&j);
        cc_json_key(&j, "point");
        cc_json_long(&j, pt->point);
        cc_json_key(&j, "values");
        cc_json_begin_object(&j);
        for (size_t k = 0; k < n_keys; k++) {
            cc_json_key(&j, keys[k]);
            write_value(&j, pt->values[k]);
        }
        cc_json_end_object(&j);
        cc_json_key(&j, "seed");
        cc_json_ulong(&j, pt->seed);
        cc_json_key(&j, "samples_total");
        cc_json_long(&j, pt->samples_total);
        cc_json_key(&j, "n_samples");
        cc_json_long(&j, (long long)pt->n_samples);
        write_stats(&j, "mean", mean);
        write_stats(&j, "sem", sem);
        write_counts(&j, count);
        write_point_observables(&j, obs, pt);
        cc_json_end_object(&j);
    }
    cc_json_end_array(&j);
    cc_json_end_object(&j);
    return close_temp(f, &tmp, path, &j, err);
}

int cc_summary_write(const char *path, const cc_model *model, unsigned long long seed,
                     double wall_seconds, const cc_sample_summary *samples, size_t n_samples,
                     cc_error *err)
{
    return cc_summary_write_run(path, model, seed, wall_seconds, samples, n_samples, 0, err);
}

int cc_summary_write_run(const char *path, const cc_model *model, unsigned long long seed,
                         double wall_seconds, const cc_sample_summary *samples, size_t n_samples,
                         int signal, cc_error *err)
{
    if (!path || !model || (n_samples > 0 && !samples))
        return cc_error_set(err, "summary: missing path, model or samples");
    cc_temp tmp;
    FILE *f = open_temp(path, &tmp, err);
    if (!f) return -1;

    double mean[STAT_COUNT], sem[STAT_COUNT];
    long count[STAT_COUNT];
    aggregate(samples, n_samples, mean, sem, count);

    cc_json j;
    cc_json_init(&j, f);
    cc_json_begin_object(&j);
    write_head(&j, model, model);
    cc_json_key(&j, "seed");
    cc_json_ulong(&j, seed);
    cc_json_key(&j, "wall_seconds");
    cc_json_double(&j, wall_seconds);
    cc_json_key(&j, "n_samples");
    cc_json_long(&j, (long long)n_samples);
    cc_json_key(&j, "interrupted");
    cc_json_bool(&j, signal != 0);
    if (signal) {
        cc_json_key(&j, "signal");
        cc_json_long(&j, signal);
    }
    cc_json_key(&j, "samples");
    cc_json_begin_array(&j);
    for (size_t i = 0; i < n_samples; i++)
        write_sample(&j, &samples[i]);
    cc_json_end_array(&j);
    write_stats(&j, "mean", mean);
    write_stats(&j, "sem", sem);
    cc_json_key(&j, "n");
    cc_json_begin_object(&j);
    for (int k = 0; k < STAT_COUNT; k++) {
        cc_json_key(&j, stat_names[k]);
        cc_json_long(&j, count[k]);
    }
    cc_json_end_object(&j);
    cc_json_end_object(&j);
    return close_temp(f, &tmp, path, &j, err);
}
