/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libcellclutch's analyses (engine.h): `cellclutch analyze FILE --what KIND
 * --json` as a function returning the JSON text: the same table of
 * observables and the same writer (observables.h) on the file read by the
 * same checked reader. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analyze.h"
#include "analyze_files.h"
#include "embed.h"
#include "observables.h"

static void add(cellclutch_messages **messages, const char *line)
{
    if (messages && *messages) cc_messages_add(*messages, line);
}

/* "KEY=VALUE" options into o; 0, or -1 with a message. */
static int parse_options(const char *const *options, size_t n, cc_analyze_options *o, long *point,
                         cellclutch_messages **messages)
{
    cc_analyze_options_init(o);
    *point = CC_ANALYZE_EVERY_POINT;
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
        else if (!strcmp(key, "point"))
            whole = 3;
        else {
            snprintf(line, sizeof line,
                     "unknown analysis option '%s'; expected transient, v1, t_cycle, stalled, "
                     "static_speed, times, cells, incomplete or point",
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
        if (whole == 3) *point = (long)v;
    }
    return 0;
}

int cellclutch_analyze_json(const char *path, const char *what, const char *const *options,
                            size_t n_options, char **json, cellclutch_messages **messages)
{
    if (messages) *messages = cc_messages_from_text(NULL);
    if (json) *json = NULL;
    if (!path || !what || !json || (n_options && !options)) {
        add(messages, "cellclutch_analyze_json: the path, what or json pointer is NULL");
        return CELLCLUTCH_BAD_INPUT;
    }
    const cc_observable *ob = cc_observable_find(what);
    if (!ob) {
        char line[400];
        int n = snprintf(line, sizeof line, "unknown analysis '%.60s'; expected one of", what);
        for (size_t k = 0; k < cc_n_observables && n > 0 && (size_t)n < sizeof line; k++)
            n += snprintf(line + n, sizeof line - (size_t)n, "%s %s", k ? "," : "",
                          cc_observables[k].name);
        add(messages, line);
        return CELLCLUTCH_BAD_INPUT;
    }
    cc_analyze_options o;
    long point;
    if (parse_options(options, n_options, &o, &point, messages) != 0) return CELLCLUTCH_BAD_INPUT;
    cc_error err = {{0}};
    char *buf = NULL;
    size_t size = 0;
    FILE *out = open_memstream(&buf, &size);
    if (!out) {
        add(messages, "out of memory for the analysis");
        return CELLCLUTCH_FAILED;
    }
    /* a run's file, one point of a sweep's, or every point */
    int rc = cc_analyze_path(path, point, ob, &o, 1, out, NULL, &err);
    int failed = rc == CC_ANALYZE_OUTPUT_FAILED;
    if (fclose(out) != 0) failed = 1;
    if (rc == CC_ANALYZE_OUTPUT_FAILED) rc = 0;
    if (rc != 0 || failed) {
        free(buf);
        add(messages, rc != 0 ? err.message : "out of memory writing the analysis");
        return rc != 0 ? CELLCLUTCH_BAD_INPUT : CELLCLUTCH_FAILED;
    }
    *json = buf;
    return CELLCLUTCH_OK;
}
