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
    if (GROW(step, c) || GROW(time, c) || GROW(n_cells, c) || GROW(n_springs, c) ||
        GROW(events_before, c))
        return -1;
    b->cap_frames = c;
    return 0;
}

static int reserve_rows(cc_sample_buffer *b, size_t need)
{
    if (need <= b->cap_rows) return 0;
    size_t c = next_cap(b->cap_rows, need);
#define GROW_COLUMN(field, name, type, store, unit) GROW(field, c) ||
    if (CC_RECORD_CELL_COLUMNS(GROW_COLUMN) 0) return -1;
    b->cap_rows = c;
    return 0;
}

static int reserve_springs(cc_sample_buffer *b, size_t need)
{
    if (need <= b->cap_spring_rows) return 0;
    size_t c = next_cap(b->cap_spring_rows, need);
    if (CC_RECORD_SPRING_COLUMNS(GROW_COLUMN) 0) return -1;
    b->cap_spring_rows = c;
    return 0;
}

#define COPY(field, src, at, n)                                                                    \
    do {                                                                                           \
        if ((n) > 0 && (src)) memcpy(b->field + (at), (src), (n) * sizeof *b->field);              \
    } while (0)

int cc_sbuf_frame(cc_sample_buffer *b, const cc_frame *f, cc_error *err)
{
    size_t r = b->n_rows, s = b->n_spring_rows;
    if (reserve_frames(b, b->n_frames + 1) || reserve_rows(b, r + f->n) ||
        reserve_springs(b, s + f->n_springs))
        return cc_error_set(err, "out of memory buffering frame %zu (%zu bytes held)", b->n_frames,
                            cc_sbuf_bytes(b));
    size_t i = b->n_frames++;
    b->step[i] = f->step;
    b->time[i] = f->time;
    b->n_cells[i] = f->n;
    b->n_springs[i] = f->n_springs;
    b->events_before[i] = b->n_events;
#define COPY_CELLS(field, name, type, store, unit)   COPY(field, f->field, r, f->n);
#define COPY_SPRINGS(field, name, type, store, unit) COPY(field, f->field, s, f->n_springs);
    CC_RECORD_CELL_COLUMNS(COPY_CELLS)
    CC_RECORD_SPRING_COLUMNS(COPY_SPRINGS)
#undef COPY_CELLS
#undef COPY_SPRINGS
    b->n_rows += f->n;
    b->n_spring_rows += f->n_springs;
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
    size_t e = 0, r = 0, s = 0;
    for (size_t i = 0; i < b->n_frames; i++) {
        for (; e < b->events_before[i]; e++)
            if (cc_h5_event(h, &b->events[e], err) != 0) return -1;
        cc_frame f = {
            .step = b->step[i],
            .time = b->time[i],
            .n = b->n_cells[i],
            .n_springs = b->n_springs[i],
        };
#define AT_CELL(field, name, type, store, unit)   f.field = b->field ? b->field + r : NULL;
#define AT_SPRING(field, name, type, store, unit) f.field = b->field ? b->field + s : NULL;
        CC_RECORD_CELL_COLUMNS(AT_CELL)
        CC_RECORD_SPRING_COLUMNS(AT_SPRING)
#undef AT_CELL
#undef AT_SPRING
        if (cc_h5_frame(h, &f, err) != 0) return -1;
        r += b->n_cells[i];
        s += b->n_springs[i];
    }
    for (; e < b->n_events; e++)
        if (cc_h5_event(h, &b->events[e], err) != 0) return -1;
    return 0;
}

size_t cc_sbuf_bytes(const cc_sample_buffer *b)
{
#define COLUMN_SIZE(field, name, type, store, unit) +sizeof(type)
    return b->cap_frames * (sizeof(long) + sizeof(double) + 3 * sizeof(size_t)) +
           b->cap_rows * (0 CC_RECORD_CELL_COLUMNS(COLUMN_SIZE)) +
           b->cap_spring_rows * (0 CC_RECORD_SPRING_COLUMNS(COLUMN_SIZE)) +
           b->cap_events * sizeof(cc_event);
#undef COLUMN_SIZE
}

void cc_sbuf_free(cc_sample_buffer *b)
{
    if (!b) return;
    free(b->step);
    free(b->time);
    free(b->n_cells);
    free(b->n_springs);
    free(b->events_before);
#define FREE_COLUMN(field, name, type, store, unit) free(b->field);
    CC_RECORD_CELL_COLUMNS(FREE_COLUMN)
    CC_RECORD_SPRING_COLUMNS(FREE_COLUMN)
#undef FREE_COLUMN
    free(b->events);
    memset(b, 0, sizeof *b);
}

/* ---- checking a buffer read from a file ------------------------------------- */

#define REFUSE(...) (snprintf(why, size, __VA_ARGS__), -1)

static int check_frames(const cc_sample_buffer *b, const cc_sbuf_limits *lim, char *why,
                        size_t size)
{
    size_t rows = 0, springs = 0;
    for (size_t i = 0; i < b->n_frames; i++) {
        size_t n = b->n_cells[i], ns = b->n_springs[i];
        if (n < 1 || n > lim->max_cells)
            return REFUSE("frame %zu: 'cells' is %zu, expected 1 to %zu", i, n, lim->max_cells);
        if (ns != n - 1 && ns != n)
            return REFUSE("frame %zu: 'springs' is %zu for %zu cells, expected %zu or %zu", i, ns,
                          n, n - 1, n);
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
        if (n > b->n_rows - rows || ns > b->n_spring_rows - springs)
            return REFUSE("frame %zu: more cells or springs than the %zu cell rows and %zu spring "
                          "rows",
                          i, b->n_rows, b->n_spring_rows);
        rows += n;
        springs += ns;
    }
    if (rows != b->n_rows || springs != b->n_spring_rows)
        return REFUSE("the frames hold %zu cell rows and %zu spring rows, the buffer %zu and %zu",
                      rows, springs, b->n_rows, b->n_spring_rows);
    return 0;
}

static int check_rows(const cc_sample_buffer *b, const cc_sbuf_limits *lim, char *why, size_t size)
{
    for (size_t r = 0; r < b->n_rows; r++) {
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
    for (size_t r = 0; r < b->n_spring_rows; r++)
        if (!isfinite(b->spring_tension[r]))
            return REFUSE("spring row %zu: 'tension' is not finite", r);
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
