/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The stages of a step (models/MODEL.md §6), each in its own file, called
 * by the step loop (sim.c) in order. */
#ifndef CC_STAGES_H
#define CC_STAGES_H

#include "sample.h"

/* Stages (each in its own file). They return 1 when a force changed (the
 * caller equilibrates), 0 when not, -1 on failure. */
int cc_stage_contract(cc_sim *sim, cc_error *err);
int cc_stage_detach(cc_sim *sim);
void cc_stage_attach(cc_sim *sim);
int cc_stage_cil(cc_sim *sim, cc_error *err);
int cc_stage_divide(cc_sim *sim, cc_error *err);

/* Eq 3: a new contraction cycle for cell j: adhesions at rest, all attached. */
void cc_place_adhesions(cc_sim *sim, size_t j);
#endif
