/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Running a model's samples and writing their outputs: the run room's
 * front. cc_run chooses once between the plain driver (run_plain.h) and
 * the checkpointed one (checkpoint.h); below both sit the ensemble
 * (ensemble.h), the sample driver (sample_run.h) and the outputs'
 * lifecycle (run_outputs.h), whose declarations come with this header. */
#ifndef CC_RUN_H
#define CC_RUN_H

#include "cellclutch/error.h"
#include "ensemble.h"
#include "model.h"
#include "output_h5.h"
#include "record.h"
#include "run_options.h"
#include "run_outputs.h"
#include "run_plain.h"
#include "sample_buffer.h"
#include "sample_run.h"

/* Run every sample (in parallel, see ensemble.h), with checkpoints when
 * options->checkpoint_every > 0 (one sample at a time, checkpoint.h);
 * returns 0, or -1 with a message (and no output file). On SIGINT or
 * SIGTERM every running sample stops at its next step boundary, no new one
 * starts, and the samples written so far go to the output marked
 * incomplete (cc_h5_commit_interrupted) and to the summary with
 * "interrupted": true; returns CC_RUN_INTERRUPTED with result->n_samples
 * those samples and result->signal set. */
int cc_run(const cc_model *model, const cc_run_options *options, cc_run_result *result,
           cc_error *err);

#endif
