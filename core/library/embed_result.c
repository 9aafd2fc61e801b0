/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libcellclutch's results (engine.h): the summaries of a run and the frames
 * kept, read in place. */
#include <stdlib.h>
#include <string.h>

#include "embed.h"

_Static_assert(sizeof(cellclutch_event) == sizeof(cc_event) &&
                   offsetof(cellclutch_event, step) == offsetof(cc_event, step) &&
                   offsetof(cellclutch_event, time) == offsetof(cc_event, time) &&
                   offsetof(cellclutch_event, kind) == offsetof(cc_event, kind) &&
                   offsetof(cellclutch_event, cell) == offsetof(cc_event, cell) &&
                   offsetof(cellclutch_event, other) == offsetof(cc_event, other),
               "cellclutch_event is cc_event");

/* A copy of n items of `size` bytes (NULL for none); *ok cleared on no memory. */
static void *dup_array(const void *src, size_t n, size_t size, int *ok)
{
    if (n == 0 || !src) return NULL;
    void *d = malloc(n * size);
    if (!d) {
        *ok = 0;
        return NULL;
    }
    memcpy(d, src, n * size);
    return d;
}

int cc_kept_copy(cc_kept_sample *k, const cc_sample_buffer *b)
{
    cc_kept_free(k);
    int ok = 1;
    size_t nf = b->n_frames;
    cc_sample_buffer *c = &k->b;
    c->n_frames = c->cap_frames = nf;
    c->step = dup_array(b->step, nf, sizeof *b->step, &ok);
    c->time = dup_array(b->time, nf, sizeof *b->time, &ok);
    c->events_before = dup_array(b->events_before, nf, sizeof *b->events_before, &ok);
#define DUP_COLUMN(field, name, type, store, unit)                                                 \
    c->field = dup_array(b->field, rows, sizeof *b->field, &ok);
#define DUP_GROUP(group, count, COLUMNS, offset)                                                   \
    {                                                                                              \
        size_t rows = c->rows[CC_GROUP_##group] = c->cap_rows[CC_GROUP_##group] =                  \
            b->rows[CC_GROUP_##group];                                                             \
        COLUMNS(DUP_COLUMN)                                                                        \
    }
    CC_RECORD_GROUPS(DUP_GROUP)
#undef DUP_GROUP
#undef DUP_COLUMN
    c->n_events = c->cap_events = b->n_events;
    c->events = dup_array(b->events, b->n_events, sizeof *b->events, &ok);
    for (int g = 0; g < CC_GROUP_COUNT; g++) {
        c->per_frame[g] = dup_array(b->per_frame[g], nf, sizeof *b->per_frame[g], &ok);
        k->offsets[g] = calloc(nf + 1, sizeof *k->offsets[g]);
        if (!k->offsets[g]) ok = 0;
        for (size_t f = 0; ok && f < nf; f++)
            k->offsets[g][f + 1] = k->offsets[g][f] + b->per_frame[g][f];
    }
    if (!ok) {
        cc_kept_free(k);
        return -1;
    }
    k->present = 1;
    return 0;
}

void cc_kept_free(cc_kept_sample *k)
{
    cc_sbuf_free(&k->b);
    for (int g = 0; g < CC_GROUP_COUNT; g++)
        free(k->offsets[g]);
    *k = (cc_kept_sample){0};
}

void cellclutch_result_free(cellclutch_result *r)
{
    if (!r) return;
    for (long s = 0; r->kept && s < r->samples_asked; s++)
        cc_kept_free(&r->kept[s]);
    free(r->kept);
    free(r->run.samples);
    free(r);
}

long cellclutch_result_samples(const cellclutch_result *r)
{
    return r ? r->run.n_samples : 0;
}

unsigned long long cellclutch_result_seed(const cellclutch_result *r)
{
    return r ? r->seed : 0;
}

int cellclutch_result_signal(const cellclutch_result *r)
{
    return r ? r->run.signal : 0;
}

int cellclutch_result_stopped(const cellclutch_result *r)
{
    return r ? r->stopped : 0;
}

double cellclutch_result_wall_seconds(const cellclutch_result *r)
{
    return r ? r->run.wall_seconds : 0;
}

double cellclutch_result_steps_per_second(const cellclutch_result *r)
{
    return r ? r->run.steps_per_second : 0;
}

int cellclutch_result_summary(const cellclutch_result *r, long i, cellclutch_sample_summary *out)
{
    if (!r || !out || i < 0 || i >= r->run.n_samples) return CELLCLUTCH_BAD_INPUT;
    const cc_sample_summary *s = &r->run.samples[i];
    *out = (cellclutch_sample_summary){.sample = s->sample,
                                       .steps = s->steps,
                                       .time_final = s->time_final,
                                       .cells_initial = s->cells_initial,
                                       .cells_final = s->cells_final,
                                       .com_initial = s->com_initial,
                                       .com_final = s->com_final,
                                       .protrusions = s->protrusions,
                                       .mean_cycle_time = s->mean_cycle_time,
                                       .flips = s->flips,
                                       .first_flip_time = s->first_flip_time,
                                       .divisions = s->divisions};
    return CELLCLUTCH_OK;
}

/* Sample i's record, or NULL (with *n = 0). */
static const cc_kept_sample *kept(const cellclutch_result *r, long i, size_t *n)
{
    if (n) *n = 0;
    if (!r || !r->kept || i < 0 || i >= r->run.n_samples || !r->kept[i].present) return NULL;
    return &r->kept[i];
}

/* p with *n = len, or NULL with *n = 0 when there is nothing. */
static const void *give(const void *p, size_t len, size_t *n)
{
    if (!p || len == 0) return NULL;
    if (n) *n = len;
    return p;
}

const long *cellclutch_frame_steps(const cellclutch_result *r, long i, size_t *n)
{
    const cc_kept_sample *k = kept(r, i, n);
    return k ? give(k->b.step, k->b.n_frames, n) : NULL;
}

const double *cellclutch_frame_times(const cellclutch_result *r, long i, size_t *n)
{
    const cc_kept_sample *k = kept(r, i, n);
    return k ? give(k->b.time, k->b.n_frames, n) : NULL;
}

/* The n_frames + 1 offsets of group g's rows in sample i's frames. */
static const size_t *group_offsets(const cellclutch_result *r, long i, int g, size_t *n)
{
    const cc_kept_sample *k = kept(r, i, n);
    return k && k->b.n_frames ? give(k->offsets[g], k->b.n_frames + 1, n) : NULL;
}

const size_t *cellclutch_frame_cell_offsets(const cellclutch_result *r, long i, size_t *n)
{
    return group_offsets(r, i, CC_GROUP_cells, n);
}

const size_t *cellclutch_frame_spring_offsets(const cellclutch_result *r, long i, size_t *n)
{
    return group_offsets(r, i, CC_GROUP_springs, n);
}

/* The per-cell columns of engine.h are the columns of record.h, in order. */
_Static_assert((int)CELLCLUTCH_CELL_ID == CC_CELL_COLUMN_id &&
                   (int)CELLCLUTCH_CELL_PARENT == CC_CELL_COLUMN_parent &&
                   (int)CELLCLUTCH_CELL_X == CC_CELL_COLUMN_x &&
                   (int)CELLCLUTCH_CELL_HALF_LENGTH == CC_CELL_COLUMN_half_length &&
                   (int)CELLCLUTCH_CELL_TENSION == CC_CELL_COLUMN_tension &&
                   (int)CELLCLUTCH_CELL_TRACTION == CC_CELL_COLUMN_traction &&
                   (int)CELLCLUTCH_CELL_HEAD_FORCE == CC_CELL_COLUMN_head_force &&
                   (int)CELLCLUTCH_CELL_POLARITY == CC_CELL_COLUMN_polarity &&
                   (int)CELLCLUTCH_CELL_ATTACHED == CC_CELL_COLUMN_attached &&
                   (int)CELLCLUTCH_CELL_SUBSTRATE_U == CC_CELL_COLUMN_substrate_u &&
                   (int)CELLCLUTCH_CELL_STRAIN_ENERGY == CC_CELL_COLUMN_strain_energy &&
                   CC_CELL_COLUMN_COUNT == CELLCLUTCH_CELL_STRAIN_ENERGY + 1,
               "cellclutch_cell_column follows CC_RECORD_CELL_COLUMNS");

/* Column c of a kept sample when it holds values of C type `type` (a
 * pointer to that type), else NULL. */
typedef enum { HOLDS_LONG, HOLDS_DOUBLE, HOLDS_INT } holds;
#define HOLDS(type)                                                                                \
    _Generic((type *)0, long * : HOLDS_LONG, double * : HOLDS_DOUBLE, int * : HOLDS_INT)

static const void *cell_column(const cc_kept_sample *k, cellclutch_cell_column c, holds want)
{
    switch ((int)c) {
#define CELL_CASE(field, name, type, store, unit)                                                  \
    case CC_CELL_COLUMN_##field:                                                                   \
        return HOLDS(type) == want ? (const void *)k->b.field : NULL;
        CC_RECORD_CELL_COLUMNS(CELL_CASE)
#undef CELL_CASE
    default:
        return NULL;
    }
}

const long *cellclutch_cell_longs(const cellclutch_result *r, long i, cellclutch_cell_column c,
                                  size_t *n)
{
    const cc_kept_sample *k = kept(r, i, n);
    return k ? give(cell_column(k, c, HOLDS_LONG), k->b.rows[CC_GROUP_cells], n) : NULL;
}

const double *cellclutch_cell_doubles(const cellclutch_result *r, long i, cellclutch_cell_column c,
                                      size_t *n)
{
    const cc_kept_sample *k = kept(r, i, n);
    return k ? give(cell_column(k, c, HOLDS_DOUBLE), k->b.rows[CC_GROUP_cells], n) : NULL;
}

const int *cellclutch_cell_ints(const cellclutch_result *r, long i, cellclutch_cell_column c,
                                size_t *n)
{
    const cc_kept_sample *k = kept(r, i, n);
    return k ? give(cell_column(k, c, HOLDS_INT), k->b.rows[CC_GROUP_cells], n) : NULL;
}

const double *cellclutch_spring_tensions(const cellclutch_result *r, long i, size_t *n)
{
    const cc_kept_sample *k = kept(r, i, n);
    return k ? give(k->b.spring_tension, k->b.rows[CC_GROUP_springs], n) : NULL;
}

const cellclutch_event *cellclutch_events(const cellclutch_result *r, long i, size_t *n)
{
    const cc_kept_sample *k = kept(r, i, n);
    return k ? give(k->b.events, k->b.n_events, n) : NULL;
}

const size_t *cellclutch_frame_anchor_offsets(const cellclutch_result *r, long i, size_t *n)
{
    return group_offsets(r, i, CC_GROUP_anchors, n);
}

const size_t *cellclutch_frame_grid_offsets(const cellclutch_result *r, long i, size_t *n)
{
    return group_offsets(r, i, CC_GROUP_grid, n);
}

const double *cellclutch_substrate_doubles(const cellclutch_result *r, long i,
                                           cellclutch_substrate_column c, size_t *n)
{
    const cc_kept_sample *k = kept(r, i, n);
    if (!k) return NULL;
    const cc_sample_buffer *b = &k->b;
    size_t anchors = b->rows[CC_GROUP_anchors], grid = b->rows[CC_GROUP_grid];
    switch (c) {
    case CELLCLUTCH_ANCHOR_X:
        return give(b->anchor_x, anchors, n);
    case CELLCLUTCH_ANCHOR_U:
        return give(b->anchor_u, anchors, n);
    case CELLCLUTCH_ANCHOR_FORCE:
        return give(b->anchor_force, anchors, n);
    case CELLCLUTCH_GRID_X:
        return give(b->grid_x, grid, n);
    case CELLCLUTCH_GRID_U:
        return give(b->grid_u, grid, n);
    }
    return NULL;
}

const long *cellclutch_anchor_cells(const cellclutch_result *r, long i, size_t *n)
{
    const cc_kept_sample *k = kept(r, i, n);
    return k ? give(k->b.anchor_cell, k->b.rows[CC_GROUP_anchors], n) : NULL;
}
