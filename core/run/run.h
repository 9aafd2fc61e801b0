/* Running a model's samples and writing their outputs. */
#ifndef CC_RUN_H
#define CC_RUN_H

#include "cellclutch/error.h"
#include "ensemble.h"
#include "model.h"
#include "output_h5.h"
#include "record.h"
#include "sample_buffer.h"

/* What an embedding caller (embed.c) follows of a run: `steps` is called
 * from the thread running a sample after every 64 of its steps (and with
 * the rest when it ends); `sample_done` is called from that thread when a
 * sample ends (done or stopped), with keep_frames with its whole record
 * (valid during the call), else NULL. Both may be NULL. */
typedef struct cc_run_hooks {
    void (*steps)(void *user, long steps);
    void (*sample_done)(void *user, long sample, const cc_sample_buffer *frames);
    int keep_frames;
    void *user;
} cc_run_hooks;

typedef struct cc_run_options {
    const char *output_path;  /* HDF5 file, NULL for none */
    const char *summary_path; /* JSON file, NULL for none */
    unsigned long long seed;
    long samples;
    int check_invariants;
    int progress;          /* draw a progress line on stderr */
    int threads;           /* samples run in parallel on this many threads; <= 0: every core */
    long checkpoint_every; /* > 0: checkpoint every this many steps (checkpoint.h) */
    const char *checkpoint_path; /* the checkpoint file, with checkpoint_every */
    const char *const *sets;     /* the --set options (stored in the checkpoint) */
    size_t n_sets;
    /* the files the run reads, which no output may replace: the model file
     * (NULL: none) and the plugin files loaded (NULL: built in) */
    const char *model_path;
    const char *plugin_paths[CC_KIND_COUNT];
    const cc_run_hooks *hooks; /* NULL: none; one run with hooks at a time per process */
} cc_run_options;

typedef struct cc_run_result {
    cc_sample_summary *samples; /* n_samples entries, caller frees */
    long n_samples;
    double wall_seconds;
    double steps_per_second; /* steps of one sample per wall second, all samples */
    int signal;              /* the signal that stopped the run, 0 when none */
} cc_run_result;

/* Returned when SIGINT or SIGTERM stopped the run (interrupt.h). */
#define CC_RUN_INTERRUPTED 1
/* Returned by cc_run_steps at a pause point (pause_every). */
#define CC_RUN_PAUSED 2

/* Simulate one sample from (seed, sample), recording its frames and events
 * into the sample open in h5 (between cc_h5_begin_sample and
 * cc_h5_end_sample), or else into buf, or nowhere when both are NULL.
 * Steps done are added to prog (may be NULL). Returns 0 with the summary,
 * CC_RUN_INTERRUPTED with the summary of the steps done when a signal
 * stopped it at a step boundary, or -1 with a message naming the sample. */
int cc_run_sample(const cc_model *model, unsigned long long seed, long sample, int check_invariants,
                  cc_h5 *h5, cc_sample_buffer *buf, cc_progress *prog, cc_sample_summary *summary,
                  cc_error *err);

/* Check, before anything runs, that the output, summary and checkpoint
 * paths of o can be written (temp_file.h), that they are distinct files
 * from each other and from the model and plugin files (paths.h), and that
 * the options go together; -1 with a message naming the path or option at
 * fault (bad input: exit 2). */
int cc_run_check_outputs(const cc_run_options *o, cc_error *err);

/* The parts of cc_run_sample, for runs that stop and go on (checkpoint.h):
 * record the sample's first frame (the state after cc_sim_create); then run
 * steps from sim->step on, recording into h5 (its sample open) and/or buf
 * (both may be NULL), until the last step (0), a signal (CC_RUN_INTERRUPTED),
 * a step that is a multiple of pause_every > 0 before the last
 * (CC_RUN_PAUSED), or a failure (-1 with a message naming the sample). */
struct cc_sim;
int cc_run_first_frame(struct cc_sim *sim, cc_h5 *h5, cc_sample_buffer *buf, cc_error *err);
int cc_run_steps(struct cc_sim *sim, cc_h5 *h5, cc_sample_buffer *buf, cc_progress *prog,
                 long pause_every, cc_error *err);
/* After a signal stopped a sample between two recorded frames: record the
 * state it stopped in, so that its last frame is the step it completed (its
 * `steps`). Nothing when that step was recorded already. 0 or -1. */
int cc_run_stop_frame(struct cc_sim *sim, cc_h5 *h5, cc_sample_buffer *buf, cc_error *err);

/* Run every sample (in parallel, see ensemble.h); returns 0, or -1 with a
 * message (and no output file). On SIGINT or SIGTERM every running sample
 * stops at its next step boundary, no new one starts, and the samples
 * written so far go to the output marked incomplete (cc_h5_commit_interrupted)
 * and to the summary with "interrupted": true; returns CC_RUN_INTERRUPTED
 * with result->n_samples those samples and result->signal set. */
int cc_run(const cc_model *model, const cc_run_options *options, cc_run_result *result,
           cc_error *err);

/* Close a run's outputs: commit h5 (NULL: none) whole, or, when `signal`
 * stopped the run, as an interrupted file; then write the summary of the n
 * samples written. Returns 0, or -1 with a message. */
int cc_run_finish(const cc_model *model, const cc_run_options *options, cc_h5 *h5,
                  const cc_sample_summary *samples, size_t n, int signal, double wall_seconds,
                  cc_error *err);

/* Close the outputs of a run that failed: name the file in err when writing
 * it was what failed, and remove its temporary file (h5 NULL: none). */
void cc_run_abandon(cc_h5 *h5, cc_error *err);

#endif
