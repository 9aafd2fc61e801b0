/* SPDX-License-Identifier: GPL-3.0-or-later */
/* In-memory record of one sample (core/io/sample_buffer.h). Arrays grow by
 * doubling; a frame's cell and spring rows are contiguous, so replay hands
 * the writer pointers into the buffer without copying. */
#include "sample_buffer.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Grow *p (elements of `size` bytes) to hold at least `need`. */
static int grow(void **p, size_t size, size_t need)
{
    void *q = realloc(*p, need * size);
    if (!q) return -1;
    *p = q;
    return 0;
}

static size_t next_cap(size_t cap, size_t need)
{
    size_t c = cap ? cap : 64;
    while (c < need)
        c *= 2;
    return c;
}

#define GROW(field, n) grow((void **)&b->field, sizeof *b->field, n)

static int reserve_frames(cc_sample_buffer *b, size_t need)
{
    if (need <= b->cap_frames) return 0;
    size_t c = next_cap(b->cap_frames, need);
    if (GROW(step, c) || GROW(time, c) || GROW(events_before, c)) return -1;
    for (int g = 0; g < CC_GROUP_COUNT; g++)
        if (GROW(per_frame[g], c)) return -1;
    b->cap_frames = c;
    return 0;
}

/* Room for need[g] rows of each group g. */
static int reserve_rows(cc_sample_buffer *b, const size_t need[CC_GROUP_COUNT])
{
#define GROW_COLUMN(field, name, type, store, unit) GROW(field, c) ||
#define RESERVE_GROUP(group, count, COLUMNS, offset)                                               \
    if (need[CC_GROUP_##group] > b->cap_rows[CC_GROUP_##group]) {                                  \
        size_t c = next_cap(b->cap_rows[CC_GROUP_##group], need[CC_GROUP_##group]);                \
        if (COLUMNS(GROW_COLUMN) 0) return -1;                                                     \
        b->cap_rows[CC_GROUP_##group] = c;                                                         \
    }
    CC_RECORD_GROUPS(RESERVE_GROUP)
#undef RESERVE_GROUP
#undef GROW_COLUMN
    return 0;
}

int cc_sbuf_frame(cc_sample_buffer *b, const cc_frame *f, cc_error *err)
{
    size_t need[CC_GROUP_COUNT];
#define NEED(group, count, COLUMNS, offset)                                                        \
    need[CC_GROUP_##group] = b->rows[CC_GROUP_##group] + f->count;
    CC_RECORD_GROUPS(NEED)
#undef NEED
    if (reserve_frames(b, b->n_frames + 1) || reserve_rows(b, need))
        return cc_error_set(err, "out of memory buffering frame %zu (%zu bytes held)", b->n_frames,
                            cc_sbuf_bytes(b));
    size_t i = b->n_frames++;
    b->step[i] = f->step;
    b->time[i] = f->time;
    b->events_before[i] = b->n_events;
    /* A column the frame lacks (its group not recorded) stays as it is. */
#define COPY_COLUMN(field, name, type, store, unit)                                                \
    if (n && f->field) memcpy(b->field + at, f->field, n * sizeof *b->field);
#define COPY_GROUP(group, count, COLUMNS, offset)                                                  \
    {                                                                                              \
        size_t at = b->rows[CC_GROUP_##group], n = f->count;                                       \
        COLUMNS(COPY_COLUMN)                                                                       \
        b->per_frame[CC_GROUP_##group][i] = n;                                                     \
        b->rows[CC_GROUP_##group] += n;                                                            \
    }
    CC_RECORD_GROUPS(COPY_GROUP)
#undef COPY_GROUP
#undef COPY_COLUMN
    return 0;
}

int cc_sbuf_event(cc_sample_buffer *b, const cc_event *e, cc_error *err)
{
    if (b->n_events == b->cap_events) {
        size_t c = next_cap(b->cap_events, b->n_events + 1);
        if (GROW(events, c))
            return cc_error_set(err, "out of memory buffering event %zu", b->n_events);
        b->cap_events = c;
    }
    b->events[b->n_events++] = *e;
    return 0;
}

int cc_sbuf_replay(const cc_sample_buffer *b, cc_h5 *h, cc_error *err)
{
    size_t e = 0, at[CC_GROUP_COUNT] = {0};
    for (size_t i = 0; i < b->n_frames; i++) {
        for (; e < b->events_before[i]; e++)
            if (cc_h5_event(h, &b->events[e], err) != 0) return -1;
        cc_frame f = {.step = b->step[i], .time = b->time[i]};
#define AT_COLUMN(field, name, type, store, unit) f.field = b->field ? b->field + r : NULL;
#define AT_GROUP(group, count, COLUMNS, offset)                                                    \
    {                                                                                              \
        size_t r = at[CC_GROUP_##group];                                                           \
        f.count = b->per_frame[CC_GROUP_##group][i];                                               \
        COLUMNS(AT_COLUMN)                                                                         \
        at[CC_GROUP_##group] += f.count;                                                           \
    }
        CC_RECORD_GROUPS(AT_GROUP)
#undef AT_GROUP
#undef AT_COLUMN
        if (cc_h5_frame(h, &f, err) != 0) return -1;
    }
    for (; e < b->n_events; e++)
        if (cc_h5_event(h, &b->events[e], err) != 0) return -1;
    return 0;
}

size_t cc_sbuf_bytes(const cc_sample_buffer *b)
{
    size_t bytes =
        b->cap_frames * (sizeof(long) + sizeof(double) + (1 + CC_GROUP_COUNT) * sizeof(size_t)) +
        b->cap_events * sizeof(cc_event);
#define COLUMN_SIZE(field, name, type, store, unit) +sizeof(type)
#define GROUP_SIZE(group, count, COLUMNS, offset)                                                  \
    bytes += b->cap_rows[CC_GROUP_##group] * (0 COLUMNS(COLUMN_SIZE));
    CC_RECORD_GROUPS(GROUP_SIZE)
#undef GROUP_SIZE
#undef COLUMN_SIZE
    return bytes;
}

void cc_sbuf_free(cc_sample_buffer *b)
{
    if (!b) return;
    free(b->step);
    free(b->time);
    free(b->events_before);
    for (int g = 0; g < CC_GROUP_COUNT; g++)
        free(b->per_frame[g]);
#define FREE_COLUMN(field, name, type, store, unit) free(b->field);
#define FREE_GROUP(group, count, COLUMNS, offset)   COLUMNS(FREE_COLUMN)
    CC_RECORD_GROUPS(FREE_GROUP)
#undef FREE_GROUP
#undef FREE_COLUMN
    free(b->events);
    memset(b, 0, sizeof *b);
}

/* ---- checking a buffer read from a file ------------------------------------- */

#define REFUSE(...) (snprintf(why, size, __VA_ARGS__), -1)

/* Frame i's rows of each group: cells 1..max_cells, a spring per cell or
 * one fewer, anchors at most the attached adhesions a cell may have, the
 * grid at most max_grid points. */
static int check_counts(const cc_sample_buffer *b, const cc_sbuf_limits *lim, size_t i, char *why,
                        size_t size)
{
    size_t n = b->per_frame[CC_GROUP_cells][i], ns = b->per_frame[CC_GROUP_springs][i];
    size_t na = b->per_frame[CC_GROUP_anchors][i], ng = b->per_frame[CC_GROUP_grid][i];
    if (n < 1 || n > lim->max_cells)
        return REFUSE("frame %zu: 'cells' is %zu, expected 1 to %zu", i, n, lim->max_cells);
    if (ns != n - 1 && ns != n)
        return REFUSE("frame %zu: 'springs' is %zu for %zu cells, expected %zu or %zu", i, ns, n,
                      n - 1, n);
    if (na > n * (size_t)lim->max_attached)
        return REFUSE("frame %zu: 'anchors' is %zu for %zu cells, expected at most %zu", i, na, n,
                      n * (size_t)lim->max_attached);
    if (ng > lim->max_grid)
        return REFUSE("frame %zu: 'grid' is %zu, expected at most %zu", i, ng, lim->max_grid);
    return 0;
}

static const char *const group_name[CC_GROUP_COUNT] = {
#define GROUP_NAME(group, count, COLUMNS, offset) #group,
    CC_RECORD_GROUPS(GROUP_NAME)
#undef GROUP_NAME
};

static int check_frames(const cc_sample_buffer *b, const cc_sbuf_limits *lim, char *why,
                        size_t size)
{
    size_t rows[CC_GROUP_COUNT] = {0};
    for (size_t i = 0; i < b->n_frames; i++) {
        if (check_counts(b, lim, i, why, size) != 0) return -1;
        if (b->step[i] < 0 || b->step[i] > lim->last_step || (i && b->step[i] <= b->step[i - 1]))
            return REFUSE(
                "frame %zu: 'step' is %ld, expected above the last frame's and at most %ld", i,
                b->step[i], lim->last_step);
        if (b->time[i] != (double)b->step[i] * lim->dt)
            return REFUSE("frame %zu: 'time' is %g, expected step x dt = %g", i, b->time[i],
                          (double)b->step[i] * lim->dt);
        if (b->events_before[i] > b->n_events ||
            (i && b->events_before[i] < b->events_before[i - 1]))
            return REFUSE("frame %zu: 'events before' is %zu, expected %zu to %zu", i,
                          b->events_before[i], i ? b->events_before[i - 1] : 0, b->n_events);
        for (int g = 0; g < CC_GROUP_COUNT; g++) {
            if (b->per_frame[g][i] > b->rows[g] - rows[g])
                return REFUSE("frame %zu: more %s than the %zu %s rows", i, group_name[g],
                              b->rows[g], group_name[g]);
            rows[g] += b->per_frame[g][i];
        }
    }
    for (int g = 0; g < CC_GROUP_COUNT; g++)
        if (rows[g] != b->rows[g])
            return REFUSE("the frames hold %zu %s rows, the buffer %zu", rows[g], group_name[g],
                          b->rows[g]);
    return 0;
}

static int check_rows(const cc_sample_buffer *b, const cc_sbuf_limits *lim, char *why, size_t size)
{
    for (size_t r = 0; r < b->rows[CC_GROUP_cells]; r++) {
        if (b->id[r] < 0 || b->parent[r] < -1)
            return REFUSE("cell row %zu: 'id' %ld or 'parent' %ld is negative", r, b->id[r],
                          b->parent[r]);
        if (!(fabs(b->x[r]) <= lim->max_place))
            return REFUSE("cell row %zu: 'x' is %g, expected finite within %g um", r, b->x[r],
                          lim->max_place);
        if (!(b->half_length[r] > 0 && b->half_length[r] <= lim->max_place))
            return REFUSE("cell row %zu: 'half_length' is %g", r, b->half_length[r]);
        if (!isfinite(b->tension[r]) || !isfinite(b->traction[r]) || !isfinite(b->head_force[r]))
            return REFUSE("cell row %zu: 'tension', 'traction' or 'head_force' is not finite", r);
        if (b->polarity[r] != 1 && b->polarity[r] != -1)
            return REFUSE("cell row %zu: 'polarity' is %d, expected +1 or -1", r, b->polarity[r]);
        if (b->attached[r] < 0 || b->attached[r] > lim->max_attached)
            return REFUSE("cell row %zu: 'attached' is %d, expected 0 to %d", r, b->attached[r],
                          lim->max_attached);
    }
    for (size_t r = 0; r < b->rows[CC_GROUP_springs]; r++)
        if (!isfinite(b->spring_tension[r]))
            return REFUSE("spring row %zu: 'tension' is not finite", r);
    for (size_t r = 0; r < b->rows[CC_GROUP_anchors]; r++) {
        if (!(fabs(b->anchor_x[r]) <= lim->max_place && fabs(b->anchor_u[r]) <= lim->max_place))
            return REFUSE("anchor row %zu: 'x' %g or 'u' %g is not finite within %g um", r,
                          b->anchor_x[r], b->anchor_u[r], lim->max_place);
        if (!isfinite(b->anchor_force[r]) || b->anchor_cell[r] < 0)
            return REFUSE("anchor row %zu: 'force' is not finite or 'cell' %ld is negative", r,
                          b->anchor_cell[r]);
    }
    for (size_t r = 0; r < b->rows[CC_GROUP_grid]; r++)
        if (!(fabs(b->grid_x[r]) <= lim->max_place && fabs(b->grid_u[r]) <= lim->max_place))
            return REFUSE("grid row %zu: 'x' %g or 'u' %g is not finite within %g um", r,
                          b->grid_x[r], b->grid_u[r], lim->max_place);
    return 0;
}

static int check_events(const cc_sample_buffer *b, const cc_sbuf_limits *lim, char *why,
                        size_t size)
{
    for (size_t e = 0; e < b->n_events; e++) {
        const cc_event *ev = &b->events[e];
        if (ev->kind < CC_EVENT_PROTRUSION || ev->kind > CC_EVENT_RING_CLOSURE)
            return REFUSE("event %zu: 'kind' is not one of the 5 kinds", e);
        if (ev->step < 0 || ev->step > lim->last_step || (e && ev->step < b->events[e - 1].step))
            return REFUSE("event %zu: 'step' is %ld, expected from the last event's to %ld", e,
                          ev->step, lim->last_step);
        if (!isfinite(ev->time) || ev->cell < -1 || ev->other < -1)
            return REFUSE("event %zu: 'time', 'cell' or 'other' out of range", e);
    }
    return 0;
}

int cc_sbuf_check(const cc_sample_buffer *b, const cc_sbuf_limits *lim, char *why, size_t size)
{
    if (check_frames(b, lim, why, size) != 0 || check_rows(b, lim, why, size) != 0) return -1;
    return check_events(b, lim, why, size);
}
