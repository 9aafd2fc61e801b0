/* libcellclutch's analyses (engine.h): `cellclutch analyze FILE --what KIND
 * --json` as a function returning the JSON text, computed by the same
 * functions (analyze.h) on the file read by the same checked reader. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analyze.h"
#include "embed.h"
#include "json_writer.h"

typedef struct opts {
    double transient, v1, t_cycle, stalled, static_speed;
    long times, cells;
    int incomplete;
} opts;

static void add(cellclutch_messages **messages, const char *line)
{
    if (messages && *messages) cc_messages_add(*messages, line);
}

/* "KEY=VALUE" options into o; 0, or -1 with a message. */
static int parse_options(const char *const *options, size_t n, opts *o,
                         cellclutch_messages **messages)
{
    *o = (opts){.transient = 10,
                .v1 = NAN,
                .t_cycle = NAN,
                .stalled = 2,
                .static_speed = 0.5,
                .times = 11,
                .cells = 12};
    char line[320];
    for (size_t i = 0; i < n; i++) {
        const char *eq = options[i] ? strchr(options[i], '=') : NULL;
        if (!eq) {
            snprintf(line, sizeof line, "analysis option '%.200s' is not KEY=VALUE",
                     options[i] ? options[i] : "(null)");
            add(messages, line);
            return -1;
        }
        size_t klen = (size_t)(eq - options[i]);
        char key[32];
        if (klen >= sizeof key) klen = sizeof key - 1;
        memcpy(key, options[i], klen);
        key[klen] = '\0';
        char *end;
        double v = strtod(eq + 1, &end);
        if (end == eq + 1 || *end != '\0' || !isfinite(v)) {
            snprintf(line, sizeof line, "analysis option '%s' needs a finite number, got '%.200s'",
                     key, eq + 1);
            add(messages, line);
            return -1;
        }
        int positive = 0, whole = 0;
        if (!strcmp(key, "transient"))
            o->transient = v;
        else if (!strcmp(key, "v1"))
            o->v1 = v, positive = 1;
        else if (!strcmp(key, "t_cycle"))
            o->t_cycle = v, positive = 1;
        else if (!strcmp(key, "stalled"))
            o->stalled = v;
        else if (!strcmp(key, "static_speed"))
            o->static_speed = v;
        else if (!strcmp(key, "times"))
            whole = 1;
        else if (!strcmp(key, "cells"))
            whole = 2;
        else if (!strcmp(key, "incomplete"))
            o->incomplete = v != 0;
        else {
            snprintf(line, sizeof line,
                     "unknown analysis option '%s'; expected transient, v1, t_cycle, stalled, "
                     "static_speed, times, cells or incomplete",
                     key);
            add(messages, line);
            return -1;
        }
        if ((positive && !(v > 0)) || (!positive && v < 0)) {
            snprintf(line, sizeof line, "analysis option '%s' needs a number %s 0, got '%.200s'",
                     key, positive ? ">" : ">=", eq + 1);
            add(messages, line);
            return -1;
        }
        if (whole && (v != floor(v) || v > 1e9 || (whole == 2 && v < 1))) {
            snprintf(line, sizeof line, "analysis option '%s' needs a whole number >= %d", key,
                     whole == 2 ? 1 : 0);
            add(messages, line);
            return -1;
        }
        if (whole == 1) o->times = (long)v;
        if (whole == 2) o->cells = (long)v;
    }
    return 0;
}

static void stat_of(cc_json *j, const char *key, cc_stat s)
{
    cc_json_key(j, key);
    cc_json_begin_object(j);
    cc_json_key(j, "n");
    cc_json_long(j, s.n);
    cc_json_key(j, "mean");
    cc_json_double(j, s.mean);
    cc_json_key(j, "sd");
    cc_json_double(j, s.sd);
    cc_json_key(j, "se");
    cc_json_double(j, s.se);
    cc_json_end_object(j);
}

static void doubles(cc_json *j, const char *key, const double *v, size_t n)
{
    cc_json_key(j, key);
    cc_json_begin_array(j);
    for (size_t i = 0; i < n; i++)
        cc_json_double(j, v[i]);
    cc_json_end_array(j);
}

static void number(cc_json *j, const char *key, double v)
{
    cc_json_key(j, key);
    cc_json_double(j, v);
}

static void whole(cc_json *j, const char *key, long v)
{
    cc_json_key(j, key);
    cc_json_long(j, v);
}

static int speed(cc_h5r *r, const opts *o, cc_json *j, cc_error *err)
{
    cc_speed_result res;
    if (cc_analyze_speed(r, o->transient, &res, err) != 0) return -1;
    number(j, "transient", res.transient);
    stat_of(j, "v1", res.v1_stat);
    stat_of(j, "t_cycle", res.t_cycle_stat);
    doubles(j, "v1_per_sample", res.v1, (size_t)res.n_samples);
    doubles(j, "t_cycle_per_sample", res.t_cycle, (size_t)res.n_samples);
    cc_speed_result_free(&res);
    return 0;
}

