/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The serializer of a sample (core/io/sample_bytes.h): fields in native
 * byte order, a summary field by field (the struct has no padding to
 * carry), a buffer as its counts (frames, the rows of each group, events) then its arrays, events
 * field by field. Reading checks every count against the bytes left before anything is allocated.
 */
#include "sample_bytes.h"

#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The summary's fields as written: each 8 bytes, a whole number or a real. */
#define SUMMARY_FIELDS(X)                                                                          \
    X(i64, sample)                                                                                 \
    X(i64, steps)                                                                                  \
    X(f64, time_final)                                                                             \
    X(i64, cells_initial)                                                                          \
    X(i64, cells_final)                                                                            \
    X(f64, com_initial)                                                                            \
    X(f64, com_final)                                                                              \
    X(i64, protrusions)                                                                            \
    X(f64, mean_cycle_time)                                                                        \
    X(i64, flips)                                                                                  \
    X(f64, first_flip_time)                                                                        \
    X(i64, divisions)
#define COUNT_SUMMARY(kind, field) +1
_Static_assert(CC_SAMPLE_SUMMARY_BYTES == 8 * (0 SUMMARY_FIELDS(COUNT_SUMMARY)),
               "CC_SAMPLE_SUMMARY_BYTES counts the summary's fields");
#undef COUNT_SUMMARY

/* The per-frame arrays of a buffer, in the order written (then its rows
 * of each group). */
#define FRAME_ARRAYS(X) X(step) X(time) X(events_before)

enum { EVENT_BYTES = 5 * 8 };

/* ---- writing ------------------------------------------------------------------ */

static void put(const cc_byte_sink *k, const void *p, size_t n)
{
    if (n) k->put(k->context, p, n);
}

static void put_i64(const cc_byte_sink *k, int64_t v)
{
    put(k, &v, sizeof v);
}

static void put_u64(const cc_byte_sink *k, uint64_t v)
{
    put(k, &v, sizeof v);
}

static void put_f64(const cc_byte_sink *k, double v)
{
    put(k, &v, sizeof v);
}

void cc_sample_bytes_put_summary(const cc_byte_sink *k, const cc_sample_summary *s)
{
#define PUT_SUMMARY(kind, field) put_##kind(k, s->field);
    SUMMARY_FIELDS(PUT_SUMMARY)
#undef PUT_SUMMARY
}

