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
    size_t nf = b->n_frames, nr = b->n_rows;
    cc_sample_buffer *c = &k->b;
    c->n_frames = c->cap_frames = nf;
    c->step = dup_array(b->step, nf, sizeof *b->step, &ok);
    c->time = dup_array(b->time, nf, sizeof *b->time, &ok);
    c->n_cells = dup_array(b->n_cells, nf, sizeof *b->n_cells, &ok);
    c->n_springs = dup_array(b->n_springs, nf, sizeof *b->n_springs, &ok);
    c->events_before = dup_array(b->events_before, nf, sizeof *b->events_before, &ok);
    c->n_rows = c->cap_rows = nr;
    c->id = dup_array(b->id, nr, sizeof *b->id, &ok);
    c->parent = dup_array(b->parent, nr, sizeof *b->parent, &ok);
    c->x = dup_array(b->x, nr, sizeof *b->x, &ok);
    c->half_length = dup_array(b->half_length, nr, sizeof *b->half_length, &ok);
    c->tension = dup_array(b->tension, nr, sizeof *b->tension, &ok);
    c->traction = dup_array(b->traction, nr, sizeof *b->traction, &ok);
    c->head_force = dup_array(b->head_force, nr, sizeof *b->head_force, &ok);
    c->polarity = dup_array(b->polarity, nr, sizeof *b->polarity, &ok);
    c->attached = dup_array(b->attached, nr, sizeof *b->attached, &ok);
    c->n_spring_rows = c->cap_spring_rows = b->n_spring_rows;
    c->spring_tension =
        dup_array(b->spring_tension, b->n_spring_rows, sizeof *b->spring_tension, &ok);
    c->n_events = c->cap_events = b->n_events;
    c->events = dup_array(b->events, b->n_events, sizeof *b->events, &ok);
    k->cell_offsets = calloc(nf + 1, sizeof *k->cell_offsets);
    k->spring_offsets = calloc(nf + 1, sizeof *k->spring_offsets);
    if (!k->cell_offsets || !k->spring_offsets) ok = 0;
    for (size_t f = 0; ok && f < nf; f++) {
        k->cell_offsets[f + 1] = k->cell_offsets[f] + b->n_cells[f];
        k->spring_offsets[f + 1] = k->spring_offsets[f] + b->n_springs[f];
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
    free(k->cell_offsets);
    free(k->spring_offsets);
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

const size_t *cellclutch_frame_cell_offsets(const cellclutch_result *r, long i, size_t *n)
{
    const cc_kept_sample *k = kept(r, i, n);
    return k && k->b.n_frames ? give(k->cell_offsets, k->b.n_frames + 1, n) : NULL;
}

const size_t *cellclutch_frame_spring_offsets(const cellclutch_result *r, long i, size_t *n)
{
    const cc_kept_sample *k = kept(r, i, n);
    return k && k->b.n_frames ? give(k->spring_offsets, k->b.n_frames + 1, n) : NULL;
}

const long *cellclutch_cell_longs(const cellclutch_result *r, long i, cellclutch_cell_column c,
                                  size_t *n)
{
    const cc_kept_sample *k = kept(r, i, n);
    if (!k) return NULL;
    switch (c) {
    case CELLCLUTCH_CELL_ID:
        return give(k->b.id, k->b.n_rows, n);
    case CELLCLUTCH_CELL_PARENT:
        return give(k->b.parent, k->b.n_rows, n);
    default:
        return NULL;
    }
}

const double *cellclutch_cell_doubles(const cellclutch_result *r, long i, cellclutch_cell_column c,
                                      size_t *n)
{
    const cc_kept_sample *k = kept(r, i, n);
    if (!k) return NULL;
    switch (c) {
    case CELLCLUTCH_CELL_X:
        return give(k->b.x, k->b.n_rows, n);
    case CELLCLUTCH_CELL_HALF_LENGTH:
        return give(k->b.half_length, k->b.n_rows, n);
    case CELLCLUTCH_CELL_TENSION:
        return give(k->b.tension, k->b.n_rows, n);
    case CELLCLUTCH_CELL_TRACTION:
        return give(k->b.traction, k->b.n_rows, n);
    case CELLCLUTCH_CELL_HEAD_FORCE:
        return give(k->b.head_force, k->b.n_rows, n);
    default:
        return NULL;
    }
}

const int *cellclutch_cell_ints(const cellclutch_result *r, long i, cellclutch_cell_column c,
                                size_t *n)
{
    const cc_kept_sample *k = kept(r, i, n);
    if (!k) return NULL;
    switch (c) {
    case CELLCLUTCH_CELL_POLARITY:
        return give(k->b.polarity, k->b.n_rows, n);
    case CELLCLUTCH_CELL_ATTACHED:
        return give(k->b.attached, k->b.n_rows, n);
    default:
        return NULL;
    }
}

const double *cellclutch_spring_tensions(const cellclutch_result *r, long i, size_t *n)
{
    const cc_kept_sample *k = kept(r, i, n);
    return k ? give(k->b.spring_tension, k->b.n_spring_rows, n) : NULL;
}

const cellclutch_event *cellclutch_events(const cellclutch_result *r, long i, size_t *n)
{
    const cc_kept_sample *k = kept(r, i, n);
    return k ? give(k->b.events, k->b.n_events, n) : NULL;
}