static int com(cc_h5r *r, const opts *o, cc_json *j, cc_error *err)
{
    cc_com_result res;
    if (cc_analyze_com(r, &res, err) != 0) return -1;
    size_t rows = o->times > 0 ? (size_t)o->times : res.n_frames;
    if (rows > res.n_frames) rows = res.n_frames;
    cc_json_key(j, "rows");
    cc_json_begin_array(j);
    for (size_t i = 0; i < rows; i++) {
        size_t f =
            rows == res.n_frames ? i
            : rows > 1
                ? (size_t)llround((double)i * (double)(res.n_frames - 1) / (double)(rows - 1))
                : res.n_frames - 1;
        cc_json_begin_object(j);
        number(j, "time", res.time[f]);
        number(j, "mean", res.mean[f]);
        number(j, "sd", res.sd[f]);
        number(j, "width", res.width[f]);
        number(j, "width_sd", res.width_sd[f]);
        number(j, "cells", res.cells[f]);
        cc_json_end_object(j);
    }
    cc_json_end_array(j);
    cc_com_result_free(&res);
    return 0;
}

static int traction(cc_h5r *r, const opts *o, cc_json *j, cc_error *err)
{
    cc_traction_result res;
    if (cc_analyze_traction(r, (size_t)o->cells, &res, err) != 0) return -1;
    doubles(j, "left", res.left, res.n);
    doubles(j, "left_se", res.left_se, res.n);
    doubles(j, "left_theory", res.left_theory, res.n);
    doubles(j, "right", res.right, res.n);
    doubles(j, "right_se", res.right_se, res.n);
    doubles(j, "right_theory", res.right_theory, res.n);
    cc_traction_result_free(&res);
    return 0;
}

static int release(cc_h5r *r, const opts *o, cc_json *j, cc_error *err)
{
    cc_release_result res;
    if (cc_analyze_release(r, o->v1, o->t_cycle, &res, err) != 0) return -1;
    number(j, "release_time", res.release_time);
    number(j, "spacing", res.spacing);
    stat_of(j, "speed", res.speed_stat);
    doubles(j, "speed_per_sample", res.speed, (size_t)res.n_samples);
    doubles(j, "speed_left", res.speed_left, (size_t)res.n_samples);
    doubles(j, "speed_right", res.speed_right, (size_t)res.n_samples);
    doubles(j, "activation_mean", res.activation_mean, res.n_cells);
    number(j, "v1", res.v1);
    number(j, "naive_theory", res.naive);
    number(j, "better_theory", res.better);
    number(j, "t_cycle", res.t_cycle);
    number(j, "division_wave_estimate", res.division_wave);
    cc_release_result_free(&res);
    return 0;
}

static int domains(cc_h5r *r, const opts *o, cc_json *j, cc_error *err)
{
    cc_domains_result res;
    if (cc_analyze_domains_at(r, o->static_speed, &res, err) != 0) return -1;
    stat_of(j, "left_portion", res.portion_stat);
    doubles(j, "left_portion_per_sample", res.portion, (size_t)res.n_samples);
    whole(j, "sorted", res.n_sorted);
    cc_json_key(j, "histogram");
    cc_json_begin_array(j);
    for (int b = 0; b < 10; b++)
        cc_json_long(j, res.histogram[b]);
    cc_json_end_array(j);
    number(j, "static_speed", res.static_speed);
    whole(j, "static", res.n_static);
    doubles(j, "com_speed_per_sample", res.com_speed, (size_t)res.n_samples);
    doubles(j, "last_flip_per_sample", res.last_flip, (size_t)res.n_samples);
    cc_json_key(j, "sorted_per_sample");
    cc_json_begin_array(j);
    for (long k = 0; k < res.n_samples; k++)
        cc_json_long(j, res.sorted[k]);
    cc_json_end_array(j);
    stat_of(j, "last_flip", res.last_flip_stat);
    cc_domains_result_free(&res);
    return 0;
}

static int tension(cc_h5r *r, const opts *o, cc_json *j, cc_error *err)
{
    cc_tension_result res;
    if (cc_analyze_tension_profile(r, (size_t)o->cells, &res, err) != 0) return -1;
    doubles(j, "left", res.left, res.n);
    doubles(j, "left_se", res.left_se, res.n);
    doubles(j, "right", res.right, res.n);
    doubles(j, "right_se", res.right_se, res.n);
    doubles(j, "spring_left", res.spring_left, res.n ? res.n - 1 : 0);
    doubles(j, "spring_right", res.spring_right, res.n ? res.n - 1 : 0);
    stat_of(j, "mean_tension", res.mean_stat);
    doubles(j, "mean_tension_per_sample", res.mean_per_sample, (size_t)res.n_samples);
    number(j, "peak", res.peak);
    whole(j, "rise", res.rise);
    cc_tension_result_free(&res);
    return 0;
}

