/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The HDF5 output file (layout in README "Output"). The file is written
 * under a temporary name beside the final one and renamed only by
 * cc_h5_commit: a failed or aborted run never leaves a file that looks
 * whole. */
#ifndef CC_OUTPUT_H5_H
#define CC_OUTPUT_H5_H

#include <stddef.h>
#include <stdint.h>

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
/* A sweep file: the base model's text and identity at the root, one group
 * /points/NNNNNN per point (cc_h5_add_point) holding that point's run
 * attributes, parameters, swept values and samples. */
cc_h5 *cc_h5_create_sweep(const char *path, const cc_model *base, cc_error *err);
/* Add point `point` (in increasing order) for `model`; `keys`/`values` are
 * the swept keys and their values as YAML text (numbers become numeric
 * attributes). `samples` is the number of samples the point has in all. */
int cc_h5_add_point(cc_h5 *h, long point, const cc_model *model, unsigned long long seed,
                    long samples, const char *const *keys, const char *const *values, size_t n,
                    cc_error *err);
/* begin_sample for a sample of a point added before. */
int cc_h5_begin_point_sample(cc_h5 *h, long point, long sample, cc_error *err);
/* Mark the file as shard `index` of `count` (root attributes). */
int cc_h5_mark_shard(cc_h5 *h, long index, long count, cc_error *err);
/* Flush, close and rename to the final path; frees h in every case. */
int cc_h5_commit(cc_h5 *h, cc_error *err);
/* 1 when a write to h failed (h is then only fit to be aborted), and the
 * final path it was opened for, for messages. */
int cc_h5_failed(const cc_h5 *h);
const char *cc_h5_path(const cc_h5 *h);

/* cc_h5_commit for a run stopped by `signal` (SIGINT, SIGTERM): the
 * samples written so far (the last ones possibly cut short; `samples` holds
 * their n summaries), with root attributes complete = 0, interrupted = 1,
 * signal and stopped_at_step (each summary's steps); renamed to the final
 * path so that the user finds it. Frees h in every case. */
int cc_h5_commit_interrupted(cc_h5 *h, int signal, const cc_sample_summary *samples, size_t n,
                             cc_error *err);
/* Close and delete the temporary file; frees h. */
void cc_h5_abort(cc_h5 *h);

#endif
