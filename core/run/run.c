/* The run: every sample, each with its own stream from (seed, sample), run
 * on as many threads as asked (ensemble.c writes them in sample order);
 * frames recorded every `record_every` steps (and the initial state),
 * events as they happen, then the HDF5 file committed and the JSON summary
 * written. */
#include "run.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "checkpoint.h"
#include "interrupt.h"
#include "output_h5.h"
#include "paths.h"
#include "sim.h"
#include "summary_json.h"
#include "temp_file.h"
#include "wall_clock.h"

/* The hooks of the run under way (cc_run sets them for its duration). */
static const cc_run_hooks *run_hooks;

/* Record into the open sample of h5 and/or into buf (either may be NULL). */
static int record_frame(cc_h5 *h5, cc_sample_buffer *buf, const cc_frame *f, cc_error *err)
{
    if (h5 && cc_h5_frame(h5, f, err) != 0) return -1;
    return buf ? cc_sbuf_frame(buf, f, err) : 0;
}

static int record_event(cc_h5 *h5, cc_sample_buffer *buf, const cc_event *e, cc_error *err)
{
    if (h5 && cc_h5_event(h5, e, err) != 0) return -1;
    return buf ? cc_sbuf_event(buf, e, err) : 0;
}

int cc_run_first_frame(cc_sim *sim, cc_h5 *h5, cc_sample_buffer *buf, cc_error *err)
{
    const cc_model *m = sim->model;
    if (!(h5 || buf) || !(m->observables & (CC_OBS_CELLS | CC_OBS_SPRINGS))) return 0;
    cc_frame frame;
    cc_sim_frame(sim, &frame);
    return record_frame(h5, buf, &frame, err);
}

int cc_run_stop_frame(cc_sim *sim, cc_h5 *h5, cc_sample_buffer *buf, cc_error *err)
{
    const cc_model *m = sim->model;
    if (sim->step % m->record_every == 0) return 0; /* recorded by the step loop */
    return cc_run_first_frame(sim, h5, buf, err);
}

int cc_run_steps(cc_sim *sim, cc_h5 *h5, cc_sample_buffer *buf, cc_progress *prog, long pause_every,
                 cc_error *err)
{
    const cc_model *m = sim->model;
    int status = 0;
    cc_frame frame;
    int recording = h5 || buf;
    int record_cells = recording && (m->observables & (CC_OBS_CELLS | CC_OBS_SPRINGS));
    int record_events = recording && (m->observables & CC_OBS_EVENTS);
    long unreported = 0;
    while (status == 0 && sim->step < m->steps) {
        if (cc_interrupt_signal) { /* a step boundary: stop here */
            status = CC_RUN_INTERRUPTED;
            break;
        }
        status = cc_sim_step(sim, err);
        if (status != 0) break;
        for (size_t e = 0; record_events && status == 0 && e < sim->n_events; e++)
            status = record_event(h5, buf, &sim->events[e], err);
        if (status == 0 && record_cells && sim->step % m->record_every == 0) {
            cc_sim_frame(sim, &frame);
            status = record_frame(h5, buf, &frame, err);
        }
        if (++unreported == 64) {
            cc_progress_steps(prog, unreported);
            if (run_hooks && run_hooks->steps) run_hooks->steps(run_hooks->user, unreported);
            unreported = 0;
        }
        if (status == 0 && pause_every > 0 && sim->step % pause_every == 0 &&
            sim->step < m->steps) {
            status = CC_RUN_PAUSED;
            break;
        }
    }
    cc_progress_steps(prog, unreported);
    if (run_hooks && run_hooks->steps && unreported) run_hooks->steps(run_hooks->user, unreported);
    if (status < 0) {
        /* say which sample failed */
        cc_error inner = *err;
        cc_error_set(err, "sample %ld: %s", sim->sample, inner.message);
    }
    return status;
}