static int division_wave(cc_h5r *r, const opts *o, cc_json *j, cc_error *err)
{
    cc_division_wave_result res;
    if (cc_analyze_division_wave(r, o->stalled, o->t_cycle, &res, err) != 0) return -1;
    number(j, "stalled", res.stalled);
    whole(j, "divisions", res.n_divisions);
    whole(j, "fits", res.n_fits);
    stat_of(j, "speed", res.speed_stat);
    doubles(j, "fit_speed", res.fit_speed, (size_t)res.n_fits);
    number(j, "t_cycle", res.t_cycle);
    number(j, "estimate", res.estimate);
    cc_division_wave_result_free(&res);
    return 0;
}

static int ring(cc_h5r *r, const opts *o, cc_json *j, cc_error *err)
{
    (void)o;
    cc_ring_result res;
    if (cc_analyze_ring(r, &res, err) != 0) return -1;
    size_t ns = (size_t)res.n_samples;
    doubles(j, "close_time", res.close_time, ns);
    stat_of(j, "order", res.order_stat);
    stat_of(j, "speed", res.speed_stat);
    stat_of(j, "abs_speed", res.abs_speed_stat);
    stat_of(j, "spring_tension", res.spring_stat);
    stat_of(j, "tension", res.tension_stat);
    stat_of(j, "reversal_time", res.reversal_stat);
    doubles(j, "order_per_sample", res.order, ns);
    doubles(j, "speed_per_sample", res.speed, ns);
    doubles(j, "reversal_per_sample", res.reversal, ns);
    whole(j, "direction_agrees", res.n_agree);
    cc_json_key(j, "flips_after_closure");
    cc_json_begin_array(j);
    for (size_t k = 0; k < ns; k++)
        cc_json_long(j, res.flips[k]);
    cc_json_end_array(j);
    cc_ring_result_free(&res);
    return 0;
}

typedef int (*analysis_fn)(cc_h5r *, const opts *, cc_json *, cc_error *);

static const struct {
    const char *what;
    analysis_fn fn;
} analyses[] = {{"speed", speed},
                {"com", com},
                {"traction-profile", traction},
                {"release-wave", release},
                {"domains", domains},
                {"tension-profile", tension},
                {"division-wave", division_wave},
                {"ring", ring}};

int cellclutch_analyze_json(const char *path, const char *what, const char *const *options,
                            size_t n_options, char **json, cellclutch_messages **messages)
{
    if (messages) *messages = cc_messages_from_text(NULL);
    if (json) *json = NULL;
    if (!path || !what || !json || (n_options && !options)) {
        add(messages, "cellclutch_analyze_json: the path, what or json pointer is NULL");
        return CELLCLUTCH_BAD_INPUT;
    }
    analysis_fn fn = NULL;
    for (size_t k = 0; k < sizeof analyses / sizeof analyses[0]; k++)
        if (!strcmp(what, analyses[k].what)) fn = analyses[k].fn;
    if (!fn) {
        char line[320];
        snprintf(line, sizeof line,
                 "unknown analysis '%.60s'; expected one of speed, com, traction-profile, "
                 "release-wave, domains, tension-profile, division-wave, ring",
                 what);
        add(messages, line);
        return CELLCLUTCH_BAD_INPUT;
    }
    opts o;
    if (parse_options(options, n_options, &o, messages) != 0) return CELLCLUTCH_BAD_INPUT;
    cc_error err = {{0}};
    cc_h5r *r = cc_h5r_open_ex(path, o.incomplete, &err);
    if (!r) {
        add(messages, err.message);
        return CELLCLUTCH_BAD_INPUT;
    }
    char *buf = NULL;
    size_t size = 0;
    FILE *out = open_memstream(&buf, &size);
    if (!out) {
        cc_h5r_close(r);
        add(messages, "out of memory for the analysis");
        return CELLCLUTCH_FAILED;
    }
    const cc_h5r_info *in = cc_h5r_get_info(r);
    cc_json j;
    cc_json_init(&j, out);
    cc_json_begin_object(&j);
    cc_json_key(&j, "file");
    cc_json_string(&j, path);
    cc_json_key(&j, "model");
    cc_json_string(&j, in->model_name);
    cc_json_key(&j, "what");
    cc_json_string(&j, what);
    whole(&j, "n_samples", in->samples);
    cc_json_key(&j, "interrupted");
    cc_json_bool(&j, in->interrupted != 0);
    int rc = fn(r, &o, &j, &err);
    cc_json_end_object(&j);
    cc_h5r_close(r);
    int failed = cc_json_failed(&j);
    if (fclose(out) != 0) failed = 1;
    if (rc != 0 || failed) {
        free(buf);
        add(messages, rc != 0 ? err.message : "out of memory writing the analysis");
        return rc != 0 ? CELLCLUTCH_BAD_INPUT : CELLCLUTCH_FAILED;
    }
    *json = buf;
    return CELLCLUTCH_OK;
}
