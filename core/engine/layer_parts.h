/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the elastic substrate's files (layer.c, layer_points.c,
 * layer_pending.c) share; not for the rest of the engine, which uses
 * layer.h. */
#ifndef CC_LAYER_PARTS_H
#define CC_LAYER_PARTS_H

#include <stddef.h>

#include "cellclutch/error.h"
#include "layer.h"
#include "state.h"

/* The layer operations, as the plugin guard names them. */
enum { CC_LAYER_STIFFNESS, CC_LAYER_DISPLACEMENT };

/* Enter the plugin guard for operation op (CC_LAYER_*) of the layer. */
void cc_layer_call(const cc_layer_slot *layer, int op);
/* "the substrate plugin 'NAME' (PATH)", for messages. */
const char *cc_layer_who(const cc_layer_slot *layer);

/* Room for n cells and `adhesions` attached adhesions in every array of w;
 * a clear flag for each of `slots` adhesion slots. 0, or -1 when out of
 * memory. */
int cc_layer_reserve(cc_layer_work *w, size_t n, size_t adhesions);
int cc_layer_reserve_slots(cc_layer_work *w, size_t slots);
size_t cc_layer_attached_total(const cc_state *st);

/* Sort adhesion slots by anchor, ties by slot (a total order). */
void cc_layer_sort_slots(const double *anchor, size_t *slot, size_t n);
/* The attached adhesions with an anchor, sorted, and their points (merged
 * within CC_SUBSTRATE_MERGE_DISTANCE): w->adh, adh_point, a_now, m_now. */
int cc_layer_collect_points(const cc_state *st, cc_layer_work *w);
/* The plugin's stiffness at all the collected points: K_diag, K_off. */
void cc_layer_stiffness_all(const cc_state *st, cc_layer_work *w);
/* Displacement of the last field at the n places x (0 with no point). */
void cc_layer_field_at(const cc_layer_slot *layer, const cc_layer_work *w, size_t n,
                       const double *x, double *out);

/* layer_pending.c: give every pending anchor its place, a + u(a) = s on
 * the last field. 0, or -1 with a message. */
int cc_layer_place_pending(cc_state *st, cc_layer_work *w, cc_error *err);

/* layer_points.c: every point from the state with the plugin's stiffness
 * (0 or -1); the last solve's points updated where adhesions let go or
 * joined (1, 0 when the list must be rebuilt, -1 with a message). */
int cc_layer_all_points(cc_state *st, cc_layer_work *w, cc_error *err);
int cc_layer_keep_points(cc_state *st, cc_layer_work *w, cc_error *err);

#endif
