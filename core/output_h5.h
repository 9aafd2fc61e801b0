/* The HDF5 output file (layout in README "Output"). The file is written
 * under a temporary name beside the final one and renamed only by
 * cc_h5_commit: a failed or aborted run never leaves a file that looks
 * whole. */
#ifndef CC_OUTPUT_H5_H
#define CC_OUTPUT_H5_H

#include "cellclutch/error.h"
#include "model.h"
#include "record.h"

typedef struct cc_h5 cc_h5;

/* Open a new output for `model` (its text, seed, version and parameters
 * become attributes). Fails with a message when the folder is not writable. */
cc_h5 *cc_h5_create(const char *path, const cc_model *model, unsigned long long seed,
                    cc_error *err);
int cc_h5_begin_sample(cc_h5 *h, long sample, cc_error *err);
int cc_h5_frame(cc_h5 *h, const cc_frame *frame, cc_error *err);
int cc_h5_event(cc_h5 *h, const cc_event *event, cc_error *err);
int cc_h5_end_sample(cc_h5 *h, const cc_sample_summary *summary, cc_error *err);
/* Flush, close and rename to the final path; frees h in every case. */
int cc_h5_commit(cc_h5 *h, cc_error *err);
/* Close and delete the temporary file; frees h. */
void cc_h5_abort(cc_h5 *h);

#endif
