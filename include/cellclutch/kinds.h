/* SPDX-License-Identifier: GPL-3.0-or-later */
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
 * inputs are the state at the start of the stage (models/MODEL.md §6). */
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
     * and flips the cell (models/MODEL.md §6 stage 4). NULL: no relocation. */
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
 * the run's probability form and places the daughters (models/MODEL.md §6 stage 5). */
typedef struct cc_division_ops {
    size_t size;
    /* rate[j] >= 0, 1/min, for every cell of the view. NULL means no division
     * stage. */
    void (*rate)(void *instance, const cc_cells_view *cells, double *rate);
} cc_division_ops;

/* substrate: per-cell adhesion stiffness and detachment force from the
 * cell's midpoint (models/MODEL.md §8), refreshed at the start of every step. */
#define CC_SUBSTRATE_UNIFORM 0x1u /* values never depend on position: evaluated once */

typedef struct cc_substrate_ops {
    size_t size;
    unsigned flags; /* CC_SUBSTRATE_* */
    /* k[j] > 0 (nN/µm) and F_d[j] > 0 (nN) at midpoints x[j], j < n. */
    void (*evaluate)(void *instance, size_t n, const double *x, double *k, double *F_d);

    /* Appended after the minimum (a table that ends before them has them
     * NULL). An elastic substrate (models/MODEL.md §8.1): the substrate
     * under an attached adhesion is displaced by u(a) from its rest place a
     * (the anchor), so the adhesion's force is k (a + u(a) - z); u is the
     * substrate's linear response to the forces of every attached
     * adhesion, and the host solves for it together with the midpoints in
     * every equilibrium. Both operations are given the anchors of the
     * attached adhesions as points a[0] < a[1] < ... < a[m-1] of the
     * undeformed substrate (sorted, distinct: the host merges anchors
     * closer than CC_SUBSTRATE_MERGE_DISTANCE into one point), m >= 1, with
     * every other point of the substrate free of force. Both NULL: a rigid
     * substrate (u = 0). A plugin gives both or neither.
     *
     * layer_stiffness: the substrate's stiffness matrix K at those points,
     * nN/µm: the forces -K u the substrate exerts at the points when
     * displaced there by u, every other point relaxed. K must be symmetric
     * tridiagonal (the substrate couples only neighbouring points) and
     * positive definite, with non-positive off-diagonal entries:
     * diag[0..m-1], off[0..m-2] (off[i] couples points i and i+1). Called
     * once per equilibrium solve, on all the points or on windows of
     * them: K must be local, diag[i] depending only on a[i-1], a[i],
     * a[i+1] (those of them there are) and off[i] only on a[i], a[i+1],
     * to the bit, so that a window's entries away from its cut ends are
     * the whole list's (the host asks again only around the points that
     * changed since the last solve; plugin-check verifies it). Several
     * windows may come in one call, one after the other: still sorted and
     * distinct, the entries where two meet unused. */
    void (*layer_stiffness)(void *instance, size_t m, const double *a, double *diag, double *off);
    /* layer_displacement: the displacement out[q] at the n points x[q] (any
     * order, anywhere) of the relaxed substrate whose displacement at the
     * points a is u[0..m-1]. Called when adhesions attach (to place each
     * where the substrate now is, with no force) and when frames are
     * recorded (the displacement on a regular grid). */
    void (*layer_displacement)(void *instance, size_t m, const double *a, const double *u, size_t n,
                               const double *x, double *out);
} cc_substrate_ops;

/* Anchors of an elastic substrate closer than this (µm) are one point. */
#define CC_SUBSTRATE_MERGE_DISTANCE 1e-6

/* The smallest table of each kind the host accepts: the first ABI-2
 * version. A table at least this large is accepted; the host reads no field
 * past its `size` and takes NULL for every operation appended later. */
#define CC_SPEED_LOAD_OPS_SIZE_V2_0 (offsetof(cc_speed_load_ops, speed) + sizeof(void (*)(void)))
#define CC_CIL_OPS_SIZE_V2_0        offsetof(cc_cil_ops, flip_rate)
#define CC_DIVISION_OPS_SIZE_V2_0   (offsetof(cc_division_ops, rate) + sizeof(void (*)(void)))
#define CC_SUBSTRATE_OPS_SIZE_V2_0  (offsetof(cc_substrate_ops, evaluate) + sizeof(void (*)(void)))

/* boundary: what the ends of the cluster meet (models/MODEL.md §7). The plugin owns
 * the boundary's physics and its state; the host knows neither walls nor
 * rings.
 *
 * State. Whatever must persist between steps (walls present, a ring closed,
 * a contact set, a circumference) lives in a block of `state_size` bytes
 * (at most CC_BOUNDARY_STATE_MAX) that the host allocates zeroed, hands to
 * every operation, and saves and restores byte for byte in checkpoints. It
 * must be plain data (no pointers): a resumed run gets the bytes back in
 * another process. The instance stays read-only after create.
 *
 * Shape. After init and after every begin_step (and after a checkpoint is
 * restored) the host calls describe and keeps the cc_boundary_shape it
 * fills: the seam and closure of a periodic cluster, and how far the outer
 * ends may go. Stages other than equilibrium read only the shape.
 *
 * Equilibrium (models/MODEL.md §3). For every solve the host assembles the
 * symmetric tridiagonal system of the cells and springs, then
 *   1. begin_solve(state, cells): the plugin picks its first contact set
 *      from the positions before the solve (NULL: no contact set);
 *   2. assemble(state, cells, system): the plugin adds its terms for the
 *      current contact set to diag, off, rhs and corner (NULL: none);
 *   3. the host solves (cyclic when the shape says closed);
 *   4. check_solution(state, cells, x): CC_BOUNDARY_CONSISTENT accepts x;
 *      CC_BOUNDARY_RETRY means the plugin changed its contact set: the host
 *      re-assembles from the cells' rows and goes back to 2;
 *      CC_BOUNDARY_FINAL the same, but the next solution is accepted as it
 *      is (NULL: always consistent).
 * The host gives up after CC_BOUNDARY_MAX_SOLVES solves. Each call is made
 * once per solve, never per cell; cells are the state before the solve (x
 * is the old midpoints, the derived forces may lag; step, time and dt are
 * not set). Only begin_solve and check_solution may write the state block,
 * and only their contact set: the solution must not depend on what an
 * earlier equilibrium left there.
 *
 * Derived forces. end_forces gives the force the boundary puts on cell 0's
 * left end and cell N-1's right end at the current positions: the host adds
 * them to those ends (tension, Eq 5; head force, Eq 6) and to the force
 * balance that --check-invariants verifies, which checks that they are the
 * forces of the terms assemble adds for the accepted contact set. On a
 * closed cluster the right end force is the closing spring's tension (the
 * host records it as spring N-1) and the left end force its opposite.
 *
 * Operations MUST NOT allocate, log, keep the pointers they get, or write
 * outside the arrays and the state block they are given. */
