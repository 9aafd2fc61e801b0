/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libcellclutch's runs (engine.h): the request turned into the run's
 * options, the progress callback and the frames kept followed through the
 * run's hooks (run.h). */
#include <math.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "embed.h"
#include "interrupt.h"
#include "wall_clock.h"

void cellclutch_run_request_init(cellclutch_run_request *r)
{
    if (r) *r = (cellclutch_run_request){0};
}

/* What the hooks of one run share (its threads call them). */
typedef struct follow {
    const cellclutch_run_request *rq;
    long steps_total, samples_total;
    atomic_long steps, samples;
    atomic_long last_call_ms;
    atomic_flag calling;
    atomic_int stop_asked;
    atomic_int kept_failed;
    double started;
    cc_kept_sample *kept;
} follow;

static void call_progress(follow *f)
{
    if (f->rq->progress(f->rq->progress_user, atomic_load(&f->steps), f->steps_total,
                        atomic_load(&f->samples), f->samples_total) != 0) {
        atomic_store(&f->stop_asked, 1);
        cc_interrupt_signal = SIGINT; /* the step loops stop at their next boundary */
    }
}

static void on_steps(void *user, long steps)
{
    follow *f = user;
    atomic_fetch_add(&f->steps, steps);
    if (!f->rq->progress) return;
    long now_ms = (long)((cc_wall_seconds() - f->started) * 1000.0);
    if (now_ms - atomic_load(&f->last_call_ms) < 100) return;
    if (atomic_flag_test_and_set(&f->calling)) return;
    atomic_store(&f->last_call_ms, now_ms);
    call_progress(f);
    atomic_flag_clear(&f->calling);
}

static void on_sample_done(void *user, long sample, const cc_sample_buffer *frames)
{
    follow *f = user;
    atomic_fetch_add(&f->samples, 1);
    if (f->kept && frames && sample >= 0 && sample < f->samples_total &&
        cc_kept_copy(&f->kept[sample], frames) != 0)
        atomic_store(&f->kept_failed, 1);
}

static int fail(cellclutch_messages **messages, int status, const char *text)
{
    if (messages) {
        *messages = cc_messages_from_text(NULL);
        if (*messages) {
            /* a message may span lines (the run's errors do not, as a rule) */
            cellclutch_messages *m = cc_messages_from_text(text);
            for (size_t i = 0; m && i < m->n; i++)
                cc_messages_add(*messages, m->lines[i]);
            cellclutch_messages_free(m);
        }
    }
    return status;
}

int cellclutch_run(const cellclutch_model *h, const cellclutch_run_request *rq,
                   cellclutch_result **out, cellclutch_messages **messages)
{
    if (out) *out = NULL;
    if (messages) *messages = NULL;
    if (!h || !rq || !out)
        return fail(messages, CELLCLUTCH_BAD_INPUT,
                    "cellclutch_run: the model, request or result pointer is NULL");
    if (rq->keep_frames && rq->checkpoint_every > 0)
        return fail(messages, CELLCLUTCH_BAD_INPUT,
                    "cellclutch_run: keep_frames cannot go with checkpoint_every");
    if (rq->checkpoint_every > 0 && !rq->checkpoint_path)
        return fail(messages, CELLCLUTCH_BAD_INPUT,
                    "cellclutch_run: checkpoint_every needs a checkpoint_path");
    /* The model as run: record_every may be overridden for this run only. */
    cc_model m = h->model;
    if (rq->record_every > 0) m.record_every = rq->record_every;
    cc_run_options ro = {
        .output_path = rq->output_path,
        .summary_path = rq->summary_path,
        .seed = rq->seed_given ? rq->seed : m.seed,
        .samples = rq->samples > 0 ? rq->samples : m.samples,
        .check_invariants = rq->check_invariants,
        .progress = rq->progress_line,
        .threads = rq->threads,
        .checkpoint_every = rq->checkpoint_every,
        .checkpoint_path = rq->checkpoint_path,
        .sets = (const char *const *)h->sets,
        .n_sets = h->n_sets,
        .model_path = h->path,
    };
    for (int k = 0; k < CC_KIND_COUNT; k++)
        ro.plugin_paths[k] = m.mechanism[k].path; /* the files an output may not replace */
    cc_error err = {{0}};
    if (cc_run_check_outputs(&ro, &err) != 0)
        return fail(messages, CELLCLUTCH_BAD_INPUT, err.message);

    cellclutch_result *r = calloc(1, sizeof *r);
    follow f = {.rq = rq,
                .steps_total = m.steps * ro.samples,
                .samples_total = ro.samples,
                .started = cc_wall_seconds()};
    if (r && rq->keep_frames) r->kept = f.kept = calloc((size_t)ro.samples, sizeof *f.kept);
    if (!r || (rq->keep_frames && !r->kept)) {
        free(r);
        return fail(messages, CELLCLUTCH_FAILED, "out of memory for the run's result");
    }
    r->samples_asked = ro.samples;
    atomic_init(&f.steps, 0);
    atomic_init(&f.samples, 0);
    atomic_init(&f.last_call_ms, 0);
    atomic_flag_clear(&f.calling);
    atomic_init(&f.stop_asked, 0);
    atomic_init(&f.kept_failed, 0);
    cc_run_hooks hooks = {.steps = on_steps,
                          .sample_done = on_sample_done,
                          .keep_frames = rq->keep_frames,
                          .user = &f};
    /* The command line's plain run needs no hooks: it pays nothing for them. */
    if (rq->progress || rq->keep_frames) ro.hooks = &hooks;

    pthread_mutex_lock(&cc_embed_lock);
    int rc = cc_run(&m, &ro, &r->run, &err);
    pthread_mutex_unlock(&cc_embed_lock);
    if (rc < 0) {
        cellclutch_result_free(r);
        return fail(messages, CELLCLUTCH_FAILED, err.message);
    }
    if (atomic_load(&f.kept_failed)) {
        free(r->run.samples);
        r->run.samples = NULL;
        cellclutch_result_free(r);
        return fail(messages, CELLCLUTCH_FAILED, "out of memory keeping the samples' frames");
    }
    r->seed = ro.seed;
    r->stopped = rc == CC_RUN_INTERRUPTED;
    if (atomic_load(&f.stop_asked)) r->run.signal = 0; /* the caller stopped it, not a signal */
    /* Samples past those written ran only in part and are not in the result. */
    for (long s = r->run.n_samples; r->kept && s < ro.samples; s++)
        cc_kept_free(&r->kept[s]);
    if (rq->progress && !atomic_load(&f.stop_asked)) call_progress(&f);
    if (cc_interrupt_signal && atomic_load(&f.stop_asked)) cc_interrupt_signal = 0;
    *out = r;
    if (messages) *messages = cc_messages_from_text(NULL);
    return r->stopped ? CELLCLUTCH_STOPPED : CELLCLUTCH_OK;
}
