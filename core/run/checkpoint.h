/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Checkpointed runs: a run that writes its whole state every N steps
 * (the file: io/checkpoint_file.h), so that `cellclutch resume` can
 * continue it after a crash, a kill or a signal and write the same output
 * an uninterrupted run writes (every dataset and attribute; the summary but
 * for wall_seconds). cc_run (run.c) chooses this driver when checkpoints
 * are asked for; `cellclutch resume` calls cc_checkpoint_resume. The
 * checkpoint is removed when the run completes.
 *
 * Samples run one after another on one thread (the sample driver's pieces,
 * sample_run.h), and the recorded frames of the run are held in memory and
 * in the checkpoint until the end (about the size of the output file).
 * Sweeps and MPI are not supported. Where resume writes is given by its
 * caller, never taken from the file. */
#ifndef CC_CHECKPOINT_H
#define CC_CHECKPOINT_H

#include <stddef.h>

#include "cellclutch/error.h"
#include "checkpoint_file.h"
#include "model.h"
#include "run_options.h"

typedef struct cc_checkpoint_options {
    long every;              /* steps between checkpoints of a sample, >= 1 */
    const char *path;        /* the checkpoint file */
    const char *const *sets; /* the --set options, to load the model again */
    size_t n_sets;
} cc_checkpoint_options;

/* Run model's samples with checkpoints (o->threads is ignored: one sample at
 * a time). Returns 0, CC_RUN_INTERRUPTED (a checkpoint of the step reached
 * was written before the incomplete output), or -1 with a message. */
int cc_checkpoint_run(const cc_model *model, const cc_run_options *o,
                      const cc_checkpoint_options *co, cc_run_result *result, cc_error *err);

/* Where resume writes, as its caller decided (never from the file). */
typedef struct cc_resume_paths {
    const char *checkpoint; /* the file read: rewritten at every checkpoint, removed at the end */
    const char *output;     /* NULL: none; else the run must have had one (c holds its frames) */
    const char *summary;    /* NULL: none */
} cc_resume_paths;

/* Continue the run of c with `model` (loaded from c's text and sets) after
 * cc_checkpoint_check (called here when it was not). Returns as
 * cc_checkpoint_run. */
int cc_checkpoint_resume(const cc_model *model, cc_checkpoint *c, const cc_resume_paths *paths,
                         cc_run_result *result, cc_error *err);

#endif