void cc_sample_bytes_put_buffer(const cc_byte_sink *k, const cc_sample_buffer *b)
{
    put_u64(k, b->n_frames);
    for (int g = 0; g < CC_GROUP_COUNT; g++)
        put_u64(k, b->rows[g]);
    put_u64(k, b->n_events);
#define PUT_FRAME(f) put(k, b->f, b->n_frames * sizeof *b->f);
    FRAME_ARRAYS(PUT_FRAME)
#undef PUT_FRAME
    for (int g = 0; g < CC_GROUP_COUNT; g++)
        put(k, b->per_frame[g], b->n_frames * sizeof *b->per_frame[g]);
#define PUT_COLUMN(field, name, type, store, unit) put(k, b->field, rows * sizeof(type));
#define PUT_GROUP(group, count, COLUMNS, offset)                                                   \
    {                                                                                              \
        size_t rows = b->rows[CC_GROUP_##group];                                                   \
        COLUMNS(PUT_COLUMN)                                                                        \
    }
    CC_RECORD_GROUPS(PUT_GROUP)
#undef PUT_GROUP
#undef PUT_COLUMN
    for (size_t e = 0; e < b->n_events; e++) { /* by field: the struct has padding */
        const cc_event *ev = &b->events[e];
        put_i64(k, ev->step);
        put_f64(k, ev->time);
        put_i64(k, ev->kind);
        put_i64(k, ev->cell);
        put_i64(k, ev->other);
    }
}

/* ---- reading ------------------------------------------------------------------ */

void cc_bytes_refuse(cc_byte_reader *r, const char *fmt, ...)
{
    if (r->bad) return;
    r->bad = 1;
    char what[384];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    if (r->sample >= 0)
        snprintf(r->why, sizeof r->why, "sample %ld, field '%s': %s", r->sample, r->field, what);
    else
        snprintf(r->why, sizeof r->why, "field '%s': %s", r->field, what);
}

size_t cc_bytes_left(const cc_byte_reader *r)
{
    return r->n - r->at;
}

void cc_bytes_get(cc_byte_reader *r, void *out, size_t n)
{
    if (!r->bad && n > cc_bytes_left(r))
        cc_bytes_refuse(r, "%zu bytes needed, %zu left in the file", n, cc_bytes_left(r));
    if (r->bad) {
        if (out && n) memset(out, 0, n);
        return;
    }
    if (n) memcpy(out, r->p + r->at, n);
    r->at += n;
}

int64_t cc_bytes_i64(cc_byte_reader *r)
{
    int64_t v;
    cc_bytes_get(r, &v, sizeof v);
    return v;
}

uint64_t cc_bytes_u64(cc_byte_reader *r)
{
    uint64_t v;
    cc_bytes_get(r, &v, sizeof v);
    return v;
}

double cc_bytes_f64(cc_byte_reader *r)
{
    double v;
    cc_bytes_get(r, &v, sizeof v);
    return v;
}

/* An unsigned size in [lo, hi]; lo when bad. */
uint64_t cc_bytes_size(cc_byte_reader *r, const char *field, uint64_t lo, uint64_t hi)
{
    r->field = field;
    uint64_t v = cc_bytes_u64(r);
    if (!r->bad && (v < lo || v > hi))
        cc_bytes_refuse(r, "%llu, expected %llu to %llu", (unsigned long long)v,
                        (unsigned long long)lo, (unsigned long long)hi);
    return r->bad ? lo : v;
}

/* n elements of `size` bytes into a new array (NULL for none): refused
 * before anything is allocated when the file does not hold them. */
void *cc_bytes_array(cc_byte_reader *r, const char *field, size_t n, size_t size)
{
    r->field = field;
    if (r->bad || n == 0) return NULL;
    if (n > cc_bytes_left(r) / size) {
        cc_bytes_refuse(r, "%zu entries of %zu bytes, %zu bytes left in the file", n, size,
                        cc_bytes_left(r));
        return NULL;
    }
    void *a = malloc(n * size);
    if (!a) {
        cc_bytes_refuse(r, "out of memory for %zu entries", n);
        return NULL;
    }
    cc_bytes_get(r, a, n * size);
    return a;
}

void cc_sample_bytes_get_summary(cc_byte_reader *r, cc_sample_summary *s)
{
    r->field = "summary";
#define GET_SUMMARY(kind, field) s->field = cc_bytes_##kind(r);
    SUMMARY_FIELDS(GET_SUMMARY)
#undef GET_SUMMARY
}

static void get_events(cc_byte_reader *r, cc_sample_buffer *b)
{
    r->field = "events";
    if (r->bad || b->n_events == 0) return;
    if (b->n_events > cc_bytes_left(r) / EVENT_BYTES) {
        cc_bytes_refuse(r, "%zu events of %d bytes, %zu bytes left in the file", b->n_events,
                        EVENT_BYTES, cc_bytes_left(r));
        return;
    }
    if (!(b->events = calloc(b->n_events, sizeof *b->events))) {
        cc_bytes_refuse(r, "out of memory for %zu events", b->n_events);
        return;
    }
    for (size_t e = 0; e < b->n_events; e++) {
        cc_event *ev = &b->events[e];
        ev->step = cc_bytes_i64(r);
        ev->time = cc_bytes_f64(r);
        int64_t kind = cc_bytes_i64(r);
        ev->kind = kind < 0 || kind > CC_EVENT_RING_CLOSURE ? -1 : (int)kind; /* -1: refused */
        ev->cell = cc_bytes_i64(r);
        ev->other = cc_bytes_i64(r);
    }
}

void cc_sample_bytes_get_buffer(cc_byte_reader *r, cc_sample_buffer *b)
{
    static const char *const rows_field[CC_GROUP_COUNT] = {
#define ROWS_FIELD(group, count, COLUMNS, offset) #group " rows",
        CC_RECORD_GROUPS(ROWS_FIELD)
#undef ROWS_FIELD
    };
    static const char *const count_field[CC_GROUP_COUNT] = {
#define COUNT_FIELD(group, count, COLUMNS, offset) "frame " #group,
        CC_RECORD_GROUPS(COUNT_FIELD)
#undef COUNT_FIELD
    };
    memset(b, 0, sizeof *b);
    b->n_frames = b->cap_frames = cc_bytes_size(r, "frames", 0, SIZE_MAX);
    for (int g = 0; g < CC_GROUP_COUNT; g++)
        b->rows[g] = b->cap_rows[g] = cc_bytes_size(r, rows_field[g], 0, SIZE_MAX);
    b->n_events = b->cap_events = cc_bytes_size(r, "events", 0, SIZE_MAX);
#define GET_FRAME(f) b->f = cc_bytes_array(r, "frame " #f, b->n_frames, sizeof *b->f);
    FRAME_ARRAYS(GET_FRAME)
#undef GET_FRAME
    for (int g = 0; g < CC_GROUP_COUNT; g++)
        b->per_frame[g] = cc_bytes_array(r, count_field[g], b->n_frames, sizeof *b->per_frame[g]);
#define GET_COLUMN(field, name, type, store, unit)                                                 \
    b->field = cc_bytes_array(r, "rows of " #field, rows, sizeof(type));
#define GET_GROUP(group, count, COLUMNS, offset)                                                   \
    {                                                                                              \
        size_t rows = b->rows[CC_GROUP_##group];                                                   \
        COLUMNS(GET_COLUMN)                                                                        \
    }
    CC_RECORD_GROUPS(GET_GROUP)
#undef GET_GROUP
#undef GET_COLUMN
    get_events(r, b);
    if (r->bad) cc_sbuf_free(b); /* its counts would not match its arrays */
}
