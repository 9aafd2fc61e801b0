/* Running a model's samples and writing their outputs. */
#ifndef CC_RUN_H
#define CC_RUN_H

#include "cellclutch/error.h"
#include "ensemble.h"
#include "model.h"
#include "output_h5.h"
#include "record.h"
#include "sample_buffer.h"

typedef struct cc_run_options {
    const char *output_path;  /* HDF5 file, NULL for none */
    const char *summary_path; /* JSON file, NULL for none */
    unsigned long long seed;
    long samples;
    int check_invariants;
    int progress; /* draw a progress line on stderr */
    int threads;  /* samples run in parallel on this many threads; <= 0: every core */
} cc_run_options;

typedef struct cc_run_result {
    cc_sample_summary *samples; /* n_samples entries, caller frees */
    long n_samples;
    double wall_seconds;
    double steps_per_second; /* steps of one sample per wall second, all samples */
} cc_run_result;

/* Simulate one sample from (seed, sample), recording its frames and events
 * into the sample open in h5 (between cc_h5_begin_sample and
 * cc_h5_end_sample), or else into buf, or nowhere when both are NULL.
 * Steps done are added to prog (may be NULL). Returns 0 with the summary,
 * or -1 with a message naming the sample. */
int cc_run_sample(const cc_model *model, unsigned long long seed, long sample,
                  int check_invariants, cc_h5 *h5, cc_sample_buffer *buf, cc_progress *prog,
                  cc_sample_summary *summary, cc_error *err);

/* Check, before anything runs, that the output and summary paths of o can
 * be written (temp_file.h); -1 with a message naming the path at fault. */
int cc_run_check_outputs(const cc_run_options *o, cc_error *err);

/* Run every sample (in parallel, see ensemble.h); returns 0, or -1 with a
 * message (and no output file). */
int cc_run(const cc_model *model, const cc_run_options *options, cc_run_result *result,
           cc_error *err);

#endif
