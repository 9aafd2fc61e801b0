/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The elastic substrate's part of the equilibrium (models/MODEL.md §8.1).
 *
 * Unknowns: the midpoints x_j and the substrate's displacement u_v at the
 * points v where attached adhesions are anchored (anchors closer than
 * CC_SUBSTRATE_MERGE_DISTANCE are one point). Adhesion i of cell j, at
 * point v, pulls the cell with f_i = k_j (a_i + u_v - x_j - p_j r_i L_j)
 * and the substrate with -f_i; the plugin's layer_stiffness gives the
 * substrate's own stiffness K between neighbouring points. Cell rows are
 * the rigid system's (equilibrium.c) with each anchor a_i in place of s_i;
 * point rows are (K u)_v = -sum of f_i at v. The whole is symmetric
 * positive definite, and ordered along x (each cell after its last point)
 * every row reaches back only over its own cell's points: eliminated in
 * that order (layer_system.h), it is solved exactly in O(number of
 * adhesions). Between solves the sorted points and their stiffness are
 * kept and updated where adhesions let go or joined, the plugin asked only
 * on windows around the changes (the locality kinds.h asks for): the same
 * to the bit as rebuilding them, which a resumed run does.
 *
 * Pending anchors. An adhesion that attaches (or is placed at the start of
 * a cycle, or in a daughter) gets its anchor at the next equilibrium, on
 * the substrate as the last equilibrium left it, with no force: a + u(a) =
 * s, where s is the place on the cell it was given. The last equilibrium's
 * field is what the state says at the end of every step (no point leaves
 * between the last equilibrium of a step and its end), so a resumed run
 * rebuilds it from the state and goes on bit for bit. */
#ifndef CC_LAYER_H
#define CC_LAYER_H

#include <stddef.h>

#include "cellclutch/error.h"
#include "layer_system.h"
#include "state.h"

typedef struct cc_layer_work {
    size_t cap_adh, cap_cells; /* arrays per adhesion, per cell */
    /* The substrate points of the last accepted solve (the field), sorted. */
    size_t m;
    double *point, *point_u;
    int field_valid; /* 0: rebuild the field from the state before use */
    /* This solve's points: place, displacement, stiffness */
    size_t m_now;
    double *a_now, *u_now, *K_diag, *K_off;
    /* the attached adhesions, sorted by anchor, and each one's point */
    size_t n_adh;
    size_t *adh, *adh_point, *adh_cell;
    /* The list kept from the last solve (valid: list_valid): each
     * adhesion's anchor then, the cells' ids then (list_n of them), the
     * points and stiffness before this solve's update, each new point's
     * index among those (new_point_old) and each kept adhesion's old point
     * (old_of), the windows' points and the plugin's stiffness there, the
     * merged list, and a
     * flag per slot (cap_slots) for the pending ones. */
    int list_valid;
    size_t list_n, cap_slots;
    long *list_id;
    double *adh_anchor, *new_anchor, *a_old, *K_diag_old, *K_off_old, *win_a, *win_diag, *win_off;
    size_t *old_of, *new_point_old, *new_adh, *new_cell;
    unsigned char *is_pending;
    /* pending anchors: slot, place on the cell, anchor, displacement,
     * the first step's slope; the open ones' indices and the settled
     * anchors */
    size_t n_pending;
    size_t *pending, *open_q;
    double *target, *guess, *shift, *prev_a, *prev_g, *chord, *placed;
    /* the system (layer_system.h): the points' diagonal and right-hand
     * side, each adhesion's coupling, the cells' right-hand side and
     * p_j L_j */
    double *point_diag, *point_rhs, *couple, *cell_rhs, *cell_pL;
    cc_layer_system sys;
} cc_layer_work;

void cc_layer_work_free(cc_layer_work *w);

/* Solve the cells' rigid rows (diag, off, rhs of n cells, open chain:
 * off[j] couples j and j+1, before the boundary's corner) together with
 * the substrate, writing the midpoints to x. The points' displacements are
 * kept in the work until cc_layer_accept. Returns 0 or -1 with a message. */
int cc_layer_solve(cc_state *st, cc_layer_work *w, const double *diag, const double *off,
                   const double *rhs, double *x, cc_error *err);

/* The solution was accepted (x already stored in the state): set u and s
 * of every attached adhesion and rebuild the cells' sums. */
void cc_layer_accept(cc_state *st, cc_layer_work *w);

/* Nothing is attached: the substrate is at rest (the field has no point). */
void cc_layer_at_rest(cc_layer_work *w);

/* The state was replaced (a restored checkpoint): the field is rebuilt
 * from it before its next use. */
void cc_layer_forget_field(cc_layer_work *w);
/* Rebuild a forgotten field from the state (at the start of a step).
 * Returns 0 or -1 when out of memory. */
int cc_layer_field(cc_state *st, cc_layer_work *w);

/* The substrate's displacement after the last equilibrium at the n places
 * x (0 everywhere while nothing is attached). Returns 0 or -1 when out of
 * memory. */
int cc_layer_displacement_at(cc_state *st, cc_layer_work *w, size_t n, const double *x,
                             double *out);

/* The field after the last equilibrium: per cell, the substrate's
 * displacement at its midpoint and its share -1/2 sum u_i f_i of the
 * layer's elastic energy. Returns 0 or -1 when out of memory. */
int cc_layer_cell_columns(cc_state *st, cc_layer_work *w, double *substrate_u,
                          double *strain_energy);

/* The placed anchors of the state's attached adhesions (not the pending
 * ones), as slots sorted by anchor, ties by slot, when the last solve's
 * (or rebuilt field's) list is still exactly that: *count of them. NULL
 * when it is not (the state changed since, or was restored): the caller
 * sorts them itself. */
const size_t *cc_layer_sorted_slots(const cc_state *st, const cc_layer_work *w, size_t *count);

/* Force balance of the substrate points at the current state: the largest
 * |(K u)_v + sum f_i| over the points, and the largest single term it
 * sums (its scale). Returns 0 or -1 when out of memory. */
int cc_layer_balance(const cc_state *st, double *worst, double *scale);

#endif
