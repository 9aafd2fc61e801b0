/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The outputs of a run, from before it starts to after it ends: checking
 * that they can be written, committing them (the HDF5 file, whole or marked
 * interrupted, and the JSON summary), or abandoning them after a failure.
 * Used by both drivers (run_plain.c, checkpoint_run.c), by the sweep's
 * command line and by the embedding API, which checks before it runs. */
#ifndef CC_RUN_OUTPUTS_H
#define CC_RUN_OUTPUTS_H

#include <stddef.h>

#include "cellclutch/error.h"
#include "model.h"
#include "output_h5.h"
#include "record.h"
#include "run_options.h"

/* Check, before anything runs, that the output, summary and checkpoint
 * paths of o can be written (temp_file.h), that they are distinct files
 * from each other and from the model and plugin files (paths.h), and that
 * the options go together; -1 with a message naming the path or option at
 * fault (bad input: exit 2). */
int cc_run_check_outputs(const cc_run_options *o, cc_error *err);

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
