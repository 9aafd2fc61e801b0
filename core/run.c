/* The run: every sample in turn, each with its own stream from (seed,
 * sample), frames recorded every `record_every` steps (and the initial
 * state), events as they happen, then the HDF5 file committed and the JSON
 * summary written. */
#include "run.h"

#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

#include "output_h5.h"
#include "sim.h"
#include "summary_json.h"

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void draw_progress(long done_steps, long total_steps, double started)
{
    double elapsed = now_seconds() - started;
    double frac = total_steps ? (double)done_steps / (double)total_steps : 1.0;
    double eta = frac > 0 ? elapsed * (1.0 - frac) / frac : 0.0;
    int width = 30, filled = (int)(frac * width);
    char bar[31];
    for (int i = 0; i < width; i++)
        bar[i] = i < filled ? '#' : '.';
    bar[width] = '\0';
    fprintf(stderr, "\r[%s] %5.1f%%  eta %6.1fs ", bar, 100.0 * frac, eta);
    fflush(stderr);
}

static int run_sample(const cc_model *m, const cc_run_options *o, long sample, cc_h5 *h5,
                      cc_sample_summary *summary, long *done_steps, long total_steps,
                      double started, cc_error *err)
{
    cc_sim *sim = cc_sim_create(m, o->seed, sample, o->check_invariants, err);
    if (!sim)
        return -1;
    int status = 0;
    cc_frame frame;
    int record_cells = h5 && (m->observables & (CC_OBS_CELLS | CC_OBS_SPRINGS));
    int record_events = h5 && (m->observables & CC_OBS_EVENTS);
    if (h5) {
        status = cc_h5_begin_sample(h5, sample, err);
        if (status == 0 && record_cells) {
            cc_sim_frame(sim, &frame);
            status = cc_h5_frame(h5, &frame, err);
        }
    }
    long progress_every = total_steps / 200 + 1;
    for (long step = 0; status == 0 && step < m->steps; step++) {
        status = cc_sim_step(sim, err);
        if (status != 0)
            break;
        for (size_t e = 0; record_events && status == 0 && e < sim->n_events; e++)
            status = cc_h5_event(h5, &sim->events[e], err);
        if (status == 0 && record_cells && sim->step % m->record_every == 0) {
            cc_sim_frame(sim, &frame);
            status = cc_h5_frame(h5, &frame, err);
        }
        ++*done_steps;
        if (o->progress && *done_steps % progress_every == 0)
            draw_progress(*done_steps, total_steps, started);
    }
    if (status == 0) {
        cc_sim_summary(sim, summary);
        if (h5)
            status = cc_h5_end_sample(h5, summary, err);
    } else {
        /* say which sample failed */
        cc_error inner = *err;
        cc_error_set(err, "sample %ld: %s", sample, inner.message);
    }
    cc_sim_free(sim);
    return status;
}

int cc_run(const cc_model *m, const cc_run_options *o, cc_run_result *result, cc_error *err)
{
    *result = (cc_run_result){0};
    cc_sample_summary *samples = calloc((size_t)o->samples, sizeof *samples);
    if (!samples)
        return cc_error_set(err, "out of memory for %ld sample summaries", o->samples);
    cc_h5 *h5 = NULL;
    if (o->output_path && !(h5 = cc_h5_create(o->output_path, m, o->seed, err))) {
        free(samples);
        return -1;
    }
    double started = now_seconds();
    long done = 0, total = m->steps * o->samples;
    for (long s = 0; s < o->samples; s++) {
        if (run_sample(m, o, s, h5, &samples[s], &done, total, started, err) != 0) {
            if (o->progress)
                fputc('\n', stderr);
            if (h5)
                cc_h5_abort(h5);
            free(samples);
            return -1;
        }
    }
    if (o->progress) {
        draw_progress(total, total, started);
        fputc('\n', stderr);
    }
    double wall = now_seconds() - started;
    if (h5 && cc_h5_commit(h5, err) != 0) {
        free(samples);
        return -1;
    }
    if (o->summary_path &&
        cc_summary_write(o->summary_path, m, o->seed, wall, samples, (size_t)o->samples, err) != 0) {
        free(samples);
        return -1;
    }
    result->samples = samples;
    result->n_samples = o->samples;
    result->wall_seconds = wall;
    result->steps_per_second = wall > 0 ? (double)total / wall : 0;
    return 0;
}