#define CC_BOUNDARY_STATE_MAX  256 /* bytes of a boundary's state block */
#define CC_BOUNDARY_MAX_SOLVES 16  /* solves per equilibrium before the host gives up */

typedef enum cc_boundary_event {
    CC_BOUNDARY_NONE = 0,
    CC_BOUNDARY_WALLS_RELEASED = 1,
    CC_BOUNDARY_RING_CLOSED = 2,
    /* The state changed (a wall moved) without an event to record: the host
     * asks for the shape and equilibrates, as after an event. */
    CC_BOUNDARY_MOVED = 3
} cc_boundary_event;

/* What the host needs to know of the boundary outside equilibrium. */
typedef struct cc_boundary_shape {
    /* C, µm, once known: the cluster lives on a circle of this
     * circumference, its seam joining b_{N-1} to a_0 + C (CIL and division
     * see neighbours across it). NAN: a line, no seam. */
    double period;
    /* 1: a closing spring k_cc (a_0 + C - b_{N-1} - l0) joins cell N-1 to
     * cell 0 across the seam; the equilibrium system is cyclic. */
    int closed;
    /* A division places no cell whose outer end passes these (left <= right): a_0 >= left,
     * b_{N-1} <= right (-HUGE_VAL, HUGE_VAL: nothing there). */
    double left, right;
    /* A protruding front of cell 0 stops at a_0 = protrude_left, of cell
     * N-1 at b_{N-1} = protrude_right (where the boundary head-stops it;
     * -HUGE_VAL, HUGE_VAL: nothing there). */
    double protrude_left, protrude_right;
    /* The largest stiffness (nN/µm) the boundary's terms put on a row of
     * the system: the rounding allowance of the force balance check. */
    double stiffness;
} cc_boundary_shape;

/* The equilibrium system A x = rhs the boundary adds its terms to: the
 * symmetric tridiagonal A of n rows, with diagonal diag[0..n-1],
 * off-diagonal off[0..n-2] (off[j] couples rows j and j+1) and, on a
 * closed cluster, corner coupling rows n-1 and 0 (on two cells the host
 * adds it to off[0]). */
typedef struct cc_boundary_system {
    size_t n;
    double *diag, *off, *rhs;
    double corner; /* 0 on entry */
    /* Set to 1 when a term holds the cluster in place (a stiffness towards a
     * fixed place on the diagonal). Without one and without an attached
     * adhesion the cluster floats: the host keeps its mean position. */
    int anchored; /* 0 on entry */
} cc_boundary_system;

/* What check_solution returns. */
typedef enum cc_boundary_contacts {
    CC_BOUNDARY_CONSISTENT = 0, /* accept the solution */
    CC_BOUNDARY_RETRY = 1,      /* the contact set changed: solve again */
    CC_BOUNDARY_FINAL = 2       /* the contact set changed: solve again, accept that */
} cc_boundary_contacts;

typedef struct cc_boundary_ops {
    size_t size;
    size_t state_size; /* bytes of the state block, <= CC_BOUNDARY_STATE_MAX */
    /* Called once after the initial cells are laid out, before the first
     * equilibrium, with the state block zeroed: set the initial state. */
    int (*init)(void *instance, const cc_cells_view *cells, void *state, cc_error *err);
    /* Called at the start of every step, before the substrate refresh. MAY
     * change state; returns the event it caused (the host then asks for the
     * shape, equilibrates and records the event; CC_BOUNDARY_MOVED is not
     * recorded). A begin_step that changes the terms or the shape MUST say
     * so: CC_BOUNDARY_NONE tells the host that nothing changed, and it
     * neither asks for the shape nor equilibrates. NULL means the boundary
     * never changes. */
    cc_boundary_event (*begin_step)(void *instance, const cc_cells_view *cells, void *state);
    /* Fill the shape (every field) from the state. */
    void (*describe)(const void *instance, const void *state, cc_boundary_shape *shape);
    /* Equilibrium, see above. Each may be NULL. */
    void (*begin_solve)(const void *instance, void *state, const cc_cells_view *cells);
    void (*assemble)(const void *instance, const void *state, const cc_cells_view *cells,
                     cc_boundary_system *system);
    cc_boundary_contacts (*check_solution)(const void *instance, void *state,
                                           const cc_cells_view *cells, const double *x);
    /* Forces (nN, signed, +x) on cell 0's left end and cell N-1's right end
     * at the current positions. NULL: none. */
    void (*end_forces)(const void *instance, const void *state, const cc_cells_view *cells,
                       double *left, double *right);
} cc_boundary_ops;

#endif
