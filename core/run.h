/* Running a model's samples and writing their outputs. */
#ifndef CC_RUN_H
#define CC_RUN_H

#include "cellclutch/error.h"
#include "model.h"
#include "record.h"

typedef struct cc_run_options {
    const char *output_path;  /* HDF5 file, NULL for none */
    const char *summary_path; /* JSON file, NULL for none */
    unsigned long long seed;
    long samples;
    int check_invariants;
    int progress; /* draw a progress line on stderr */
} cc_run_options;

typedef struct cc_run_result {
    cc_sample_summary *samples; /* n_samples entries, caller frees */
    long n_samples;
    double wall_seconds;
    double steps_per_second; /* steps of one sample per wall second, all samples */
} cc_run_result;

/* Run every sample; returns 0, or -1 with a message (and no output file). */
int cc_run(const cc_model *model, const cc_run_options *options, cc_run_result *result,
           cc_error *err);

#endif
