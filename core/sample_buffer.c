/* In-memory record of one sample (core/sample_buffer.h). Arrays grow by
 * doubling; a frame's cell and spring rows are contiguous, so replay hands
 * the writer pointers into the buffer without copying. */
#include "sample_buffer.h"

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
    if (GROW(id, c) || GROW(parent, c) || GROW(x, c) || GROW(half_length, c) || GROW(tension, c) ||
        GROW(traction, c) || GROW(head_force, c) || GROW(polarity, c) || GROW(attached, c))
        return -1;
    b->cap_rows = c;
    return 0;
}

static int reserve_springs(cc_sample_buffer *b, size_t need)
{
    if (need <= b->cap_spring_rows) return 0;
    size_t c = next_cap(b->cap_spring_rows, need);
    if (GROW(spring_tension, c)) return -1;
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
    COPY(id, f->id, r, f->n);
    COPY(parent, f->parent, r, f->n);
    COPY(x, f->x, r, f->n);
    COPY(half_length, f->half_length, r, f->n);
    COPY(tension, f->tension, r, f->n);
    COPY(traction, f->traction, r, f->n);
    COPY(head_force, f->head_force, r, f->n);
    COPY(polarity, f->polarity, r, f->n);
    COPY(attached, f->attached, r, f->n);
    COPY(spring_tension, f->spring_tension, s, f->n_springs);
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
            .id = b->id ? b->id + r : NULL,
            .parent = b->parent ? b->parent + r : NULL,
            .x = b->x ? b->x + r : NULL,
            .half_length = b->half_length ? b->half_length + r : NULL,
            .polarity = b->polarity ? b->polarity + r : NULL,
            .tension = b->tension ? b->tension + r : NULL,
            .traction = b->traction ? b->traction + r : NULL,
            .head_force = b->head_force ? b->head_force + r : NULL,
            .attached = b->attached ? b->attached + r : NULL,
            .n_springs = b->n_springs[i],
            .spring_tension = b->spring_tension ? b->spring_tension + s : NULL,
        };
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
    return b->cap_frames * (sizeof(long) + sizeof(double) + 3 * sizeof(size_t)) +
           b->cap_rows * (2 * sizeof(long) + 5 * sizeof(double) + 2 * sizeof(int)) +
           b->cap_spring_rows * sizeof(double) + b->cap_events * sizeof(cc_event);
}

void cc_sbuf_free(cc_sample_buffer *b)
{
    if (!b) return;
    free(b->step);
    free(b->time);
    free(b->n_cells);
    free(b->n_springs);
    free(b->events_before);
    free(b->id);
    free(b->parent);
    free(b->x);
    free(b->half_length);
    free(b->tension);
    free(b->traction);
    free(b->head_force);
    free(b->polarity);
    free(b->attached);
    free(b->spring_tension);
    free(b->events);
    memset(b, 0, sizeof *b);
}
