/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One simulated sample: its state, its plugin instances, its random stream
 * and the run plan (models/MODEL.md §6), and the services its stages share
 * (sample_services.c, sim_plugin_calls.c, invariants.c). The stages
 * (stages.h) and the step loop (sim.h) are built on it. */
#ifndef CC_SAMPLE_H
#define CC_SAMPLE_H

#include <gsl/gsl_rng.h>

#include "cellclutch/cellclutch.h"
#include "equilibrium.h"
#include "model.h"
#include "plugin_guard.h"
#include "record.h"
#include "state.h"

/* Which stages and lookups this model needs; the loop skips the rest. */
typedef struct cc_plan {
    int head_factor;       /* CIL gives g(F_h); else g == 1 */
    int cil_stage;         /* CIL relocates adhesions */
    int division_stage;    /* a division plugin with a rate */
    int substrate_dynamic; /* substrate values depend on position */
    int boundary_dynamic;  /* boundary has scheduled events */
} cc_plan;

typedef struct cc_instance {
    const cc_plugin_descriptor *descriptor;
    void *instance;
    int created; /* 1 when create made the instance (destroy it) */
} cc_instance;

/* Every call the host makes into a sample's plugins, each with a phase the
 * guard names when the process dies inside it (plugin_guard.h). Around each
 * call: cc_plugin_enter(&sim->call[CC_CALL_...]) ... cc_plugin_leave(). */
typedef enum cc_plugin_call {
    CC_CALL_SPEED,
    CC_CALL_HEAD_FACTOR,
    CC_CALL_RELOCATION_RATE,
    CC_CALL_FLIP_RATE,
    CC_CALL_DIVISION_RATE,
    CC_CALL_BOUNDARY_INIT,
    CC_CALL_BEGIN_STEP,
    CC_CALL_BOUNDARY_DESCRIBE,
    CC_CALL_BEGIN_SOLVE, /* the four equilibrium operations, in this order */
    CC_CALL_ASSEMBLE,
    CC_CALL_CHECK_SOLUTION,
    CC_CALL_END_FORCES,
    CC_CALL_EVALUATE_INITIAL,
    CC_CALL_EVALUATE,
    CC_CALL_EVALUATE_DAUGHTER,
    CC_CALL_LAYER_STIFFNESS, /* the elastic layer's two operations, in this order */
    CC_CALL_LAYER_DISPLACEMENT,
    CC_CALL_CREATE,                                   /* + the kind */
    CC_CALL_DESTROY = CC_CALL_CREATE + CC_KIND_COUNT, /* + the kind */
    CC_CALL_COUNT = CC_CALL_DESTROY + CC_KIND_COUNT
} cc_plugin_call;

typedef struct cc_sim {
    const cc_model *model;
    const cc_params *P;
    double dt;
    cc_probability_form form;
    cc_integrator integrator;
    long sample;

    cc_state st;
    cc_eq_work eq;
    gsl_rng *rng;
    cc_host host;
    cc_instance mech[CC_KIND_COUNT];
    const cc_speed_load_ops *speed_load;
    const cc_cil_ops *cil;
    const cc_division_ops *division;
    const cc_boundary_ops *boundary;
    const cc_substrate_ops *substrate;
    cc_plan plan;
    char *plugin_who[CC_KIND_COUNT]; /* "the KIND plugin 'NAME' (PATH)" */
    cc_plugin_phase call[CC_CALL_COUNT];

    int derived_stale; /* T, F_h, traction, springs lag the positions */

    long step;   /* steps completed */
    double time; /* = step * dt */

    /* scratch, one entry per cell (grown with the state) */
    size_t scratch_cap;
    double *speed, *g, *rate, *old_L, *new_L, *new_x, *sub_k, *sub_F_d;
    double *substrate_u, *strain_energy; /* the recorded substrate columns */
    /* the last frame's anchors and grid (sim_frame.c), with room for
     * cap_anchors and cap_grid rows, and the anchors' sort keys */
    size_t cap_anchors, cap_grid;
#define CC_SIM_COLUMN(field, name, type, store, unit) type *field;
    CC_RECORD_ANCHOR_COLUMNS(CC_SIM_COLUMN)
    CC_RECORD_GRID_COLUMNS(CC_SIM_COLUMN)
#undef CC_SIM_COLUMN
    struct cc_anchor_key *anchor_keys;
    unsigned char *at_floor;
    size_t *pair_cell; /* left cell of each head-to-head pair */
    double *pair_compression, *pair_rate;
    double *back_ratios; /* A entries: sorted back-half ratios of one cell */
    /* one entry per adhesion: the places (j A + k in the order) that detach
     * or attach this stage (adhesions.c) */
    unsigned *adhesion_changes;
    int *detached_now; /* per cell: adhesions that detached in this step (midstep) */

    /* events of the current step, drained by the runner */
    cc_event *events;
    size_t n_events, cap_events;

    /* running totals for the summary */
    cc_sample_summary totals;
    double cycle_sum;
    long cycle_count;

    int check_invariants;
} cc_sim;

/* Probability of an event of rate `rate` within dt, in the run's form (§6). */
static inline double cc_probability(cc_probability_form form, double rate, double dt)
{
    double q = rate * dt;
    if (form == CC_PROBABILITY_LINEAR) return q < 1 ? q : 1;
    return -__builtin_expm1(-q);
}

/* Free the frame's anchor and grid rows (sim_frame.c). */
void cc_sim_free_frame_rows(cc_sim *sim);
/* Grow the per-cell scratch arrays to the state's capacity. */
int cc_sim_reserve(cc_sim *sim);
/* Append an event of the current step. */
void cc_sim_event(cc_sim *sim, int kind, long cell, long other, double time);
/* Format the phases of sim->call (sim_plugin_calls.c) and prepare the
 * guard on this thread; -1 when out of memory. */
int cc_sim_prepare_plugin_calls(cc_sim *sim);
void cc_sim_free_plugin_calls(cc_sim *sim);
/* Check the values a plugin operation wrote: each of v[0..n) finite and in
 * [lo, hi] (lo itself excluded when lo_open). On the first bad value returns
 * -1 with a message naming the plugin (kind, name and path), what it
 * returned, the element (`element` i, with its cell id when ids is not NULL)
 * and the step. Every check of a plugin's output goes through here. */
int cc_sim_check_plugin_values(const cc_sim *sim, cc_kind kind, const char *what,
                               const char *element, const long *ids, const double *v, size_t n,
                               double lo, double hi, int lo_open, cc_error *err);
/* Verify the invariants after `stage`; -1 with the step, stage and cell at fault. */
int cc_check_invariants(const cc_sim *sim, const char *stage, cc_error *err);

#endif
