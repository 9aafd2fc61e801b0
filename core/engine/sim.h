/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One sample advanced one step at a time (models/MODEL.md §6): creation of
 * its initial state and plugin instances, the step loop, its frames and
 * summary. The sample's data and services are in sample.h. */
#ifndef CC_SIM_H
#define CC_SIM_H

#include "sample.h"

/* Lay out the initial state for `sample` (its stream from (seed, sample)),
 * create the plugin instances, and equilibrate. Returns NULL with a message
 * on failure. */
cc_sim *cc_sim_create(const cc_model *model, unsigned long long seed, long sample,
                      int check_invariants, cc_error *err);
void cc_sim_free(cc_sim *sim);

/* Advance one step. Returns 0, or -1 with a message (a plugin failure, an
 * invariant broken under check_invariants). */
int cc_sim_step(cc_sim *sim, cc_error *err);

/* Ask the boundary plugin for its shape (kinds.h) after its state changed:
 * init, begin_step, a restored checkpoint. */
void cc_sim_boundary_describe(cc_sim *sim);

/* The current state as a frame (valid until the next step). */
/* The recorded frame of the current state (its arrays valid until the next
 * step). Returns 0, or -1 when out of memory. */
int cc_sim_frame(cc_sim *sim, cc_frame *frame);
/* The state was replaced behind the engine's back (a restored checkpoint):
 * forget what it derived from the old one. */
void cc_sim_state_replaced(cc_sim *sim);

/* The summary so far. */
void cc_sim_summary(const cc_sim *sim, cc_sample_summary *summary);

#endif
