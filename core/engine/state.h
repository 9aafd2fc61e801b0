/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The state of one cluster, as flat arrays: a structure of arrays over cells
 * (index j = 0 .. n-1, left to right) and one flat adhesion array with A =
 * N_back + N_front slots per cell (cell j owns slots j*A .. j*A + A-1). Cell
 * ids are stable across divisions; parent is -1 for an initial cell. */
#ifndef CC_STATE_H
#define CC_STATE_H

#include <stddef.h>

#include "cellclutch/kinds.h"

/* The boundary plugin bound to a cluster: its operations and instance, the
 * shape it last described, and its state block (kinds.h), which the host
 * allocates here and the checkpoint saves byte for byte. With no plugin
 * bound (ops NULL) the ends are free. */
typedef struct cc_boundary_slot {
    const cc_boundary_ops *ops;
    void *instance;
    cc_boundary_shape shape;
    size_t state_size;
    /* what the crash guard says during begin_solve, assemble,
     * check_solution and end_forces (in that order); NULL: nothing */
    const struct cc_plugin_phase *calls;
    _Alignas(16) unsigned char state[CC_BOUNDARY_STATE_MAX];
} cc_boundary_slot;

/* The substrate plugin's elastic layer (kinds.h), when it has one: its
 * operations, instance and what the crash guard says during
 * layer_stiffness and layer_displacement (in that order). ops NULL: rigid. */
typedef struct cc_layer_slot {
    const cc_substrate_ops *ops;
    void *instance;
    const struct cc_plugin_phase *calls;
} cc_layer_slot;

typedef struct cc_state {
    size_t n;   /* cells */
    size_t cap; /* allocated cells */
    size_t A;   /* adhesions per cell */

    /* per cell */
    double *x;         /* midpoint, µm */
    double *L;         /* half-length, µm */
    int *p;            /* polarity +1 / -1 */
    long *id, *parent; /* stable ids; parent id or -1 */
    double *k, *F_d;   /* substrate values where the cell is (lagged, §8) */

    /* derived at the last equilibrium (§4) */
    double *tension;    /* T_j (Eq 5) */
    double *head_force; /* F_h,j (Eq 6) */
    double *traction;   /* sum of adhesion forces */
    int *attached;      /* attached adhesion count */
    double *spring; /* tension of spring j (cell j to j+1); index n-1: the ring's closing spring */

    double *last_protrusion; /* time of the cell's last protrusion, NAN before its first */

    /* Per cell: sums over its attached adhesions, kept current by every change
     * of att, r or s (cc_sums_change, cc_sums_refresh), so that equilibrium
     * and the derived forces cost O(N) per step, not O(N A). Anchors enter
     * relative to the cell's reference place sum_ref (its midpoint when the
     * sums were last rebuilt), which keeps them exact to rounding however
     * far the cluster travels. */
    double *sum_ref;           /* reference place of the anchor sums, µm */
    double *sum_s, *sum_r;     /* attached: sum of (s - sum_ref), sum of r */
    double *front_s, *front_r; /* the same over attached adhesions with r > 0 */
    int *front_n;              /* attached adhesions with r > 0 */
    /* run.integrator: midstep (stage_contract.c): contraction time, min,
     * owed to a cycle that began within the last step */
    double *carry;

    /* per adhesion, n*A used */
    double *r;          /* ratio towards the front, [-1, 1] */
    double *s;          /* substrate anchor when attached */
    unsigned char *att; /* 1 attached, 0 detached */
    /* run.integrator: midstep (adhesions.c): 1 when it attached in the last
     * attach stage */
    unsigned char *recent;
    /* An elastic substrate (layer.h): the adhesion's anchor, its rest place
     * on the undeformed substrate (NAN until the next equilibrium places it
     * where the substrate is: pending), and the substrate's displacement
     * there after the last equilibrium, so that s = anchor + u. A rigid
     * substrate leaves anchor NAN and u 0. */
    double *anchor, *u;
    /* Per cell, a permutation of its slots 0..A-1 whose first attached[j]
     * entries are the attached ones: the detach and attach loops visit
     * exactly the adhesions they test, with no unpredictable branch on att. */
    unsigned *order;

    long next_id;
    cc_boundary_slot boundary;
    cc_layer_slot layer;
} cc_state;

/* Every array of cc_state as X(type, name): per cell (cap entries), and per
 * adhesion (cap * A entries). Allocation, shifting and the checkpoint go
 * through these lists, so a new array cannot be missed by one of them. */
#define CC_STATE_CELL_ARRAYS(X)                                                                    \
    X(double, x)                                                                                   \
    X(double, L)                                                                                   \
    X(int, p)                                                                                      \
    X(long, id)                                                                                    \
    X(long, parent)                                                                                \
    X(double, k)                                                                                   \
    X(double, F_d)                                                                                 \
    X(double, tension)                                                                             \
    X(double, head_force)                                                                          \
    X(double, traction)                                                                            \
    X(int, attached)                                                                               \
    X(double, spring)                                                                              \
    X(double, last_protrusion)                                                                     \
    X(double, sum_ref)                                                                             \
    X(double, sum_s)                                                                               \
    X(double, sum_r)                                                                               \
    X(double, front_s)                                                                             \
    X(double, front_r)                                                                             \
    X(int, front_n)                                                                                \
    X(double, carry)
