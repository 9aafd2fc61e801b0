/* The operation table of each plugin kind. Every table starts with its own
 * size; fields are only appended, and the host reads none past `size`.
 *
 * ABI 2: a table may be shorter than this header's (down to the kind's
 * CC_*_OPS_SIZE_V2_0 below); the host fills what it lacks with NULL. A
 * larger table (from a newer header) is accepted too.
 *
 * Operations are called once per stage over whole arrays, never per
 * adhesion. They MUST NOT allocate, log, or keep the pointers they are given,
 * and MUST write a finite value for every element they are asked for. All
 * inputs are the state at the start of the stage (MODEL.md §6). */
#ifndef CELLCLUTCH_KINDS_H
#define CELLCLUTCH_KINDS_H

#include <stddef.h>

#include "error.h"
#include "view.h"

/* speed_load: contraction speed of the half-length from the midpoint tension
 * (Eq 1-2). Called in stage 1 for the cells that contract. */
typedef struct cc_speed_load_ops {
    size_t size;
    /* speed[j] = f(tension[j]) >= 0 in µm/min, for j < n. */
    void (*speed)(void *instance, size_t n, const double *tension, double *speed);
} cc_speed_load_ops;

/* cil: contact inhibition of locomotion (Eq 6-7). A plugin gives either
 * relocation_rate (the paper's scheme) or flip_rate (the SI §2 scheme), or
 * neither (no CIL stage); not both. */
typedef struct cc_cil_ops {
    size_t size;
    /* g[j] = g(head_force[j]) in [0, 1] (Eq 6). NULL means g == 1 and the
     * host never computes head factors. */
    void (*head_factor)(void *instance, size_t n, const double *head_force, double *g);
    /* rate[q] >= 0, 1/min: relocation rate of each eligible front-half
     * adhesion of the cells of head-to-head pair q, whose spring carries the
     * compression compression[q] > 0 nN (Eq 7). The host moves the adhesions
     * and flips the cell (MODEL.md §6 stage 4). NULL: no relocation. */
    void (*relocation_rate)(void *instance, size_t n_pairs, const double *compression,
                            double *rate);
    /* Appended after the minimum (a table that ends before it has it NULL).
     * rate[q] >= 0, 1/min: the rate of one repolarisation event of
     * head-to-head pair q (the SI §2 scheme): with probability P(rate[q], dt)
     * the host flips one of the pair's two cells, each chosen with
     * probability 1/2 (p <- -p, every r <- -r), and relocates no adhesion.
     * ABI 2 replaces ABI 1's CC_CIL_FLIP_ONE flag, which changed the meaning
     * of relocation_rate. NULL: no flipping of one partner. */
    void (*flip_rate)(void *instance, size_t n_pairs, const double *compression, double *rate);
} cc_cil_ops;

/* division: which cells divide, at what rate. The host draws the events with
 * the run's probability form and places the daughters (MODEL.md §6 stage 5). */
typedef struct cc_division_ops {
    size_t size;
    /* rate[j] >= 0, 1/min, for every cell of the view. NULL means no division
     * stage. */
    void (*rate)(void *instance, const cc_cells_view *cells, double *rate);
} cc_division_ops;

/* substrate: per-cell adhesion stiffness and detachment force from the
 * cell's midpoint (MODEL.md §8), refreshed at the start of every step. */
#define CC_SUBSTRATE_UNIFORM 0x1u /* values never depend on position: evaluated once */

typedef struct cc_substrate_ops {
    size_t size;
    unsigned flags; /* CC_SUBSTRATE_* */
    /* k[j] > 0 (nN/µm) and F_d[j] > 0 (nN) at midpoints x[j], j < n. */
    void (*evaluate)(void *instance, size_t n, const double *x, double *k, double *F_d);
} cc_substrate_ops;

/* The smallest table of each kind the host accepts: the first ABI-2
 * version. A table at least this large is accepted; the host reads no field
 * past its `size` and takes NULL for every operation appended later. */
#define CC_SPEED_LOAD_OPS_SIZE_V2_0 (offsetof(cc_speed_load_ops, speed) + sizeof(void (*)(void)))
#define CC_CIL_OPS_SIZE_V2_0        offsetof(cc_cil_ops, flip_rate)
#define CC_DIVISION_OPS_SIZE_V2_0   (offsetof(cc_division_ops, rate) + sizeof(void (*)(void)))
#define CC_SUBSTRATE_OPS_SIZE_V2_0  (offsetof(cc_substrate_ops, evaluate) + sizeof(void (*)(void)))

/* boundary: what the ends of the cluster meet. The plugin describes it as
 * data in a cc_boundary_state, which the host turns into terms of the
 * equilibrium system, protrusion limits and topology. */
typedef struct cc_boundary_state {
    int wall_left, wall_right; /* 1 while that wall is present */
    double wall_left_x;        /* a wall at W_L pushes cell 0 by k_w max(0, W_L - a_0) */
    double wall_right_x;       /* a wall at W_R pushes cell N-1 by -k_w max(0, b_{N-1} - W_R) */
    double wall_stiffness;     /* k_w, nN/µm */
    int ring;                  /* 1 on a ring (open until closed): the seam exists */
    int ring_closed;           /* 1 once the closing spring joins cell N-1 to cell 0 */
    double circumference;      /* C, µm; NAN while not known */
} cc_boundary_state;

typedef enum cc_boundary_event {
    CC_BOUNDARY_NONE = 0,
    CC_BOUNDARY_WALLS_RELEASED = 1,
    CC_BOUNDARY_RING_CLOSED = 2
} cc_boundary_event;

typedef struct cc_boundary_ops {
    size_t size;
    /* Called once after the initial cells are laid out (before the first
     * equilibrium): set the initial state. state arrives zeroed with
     * circumference = NAN and wall_stiffness = k_w. */
    int (*init)(void *instance, const cc_cells_view *cells, cc_boundary_state *state,
                cc_error *err);
    /* Called at the start of every step, before the substrate refresh. MAY
     * change state; returns the event it caused (the host then equilibrates
     * and records it). NULL means the boundary never changes. */
    cc_boundary_event (*begin_step)(void *instance, const cc_cells_view *cells,
                                    cc_boundary_state *state);
} cc_boundary_ops;

#endif
