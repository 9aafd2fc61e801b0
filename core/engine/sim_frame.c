/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The recorded frame of a sample's state (sim.h): the columns of record.h,
 * and on an elastic substrate its anchors and its displacement on the
 * grid, those of them that output.substrate names (models/MODEL.md §8.1). */
#include <math.h>
#include <stdlib.h>

#include "layer.h"
#include "sim.h"

/* An attached adhesion's anchor and slot: sorted by anchor, then slot
 * (which orders by cell), the order is total and so the same on every
 * run. */
struct cc_anchor_key {
    double anchor;
    size_t slot;
};

static int by_anchor(const void *pa, const void *pb)
{
    const struct cc_anchor_key *a = pa, *b = pb;
    if (a->anchor != b->anchor) return a->anchor < b->anchor ? -1 : 1;
    return (a->slot > b->slot) - (a->slot < b->slot);
}

static int grow(void **p, size_t size, size_t n)
{
    void *q = realloc(*p, n * size);
    if (!q) return -1;
    *p = q;
    return 0;
}

#define GROW_COLUMN(field, name, type, store, unit)                                                \
    || grow((void **)&sim->field, sizeof *sim->field, cap)

/* Room for n anchors (with their keys) and g grid points. */
static int reserve(cc_sim *sim, size_t n, size_t g)
{
    if (n > sim->cap_anchors) {
        size_t cap = n + n / 2 + 16;
        if (grow((void **)&sim->anchor_keys, sizeof *sim->anchor_keys, cap)
                CC_RECORD_ANCHOR_COLUMNS(GROW_COLUMN))
            return -1;
        sim->cap_anchors = cap;
    }
    if (g > sim->cap_grid) {
        size_t cap = g + g / 2 + 16;
        if (0 CC_RECORD_GRID_COLUMNS(GROW_COLUMN)) return -1;
        sim->cap_grid = cap;
    }
    return 0;
}

#undef GROW_COLUMN

void cc_sim_free_frame_rows(cc_sim *sim)
{
#define FREE_COLUMN(field, name, type, store, unit) free(sim->field);
    CC_RECORD_ANCHOR_COLUMNS(FREE_COLUMN)
    CC_RECORD_GRID_COLUMNS(FREE_COLUMN)
#undef FREE_COLUMN
    free(sim->anchor_keys);
}

/* The anchors of the attached adhesions placed on the substrate (a
 * pending one, NAN, has neither place nor force yet), sorted; returns how
 * many, or -1 when out of memory. */
static long anchor_rows(cc_sim *sim)
{
    const cc_state *st = &sim->st;
    size_t A = st->A, n = 0;
    for (size_t j = 0; j < st->n; j++)
        n += (size_t)st->attached[j];
    if (reserve(sim, n, 0) != 0) return -1;
    /* the layer's list when it is the state's (layer.h), else sorted here */
    size_t listed = 0;
    const size_t *sorted =
        st->layer.ops ? cc_layer_sorted_slots(st, &sim->eq.layer, &listed) : NULL;
    if (sorted) {
        for (size_t q = 0; q < listed; q++)
            sim->anchor_keys[q] = (struct cc_anchor_key){st->anchor[sorted[q]], sorted[q]};
        n = listed;
    } else {
        n = 0;
        for (size_t j = 0; j < st->n; j++) {
            const unsigned *order = st->order + j * A;
            for (int k = 0; k < st->attached[j]; k++) {
                size_t a = j * A + order[k];
                if (st->anchor[a] == st->anchor[a])
                    sim->anchor_keys[n++] = (struct cc_anchor_key){st->anchor[a], a};
            }
        }
        qsort(sim->anchor_keys, n, sizeof *sim->anchor_keys, by_anchor);
    }
    for (size_t q = 0; q < n; q++) {
        size_t a = sim->anchor_keys[q].slot, j = a / A;
        sim->anchor_x[q] = st->anchor[a];
        sim->anchor_u[q] = st->u[a];
        sim->anchor_force[q] = -cc_adhesion_force(st, j, a); /* the cell pulls it with +f */
        sim->anchor_cell[q] = st->id[j];
    }
    return (long)n;
}

/* The grid x = k h from the leftmost rear edge less the margin to the
 * rightmost front edge plus it, and u there; returns its points, or -1
 * when out of memory or beyond CC_RECORD_MAX_GRID. */
static long grid_rows(cc_sim *sim)
{
    cc_state *st = &sim->st;
    const cc_model *m = sim->model;
    int given = m->grid_spacing > 0; /* 0: a model the loader did not make */
    double h = given ? m->grid_spacing : CC_GRID_SPACING_DEFAULT;
    double margin = given ? m->grid_margin : CC_GRID_MARGIN_DEFAULT;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (size_t j = 0; j < st->n; j++) {
        lo = fmin(lo, st->x[j] - st->L[j]);
        hi = fmax(hi, st->x[j] + st->L[j]);
    }
    if (st->n == 0) return 0;
    double k0 = ceil((lo - margin) / h), k1 = floor((hi + margin) / h);
    double points = k1 - k0 + 1;
    if (!(points >= 0 && points <= (double)CC_RECORD_MAX_GRID)) return -1;
    size_t g = (size_t)points;
    if (reserve(sim, 0, g) != 0) return -1;
    for (size_t q = 0; q < g; q++)
        sim->grid_x[q] = (k0 + (double)q) * h;
    if (cc_layer_displacement_at(st, &sim->eq.layer, g, sim->grid_x, sim->grid_u) != 0) return -1;
    return (long)g;
}

/* The recorded columns (record.h) of the state: one line for each. */
int cc_sim_frame(cc_sim *sim, cc_frame *frame)
{
    cc_state *st = &sim->st;
    int rc = 0;
    if (st->layer.ops) {
        rc = cc_layer_cell_columns(st, &sim->eq.layer, sim->substrate_u, sim->strain_energy);
    } else {
        for (size_t j = 0; j < st->n; j++)
            sim->substrate_u[j] = sim->strain_energy[j] = 0;
    }
    *frame = (cc_frame){
        .step = sim->step,
        .time = sim->time,
        .n = st->n,
        .id = st->id,
        .parent = st->parent,
        .x = st->x,
        .half_length = st->L,
        .polarity = st->p,
        .tension = st->tension,
        .traction = st->traction,
        .head_force = st->head_force,
        .attached = st->attached,
        .substrate_u = sim->substrate_u,
        .strain_energy = sim->strain_energy,
        .n_springs = cc_spring_count(st),
        .spring_tension = st->spring,
    };
    unsigned recorded = st->layer.ops ? cc_model_recorded(sim->model) : 0u;
    if (rc != 0 || !(recorded & CC_OBS_SUBSTRATE)) return rc;
    long anchors = recorded & CC_OBS_ANCHORS ? anchor_rows(sim) : 0;
    long grid = anchors < 0 ? -1 : recorded & CC_OBS_GRID ? grid_rows(sim) : 0;
    if (grid < 0) return -1;
    frame->n_anchors = (size_t)anchors;
#define SET_COLUMN(field, name, type, store, unit) frame->field = sim->field;
    CC_RECORD_ANCHOR_COLUMNS(SET_COLUMN)
    frame->n_grid = (size_t)grid;
    CC_RECORD_GRID_COLUMNS(SET_COLUMN)
#undef SET_COLUMN
    return 0;
}
