/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One sample (core/run/sample_run.h): frames recorded every `record_every`
 * steps (and the initial state), events as they happen. */
#include "sample_run.h"

#include "interrupt.h"
#include "sim.h"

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

int cc_sample_first_frame(cc_sim *sim, cc_h5 *h5, cc_sample_buffer *buf, cc_error *err)
{
    const cc_model *m = sim->model;
    if (!(h5 || buf) || !(m->observables & (CC_OBS_CELLS | CC_OBS_SPRINGS))) return 0;
    cc_frame frame;
    if (cc_sim_frame(sim, &frame) != 0) return cc_error_set(err, "out of memory for a frame");
    return record_frame(h5, buf, &frame, err);
}

int cc_sample_stop_frame(cc_sim *sim, cc_h5 *h5, cc_sample_buffer *buf, cc_error *err)
{
    const cc_model *m = sim->model;
    if (sim->step % m->record_every == 0) return 0; /* recorded by the step loop */
    return cc_sample_first_frame(sim, h5, buf, err);
}

int cc_sample_steps(cc_sim *sim, cc_h5 *h5, cc_sample_buffer *buf, cc_progress *prog,
                    const cc_run_hooks *hooks, long pause_every, cc_error *err)
{
    const cc_model *m = sim->model;
    int status = 0;
    cc_frame frame;
    int recording = h5 || buf;
    int record_cells = recording && (m->observables & (CC_OBS_CELLS | CC_OBS_SPRINGS));
    int record_events = recording && (m->observables & CC_OBS_EVENTS);
    void (*on_steps)(void *, long) = hooks ? hooks->steps : NULL;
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
            status = cc_sim_frame(sim, &frame) == 0
                         ? record_frame(h5, buf, &frame, err)
                         : cc_error_set(err, "out of memory for a frame");
        }
        if (++unreported == 64) {
            cc_progress_steps(prog, unreported);
            if (on_steps) on_steps(hooks->user, unreported);
            unreported = 0;
        }
        if (status == 0 && pause_every > 0 && sim->step % pause_every == 0 &&
            sim->step < m->steps) {
            status = CC_RUN_PAUSED;
            break;
        }
    }
    cc_progress_steps(prog, unreported);
    if (on_steps && unreported) on_steps(hooks->user, unreported);
    if (status < 0) {
        /* say which sample failed */
        cc_error inner = *err;
        cc_error_set(err, "sample %ld: %s", sim->sample, inner.message);
    }
    return status;
}

int cc_sample_run(const cc_model *m, unsigned long long seed, long sample, int check_invariants,
                  const cc_run_hooks *hooks, cc_h5 *h5, cc_sample_buffer *buf, cc_progress *prog,
                  cc_sample_summary *summary, cc_error *err)
{
    cc_sim *sim = cc_sim_create(m, seed, sample, check_invariants, err);
    if (!sim) return -1;
    /* A caller keeping the frames gets the sample's record: the buffer the
     * ensemble gave, or else one of its own. */
    int keep = hooks && hooks->keep_frames && hooks->sample_done;
    cc_sample_buffer kept = {0};
    if (keep && !buf) buf = &kept;
    int status = cc_sample_first_frame(sim, h5, buf, err);
    if (status != 0) {
        cc_error inner = *err;
        cc_error_set(err, "sample %ld: %s", sample, inner.message);
    } else {
        status = cc_sample_steps(sim, h5, buf, prog, hooks, 0, err);
    }
    if (status == CC_RUN_INTERRUPTED && cc_sample_stop_frame(sim, h5, buf, err) != 0) {
        cc_error inner = *err;
        cc_error_set(err, "sample %ld: %s", sample, inner.message);
        status = -1;
    }
    if (status >= 0) cc_sim_summary(sim, summary);
    if (status >= 0 && hooks && hooks->sample_done)
        hooks->sample_done(hooks->user, sample, keep ? buf : NULL);
    cc_sbuf_free(&kept);
    cc_sim_free(sim);
    return status;
}
