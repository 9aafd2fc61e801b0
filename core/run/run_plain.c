/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The plain run (core/run/run_plain.h): the samples in parallel (ensemble.c
 * writes them in sample order), then the HDF5 file committed and the JSON
 * summary written. */
#include "run_plain.h"

#include <stdlib.h>

#include "interrupt.h"
#include "output_h5.h"
#include "run_outputs.h"
#include "sample_run.h"
#include "wall_clock.h"

/* How every sample of a plain run or sweep is run. */
typedef struct sample_job_options {
    int check_invariants;
    const cc_run_hooks *hooks; /* NULL: none */
} sample_job_options;

/* One job: the whole sample (user: its sample_job_options). */
static int sample_job(void *user, const cc_job *job, cc_h5 *h5, cc_sample_buffer *buf,
                      cc_progress *prog, cc_sample_summary *summary, cc_error *err)
{
    const sample_job_options *so = user;
    return cc_sample_run(job->model, job->seed, job->sample, so->check_invariants, so->hooks, h5,
                         buf, prog, summary, err);
}

int cc_ensemble_run(const cc_ensemble *e, cc_sample_summary *summaries, cc_error *err)
{
    sample_job_options so = {.check_invariants = e->check_invariants};
    return cc_ensemble_run_jobs(e, sample_job, &so, summaries, err);
}

int cc_run_plain(const cc_model *m, const cc_run_options *o, cc_run_result *result, cc_error *err)
{
    *result = (cc_run_result){0};
    cc_sample_summary *samples = calloc((size_t)o->samples, sizeof *samples);
    if (!samples) return cc_error_set(err, "out of memory for %ld sample summaries", o->samples);
    cc_h5 *h5 = NULL;
    if (o->output_path && !(h5 = cc_h5_create(o->output_path, m, o->seed, err))) {
        free(samples);
        return -1;
    }
    cc_job *jobs = calloc((size_t)o->samples, sizeof *jobs);
    if (!jobs) {
        if (h5) cc_h5_abort(h5);
        free(samples);
        return cc_error_set(err, "out of memory for %ld samples", o->samples);
    }
    for (long s = 0; s < o->samples; s++)
        jobs[s] = (cc_job){.model = m, .seed = o->seed, .point = 0, .sample = s};
    cc_ensemble ens = {.jobs = jobs,
                       .n_jobs = (size_t)o->samples,
                       .threads = o->threads,
                       .check_invariants = o->check_invariants,
                       .progress = o->progress,
                       .h5 = h5};
    double started = cc_wall_seconds();
    long total = m->steps * o->samples;
    size_t written = 0;
    ens.n_written = &written;
    cc_interrupt_install();
    sample_job_options so = {.check_invariants = o->check_invariants, .hooks = o->hooks};
    int rc = cc_ensemble_run_jobs(&ens, sample_job, &so, samples, err);
    cc_interrupt_restore();
    free(jobs);
    if (rc < 0) {
        cc_run_abandon(h5, err);
        free(samples);
        return -1;
    }
    double wall = cc_wall_seconds() - started;
    int sig = rc == CC_RUN_INTERRUPTED ? (int)cc_interrupt_signal : 0;
    if (cc_run_finish(m, o, h5, samples, written, sig, wall, err) != 0) {
        free(samples);
        return -1;
    }
    long steps_done = 0;
    for (size_t s = 0; s < written; s++)
        steps_done += samples[s].steps;
    result->samples = samples;
    result->n_samples = (long)written;
    result->wall_seconds = wall;
    result->steps_per_second = wall > 0 ? (double)(sig ? steps_done : total) / wall : 0;
    result->signal = sig;
    return sig ? CC_RUN_INTERRUPTED : 0;
}
