/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One sample, start to end: its first frame, its steps (with pauses for
 * checkpoints), the frame it stopped on after a signal, and the whole of
 * it. It sits below every driver: the ensemble runs it as its per-job
 * function for a plain run and a sweep (run_plain.c), and the checkpointed
 * driver (checkpoint_run.c) runs it in pieces. What a caller follows of a
 * sample comes in as hooks, never from a global. */
#ifndef CC_SAMPLE_RUN_H
#define CC_SAMPLE_RUN_H

#include "cellclutch/error.h"
#include "model.h"
#include "output_h5.h"
#include "progress.h"
#include "record.h"
#include "sample_buffer.h"

/* What an embedding caller (embed_run.c) follows of a run: `steps` is
 * called from the thread running a sample after every 64 of its steps (and
 * with the rest when it ends); `sample_done` is called from that thread
 * when a sample ends (done or stopped), with keep_frames with its whole
 * record (valid during the call), else NULL. Both may be NULL. */
typedef struct cc_run_hooks {
    void (*steps)(void *user, long steps);
    void (*sample_done)(void *user, long sample, const cc_sample_buffer *frames);
    int keep_frames;
    void *user;
} cc_run_hooks;

/* Returned when SIGINT or SIGTERM stopped the run (interrupt.h). */
#define CC_RUN_INTERRUPTED 1
/* Returned by cc_sample_steps at a pause point (pause_every). */
#define CC_RUN_PAUSED 2

struct cc_sim;

/* Record the sample's first frame (the state after cc_sim_create) into h5
 * (its sample open) and/or buf (both may be NULL). 0 or -1. */
int cc_sample_first_frame(struct cc_sim *sim, cc_h5 *h5, cc_sample_buffer *buf, cc_error *err);
/* Run steps from sim->step on, recording into h5 and/or buf, counting steps
 * into prog and hooks (each may be NULL), until the last step (0), a signal
 * (CC_RUN_INTERRUPTED), a step that is a multiple of pause_every > 0 before
 * the last (CC_RUN_PAUSED), or a failure (-1 with a message naming the
 * sample). */
int cc_sample_steps(struct cc_sim *sim, cc_h5 *h5, cc_sample_buffer *buf, cc_progress *prog,
                    const cc_run_hooks *hooks, long pause_every, cc_error *err);
/* After a signal stopped a sample between two recorded frames: record the
 * state it stopped in, so that its last frame is the step it completed (its
 * `steps`). Nothing when that step was recorded already. 0 or -1. */
int cc_sample_stop_frame(struct cc_sim *sim, cc_h5 *h5, cc_sample_buffer *buf, cc_error *err);

/* Simulate one sample from (seed, sample), recording its frames and events
 * into the sample open in h5 (between cc_h5_begin_sample and
 * cc_h5_end_sample), or else into buf, or nowhere when both are NULL; hooks
 * (may be NULL) follow it. Steps done are added to prog (may be NULL).
 * Returns 0 with the summary, CC_RUN_INTERRUPTED with the summary of the
 * steps done when a signal stopped it at a step boundary, or -1 with a
 * message naming the sample. */
int cc_sample_run(const cc_model *model, unsigned long long seed, long sample, int check_invariants,
                  const cc_run_hooks *hooks, cc_h5 *h5, cc_sample_buffer *buf, cc_progress *prog,
                  cc_sample_summary *summary, cc_error *err);

#endif
