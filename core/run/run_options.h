/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What a run is asked to do and what it hands back: the options of cc_run
 * (run.h) and its result, shared by the plain driver (run_plain.c), the
 * checkpointed driver (checkpoint_run.c) and the output lifecycle
 * (run_outputs.c). Data only. */
#ifndef CC_RUN_OPTIONS_H
#define CC_RUN_OPTIONS_H

#include <stddef.h>

#include "model.h"
#include "plugin_kinds.h"
#include "record.h"
#include "sample_run.h"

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
    const cc_run_hooks *hooks; /* NULL: none */
} cc_run_options;

typedef struct cc_run_result {
    cc_sample_summary *samples; /* n_samples entries, caller frees */
    long n_samples;
    double wall_seconds;
    double steps_per_second; /* steps of one sample per wall second, all samples */
    int signal;              /* the signal that stopped the run, 0 when none */
} cc_run_result;

#endif
