/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The plain run: every sample as one job of the ensemble (ensemble.h),
 * each simulated whole by the sample driver (sample_run.h) and written in
 * sample order, then the outputs committed (run_outputs.h). cc_run
 * (run.c) chooses it when no checkpoints are asked for; the sweep's
 * command line runs its (point, sample) jobs with cc_ensemble_run. */
#ifndef CC_RUN_PLAIN_H
#define CC_RUN_PLAIN_H

#include "cellclutch/error.h"
#include "ensemble.h"
#include "model.h"
#include "run_options.h"

/* Run o's samples of model without checkpoints; returns as cc_run. */
int cc_run_plain(const cc_model *model, const cc_run_options *o, cc_run_result *result,
                 cc_error *err);

/* cc_ensemble_run_jobs with each job a whole sample (cc_sample_run) that
 * nothing follows but the progress line. */
int cc_ensemble_run(const cc_ensemble *e, cc_sample_summary *summaries, cc_error *err);

#endif