#define CC_STATE_ADHESION_ARRAYS(X)                                                                \
    X(double, r)                                                                                   \
    X(double, s)                                                                                   \
    X(unsigned char, att)                                                                          \
    X(unsigned char, recent)                                                                       \
    X(double, anchor)                                                                              \
    X(double, u)                                                                                   \
    X(unsigned, order)

int cc_state_init(cc_state *st, size_t n, size_t A);
void cc_state_free(cc_state *st);
/* Make room for one more cell; returns 0 or -1 when out of memory. */
int cc_state_reserve(cc_state *st, size_t n);
/* Open slot j (shifting cells j.. right by one); the new cell's fields are
 * left for the caller to fill. Capacity must already suffice. */
void cc_state_insert_gap(cc_state *st, size_t j);

/* Left and right ends. */
static inline double cc_left_end(const cc_state *st, size_t j)
{
    return st->x[j] - st->L[j];
}
static inline double cc_right_end(const cc_state *st, size_t j)
{
    return st->x[j] + st->L[j];
}

/* Whether a closing spring joins cell N-1 to cell 0 across the seam. */
static inline int cc_ring_closed(const cc_state *st)
{
    return st->boundary.shape.closed;
}

/* Number of springs: n-1 open, n on a closed ring (n >= 2), 1 for a closed ring of one cell. */
static inline size_t cc_spring_count(const cc_state *st)
{
    if (st->n == 0) return 0;
    return cc_ring_closed(st) ? st->n : st->n - 1;
}

/* Rebuild cell j's adhesion sums, attached count and order from its arrays;
 * after any change other than single attach/detach events. */
void cc_sums_refresh(cc_state *st, size_t j);
/* Rebuild only cell j's sums from the attached prefix of its order (after
 * the anchors s moved, as an elastic substrate's do at every equilibrium). */
void cc_sums_recount(cc_state *st, size_t j);
void cc_sums_refresh_all(cc_state *st);

/* Adhesion a (flat index) of cell j joins (sign +1) or leaves (-1) the
 * attached sums; its r and s are as they are now. (The caller keeps att
 * and order, see cc_stage_detach and cc_stage_attach.) */
static inline void cc_sums_change(cc_state *st, size_t j, size_t a, int sign)
{
    double ds = st->s[a] - st->sum_ref[j], r = st->r[a];
    if ((st->attached[j] += sign) == 0) {
        st->sum_s[j] = st->sum_r[j] = 0; /* no rounding residue when none is left */
    } else {
        st->sum_s[j] += sign * ds;
        st->sum_r[j] += sign * r;
    }
    /* Whether the adhesion is in front is a coin toss per event: counted
     * without a branch, which would be mispredicted half the time. */
    int front = sign * (r > 0);
    if ((st->front_n[j] += front) == 0) {
        st->front_s[j] = st->front_r[j] = 0;
    } else {
        st->front_s[j] += front * ds;
        st->front_r[j] += front * r;
    }
}

/* The force k_j (s_a - z_a) of attached adhesion a (flat index) on its
 * cell j, z_a = x_j + p_j L_j r_a its place on the cell (models/MODEL.md §2). */
static inline double cc_adhesion_force(const cc_state *st, size_t j, size_t a)
{
    return st->k[j] * (st->s[a] - (st->x[j] + st->p[j] * st->L[j] * st->r[a]));
}

/* The shape of free ends: no seam, nothing at the ends. */
void cc_boundary_shape_free(cc_boundary_shape *shape);

/* A read-only view for plugins. */
cc_cells_view cc_state_view(const cc_state *st, long step, double time, double dt);

/* The neighbour of cell j on `side` (+1 right, -1 left) and the end of it
 * that faces j, in j's coordinates: the next cell, or across the ring's seam
 * once the circumference is known (closed, or given). Returns 0 when there is
 * none. `across_seam` tells whether it was found across the seam. */
static inline int cc_neighbour(const cc_state *st, size_t j, int side, size_t *nb, double *facing,
                               int *across_seam)
{
    size_t n = st->n;
    double C = st->boundary.shape.period;
    int seam = C == C; /* a known period: the cluster lives on a circle */
    *across_seam = 0;
    if (side > 0) {
        if (j + 1 < n) {
            *nb = j + 1;
            *facing = cc_left_end(st, j + 1);
            return 1;
        }
        if (!seam) return 0;
        *nb = 0;
        *facing = cc_left_end(st, 0) + C;
    } else {
        if (j > 0) {
            *nb = j - 1;
            *facing = cc_right_end(st, j - 1);
            return 1;
        }
        if (!seam) return 0;
        *nb = n - 1;
        *facing = cc_right_end(st, n - 1) - C;
    }
    *across_seam = 1;
    return 1;
}
#endif
