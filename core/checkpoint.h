/* Checkpoints: a run that writes its whole state every N steps, so that
 * `cellclutch resume` can continue it after a crash, a kill or a signal and
 * write the same output an uninterrupted run writes (every dataset and
 * attribute; the summary but for wall_seconds).
 *
 * A checkpoint holds the model's text, source and --set options, the run's
 * options and working folder, the summaries and recorded frames and events
 * of the finished samples, and of the current sample its frames and events
 * so far and its full state: every cell and adhesion array of cc_state with
 * the per-cell adhesion sums, the boundary state, the random stream, the
 * step, the summary totals and the cycle-time accumulators. Plugin instances
 * are made again from the model (plugins keep no state between steps but
 * what is in cc_state and its boundary state). It is written to a temporary
 * name, flushed to disk and renamed over the last one, and ends with a
 * checksum; it is removed when the run completes.
 *
 * Samples run one after another on one thread, and the recorded frames of
 * the run are held in memory and in the checkpoint until the end (about the
 * size of the output file). Sweeps and MPI are not supported. The file is
 * for the same build on the same kind of machine (native byte order). */
#ifndef CC_CHECKPOINT_H
#define CC_CHECKPOINT_H

#include <stddef.h>

#include "cellclutch/error.h"
#include "model.h"
#include "run.h"

typedef struct cc_checkpoint_options {
    long every;              /* steps between checkpoints of a sample, >= 1 */
    const char *path;        /* the checkpoint file */
    const char *const *sets; /* the --set options, to load the model again */
    size_t n_sets;
} cc_checkpoint_options;

/* What a checkpoint file holds (read by cc_checkpoint_read). */
typedef struct cc_checkpoint cc_checkpoint;

/* Run model's samples with checkpoints (o->threads is ignored: one sample at
 * a time). Returns 0, CC_RUN_INTERRUPTED (a checkpoint of the step reached
 * was written before the incomplete output), or -1 with a message. */
int cc_checkpoint_run(const cc_model *model, const cc_run_options *o,
                      const cc_checkpoint_options *co, cc_run_result *result, cc_error *err);

/* Read a checkpoint; NULL with a message when it cannot be read, is not a
 * checkpoint, is damaged or truncated, or is from another version. */
cc_checkpoint *cc_checkpoint_read(const char *path, cc_error *err);
void cc_checkpoint_free(cc_checkpoint *c);

/* The model, the --set options and the working folder stored in c. */
const char *cc_checkpoint_source(const cc_checkpoint *c);
const char *cc_checkpoint_text(const cc_checkpoint *c);
const char *const *cc_checkpoint_sets(const cc_checkpoint *c, size_t *n);
const char *cc_checkpoint_folder(const cc_checkpoint *c);
/* The run's output and summary paths (NULL for none). */
const char *cc_checkpoint_output(const cc_checkpoint *c);
const char *cc_checkpoint_summary(const cc_checkpoint *c);
/* Where it stopped: the current sample and its step. */
long cc_checkpoint_sample(const cc_checkpoint *c);
long cc_checkpoint_step(const cc_checkpoint *c);

/* Continue the run of c with `model` (loaded from c's text and sets);
 * output, summary and checkpoint paths as the run had them. Returns as
 * cc_checkpoint_run. */
int cc_checkpoint_resume(const cc_model *model, cc_checkpoint *c, int progress,
                         cc_run_result *result, cc_error *err);

#endif