int cc_run_sample(const cc_model *m, unsigned long long seed, long sample, int check_invariants,
                  cc_h5 *h5, cc_sample_buffer *buf, cc_progress *prog, cc_sample_summary *summary,
                  cc_error *err)
{
    cc_sim *sim = cc_sim_create(m, seed, sample, check_invariants, err);
    if (!sim) return -1;
    /* A caller keeping the frames gets the sample's record: the buffer the
     * ensemble gave, or else one of its own. */
    int keep = run_hooks && run_hooks->keep_frames && run_hooks->sample_done;
    cc_sample_buffer kept = {0};
    if (keep && !buf) buf = &kept;
    int status = cc_run_first_frame(sim, h5, buf, err);
    if (status != 0) {
        cc_error inner = *err;
        cc_error_set(err, "sample %ld: %s", sample, inner.message);
    } else {
        status = cc_run_steps(sim, h5, buf, prog, 0, err);
    }
    if (status == CC_RUN_INTERRUPTED && cc_run_stop_frame(sim, h5, buf, err) != 0) {
        cc_error inner = *err;
        cc_error_set(err, "sample %ld: %s", sample, inner.message);
        status = -1;
    }
    if (status >= 0) cc_sim_summary(sim, summary);
    if (status >= 0 && run_hooks && run_hooks->sample_done)
        run_hooks->sample_done(run_hooks->user, sample, keep ? buf : NULL);
    cc_sbuf_free(&kept);
    cc_sim_free(sim);
    return status;
}

int cc_run_check_outputs(const cc_run_options *o, cc_error *err)
{
    if (o->output_path && cc_temp_check_writable("output", o->output_path, err) != 0) return -1;
    if (o->summary_path && cc_temp_check_writable("summary", o->summary_path, err) != 0) return -1;
    if (o->checkpoint_every > 0) {
        if (o->threads > 1 && o->samples > 1)
            return cc_error_set(err,
                                "--checkpoint-every runs one sample at a time; drop "
                                "--threads %d (or give --threads 1)",
                                o->threads);
        if (!o->checkpoint_path)
            return cc_error_set(err, "--checkpoint-every needs a checkpoint path");
        if (cc_temp_check_writable("checkpoint", o->checkpoint_path, err) != 0) return -1;
    }
    cc_named_path paths[4 + CC_KIND_COUNT] = {
        {"output", o->output_path, 1},
        {"summary", o->summary_path, 1},
        {"checkpoint", o->checkpoint_every > 0 ? o->checkpoint_path : NULL, 1},
        {"model file", o->model_path, 0},
    };
    for (int k = 0; k < CC_KIND_COUNT; k++)
        paths[4 + k] = (cc_named_path){"plugin file", o->plugin_paths[k], 0};
    return cc_paths_distinct(paths, sizeof paths / sizeof paths[0], err);
}

static int run(const cc_model *m, const cc_run_options *o, cc_run_result *result, cc_error *err);

int cc_run(const cc_model *m, const cc_run_options *o, cc_run_result *result, cc_error *err)
{
    *result = (cc_run_result){0};
    run_hooks = o->hooks;
    int rc = run(m, o, result, err);
    run_hooks = NULL;
    return rc;
}

static int run(const cc_model *m, const cc_run_options *o, cc_run_result *result, cc_error *err)
{
    if (o->checkpoint_every > 0) {
        cc_checkpoint_options co = {.every = o->checkpoint_every,
                                    .path = o->checkpoint_path,
                                    .sets = o->sets,
                                    .n_sets = o->n_sets};
        return cc_checkpoint_run(m, o, &co, result, err);
    }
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
    int rc = cc_ensemble_run(&ens, samples, err);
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

void cc_run_abandon(cc_h5 *h5, cc_error *err)
{
    if (!h5) return;
    if (cc_h5_failed(h5)) {
        cc_error inner = *err;
        cc_error_set(err, "writing '%s' failed, no output was left: %s", cc_h5_path(h5),
                     inner.message);
    }
    cc_h5_abort(h5);
}

int cc_run_finish(const cc_model *m, const cc_run_options *o, cc_h5 *h5,
                  const cc_sample_summary *samples, size_t n, int signal, double wall,
                  cc_error *err)
{
    if (h5) {
        int rc;
        if (signal)
            rc = cc_h5_commit_interrupted(h5, signal, samples, n, err);
        else
            rc = cc_h5_commit(h5, err);
        if (rc != 0) return -1;
    }
    if (o->summary_path &&
        cc_summary_write_run(o->summary_path, m, o->seed, wall, samples, n, signal, err) != 0)
        return -1;
    return 0;
}
