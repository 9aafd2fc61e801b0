/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The checkpointed driver (core/run/checkpoint.h).
 *
 * A run records each sample into the HDF5 file and into a sample buffer;
 * at every checkpoint it writes the finished samples' buffers and
 * summaries, the current sample's buffer and its full state
 * (checkpoint_file.h). Resuming replays the buffers into a new HDF5 file
 * (the same writer calls in the same order as the first run made) and
 * continues the current sample from its restored state, so the output is
 * the one an uninterrupted run writes. */
#include "checkpoint.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "checkpoint_internal.h"
#include "interrupt.h"
#include "output_h5.h"
#include "run_outputs.h"
#include "sample_buffer.h"
#include "sample_run.h"
#include "sim.h"
#include "wall_clock.h"

/* What a running checkpointed run knows: its identity and options, and the
 * finished samples. */
typedef struct run_ctx {
    const cc_model *m;
    cc_run_options o;
    cc_checkpoint_options co;
    char *folder;       /* working folder of the run (for messages) */
    double wall_before; /* wall seconds of earlier processes of this run */
    double started;
    cc_plugin_identity plugins[CC_KIND_COUNT];
    cc_sample_summary *sums; /* o.samples entries, n_done filled */
    cc_sample_buffer *bufs;  /* the finished samples' records */
    long n_done;
} run_ctx;

/* Write the checkpoint: the finished samples and, when sim is not NULL, the
 * current one with its record so far. */
static int write_checkpoint(const run_ctx *x, const cc_sim *sim, const cc_sample_buffer *cur,
                            cc_error *err)
{
    cc_checkpoint_contents c = {.model = x->m,
                                .folder = x->folder,
                                .sets = x->co.sets,
                                .n_sets = x->co.n_sets,
                                .seed = x->o.seed,
                                .samples = x->o.samples,
                                .check_invariants = x->o.check_invariants,
                                .output_path = x->o.output_path,
                                .summary_path = x->o.summary_path,
                                .every = x->co.every,
                                .wall = x->wall_before + (cc_wall_seconds() - x->started),
                                .plugins = x->plugins,
                                .n_done = x->n_done,
                                .sums = x->sums,
                                .bufs = x->bufs,
                                .sim = sim,
                                .cur = cur};
    return cc_checkpoint_write(x->co.path, &c, err);
}

/* ---- running -------------------------------------------------------------- */

/* Run samples from x->n_done on (the first from `sim` and its record `cur`
 * when given), writing into h5. Returns 0, CC_RUN_INTERRUPTED or -1. */
static int run_samples(run_ctx *x, cc_h5 *h5, cc_sim *sim, cc_sample_buffer *cur, size_t *written,
                       cc_error *err)
{
    cc_sample_buffer fresh = {0};
    int recording = h5 != NULL;
    int rc = 0;
    *written = (size_t)x->n_done;
    for (long s = x->n_done; s < x->o.samples; s++) {
        if (!sim) {
            if (cc_interrupt_signal) {
                rc = write_checkpoint(x, NULL, NULL, err) != 0 ? -1 : CC_RUN_INTERRUPTED;
                break;
            }
            if (!(sim = cc_sim_create(x->m, x->o.seed, s, x->o.check_invariants, err))) {
                rc = -1;
                break;
            }
            cur = &fresh;
            if ((h5 && cc_h5_begin_sample(h5, s, err) != 0) ||
                cc_sample_first_frame(sim, h5, recording ? cur : NULL, err) != 0) {
                rc = -1;
                break;
            }
        } else if (h5 && (cc_h5_begin_sample(h5, s, err) != 0 || cc_sbuf_replay(cur, h5, err))) {
            rc = -1;
            break;
        }
        for (;;) {
            rc = cc_sample_steps(sim, h5, recording ? cur : NULL, NULL, x->o.hooks, x->co.every,
                                 err);
            if (rc == CC_RUN_PAUSED || rc == CC_RUN_INTERRUPTED) {
                if (write_checkpoint(x, sim, cur, err) != 0) rc = -1;
            }
            /* the incomplete output ends on the step the sample completed;
             * the checkpoint's record does not (resume goes on from it) */
            if (rc == CC_RUN_INTERRUPTED && h5 && cc_sample_stop_frame(sim, h5, NULL, err) != 0)
                rc = -1;
            if (rc != CC_RUN_PAUSED) break;
        }
        if (rc < 0) break;
        cc_sample_summary summary;
        cc_sim_summary(sim, &summary);
        if (h5 && cc_h5_end_sample(h5, &summary, err) != 0) {
            rc = -1;
            break;
        }
        x->sums[s] = summary;
        *written = (size_t)s + 1;
        cc_sim_free(sim);
        sim = NULL;
        if (rc == CC_RUN_INTERRUPTED) {
            cc_sbuf_free(cur);
            break;
        }
        x->bufs[s] = *cur; /* kept for the later checkpoints */
        memset(cur, 0, sizeof *cur);
        x->n_done = s + 1;
    }
    cc_sim_free(sim);
    cc_sbuf_free(&fresh);
    return rc;
}

static char *current_folder(void)
{
    size_t n = 256;
    for (;;) {
        char *buf = malloc(n);
        if (!buf) return NULL;
        if (getcwd(buf, n)) return buf;
        free(buf);
        if (errno != ERANGE) return NULL;
        n *= 2;
    }
}

/* Finish: the outputs, the checkpoint removed when the run completed, and
 * the result. */
static int finish(run_ctx *x, cc_h5 *h5, int rc, size_t written, cc_run_result *result,
                  cc_error *err)
{
    if (rc < 0) {
        cc_run_abandon(h5, err);
        return -1;
    }
    double wall = x->wall_before + (cc_wall_seconds() - x->started);
    int sig = rc == CC_RUN_INTERRUPTED ? (int)cc_interrupt_signal : 0;
    if (cc_run_finish(x->m, &x->o, h5, x->sums, written, sig, wall, err) != 0) return -1;
    if (!sig) unlink(x->co.path);
    cc_sample_summary *copy = malloc((written ? written : 1) * sizeof *copy);
    if (!copy) return cc_error_set(err, "out of memory");
    memcpy(copy, x->sums, written * sizeof *copy);
    long steps = 0;
    for (size_t s = 0; s < written; s++)
        steps += copy[s].steps;
    *result = (cc_run_result){.samples = copy,
                              .n_samples = (long)written,
                              .wall_seconds = wall,
                              .steps_per_second = wall > 0 ? (double)steps / wall : 0,
                              .signal = sig};
    return sig ? CC_RUN_INTERRUPTED : 0;
}

static void ctx_free(run_ctx *x)
{
    if (x->bufs)
        for (long s = 0; s < x->o.samples; s++)
            cc_sbuf_free(&x->bufs[s]);
    free(x->bufs);
    free(x->sums);
    free(x->folder);
    cc_plugin_identities_free(x->plugins);
}

/* The per-sample arrays of a run of o.samples samples. */
static int ctx_alloc(run_ctx *x, cc_error *err)
{
    x->sums = calloc((size_t)x->o.samples, sizeof *x->sums);
    x->bufs = calloc((size_t)x->o.samples, sizeof *x->bufs);
    if (!x->folder || !x->sums || !x->bufs)
        return cc_error_set(err, "out of memory for %ld samples", x->o.samples);
    return 0;
}

int cc_checkpoint_run(const cc_model *m, const cc_run_options *o, const cc_checkpoint_options *co,
                      cc_run_result *result, cc_error *err)
{
    *result = (cc_run_result){0};
    run_ctx x = {.m = m, .o = *o, .co = *co, .started = cc_wall_seconds()};
    x.folder = current_folder();
    if (ctx_alloc(&x, err) != 0 || cc_plugin_identify(m, x.plugins, err) != 0) {
        ctx_free(&x);
        return -1;
    }
    cc_h5 *h5 = NULL;
    if (o->output_path && !(h5 = cc_h5_create(o->output_path, m, o->seed, err))) {
        ctx_free(&x);
        return -1;
    }
    size_t written = 0;
    cc_interrupt_install();
    int rc = run_samples(&x, h5, NULL, NULL, &written, err);
    cc_interrupt_restore();
    rc = finish(&x, h5, rc, written, result, err);
    ctx_free(&x);
    return rc;
}

/* The run of c continued to `paths`: its options, and the finished samples
 * and plugin identities moved out of c. */
static int resume_ctx(run_ctx *x, cc_checkpoint *c, const cc_resume_paths *paths, cc_error *err)
{
    x->o = (cc_run_options){.output_path = paths->output,
                            .summary_path = paths->summary,
                            .seed = c->seed,
                            .samples = c->samples,
                            .check_invariants = c->check_invariants,
                            .threads = 1};
    x->co = (cc_checkpoint_options){.every = c->every,
                                    .path = paths->checkpoint,
                                    .sets = (const char *const *)c->sets,
                                    .n_sets = c->n_sets};
    x->folder = strdup(c->folder);
    if (ctx_alloc(x, err) != 0) return -1;
    for (long s = 0; s < c->n_done; s++) {
        x->sums[s] = c->sums[s];
        x->bufs[s] = c->bufs[s];
        memset(&c->bufs[s], 0, sizeof c->bufs[s]);
    }
    x->n_done = c->n_done;
    memcpy(x->plugins, c->plugins, sizeof x->plugins);
    memset(c->plugins, 0, sizeof c->plugins);
    return 0;
}

/* Write the finished samples of x into h5 again. */
static int replay_finished(const run_ctx *x, cc_h5 *h5, cc_error *err)
{
    for (long s = 0; h5 && s < x->n_done; s++)
        if (cc_h5_begin_sample(h5, s, err) != 0 || cc_sbuf_replay(&x->bufs[s], h5, err) != 0 ||
            cc_h5_end_sample(h5, &x->sums[s], err) != 0)
            return -1;
    return 0;
}

int cc_checkpoint_resume(const cc_model *m, cc_checkpoint *c, const cc_resume_paths *paths,
                         cc_run_result *result, cc_error *err)
{
    *result = (cc_run_result){0};
    if (!c->checked && cc_checkpoint_check(c, m, err) != 0) return -1;
    if (paths->output && !c->output_path)
        return cc_error_set(err,
                            "checkpoint '%s': the run wrote no output, so it holds no frames for "
                            "'%s'",
                            c->path, paths->output);
    run_ctx x = {.m = m, .started = cc_wall_seconds(), .wall_before = c->wall};
    if (resume_ctx(&x, c, paths, err) != 0) {
        ctx_free(&x);
        return -1;
    }
    cc_h5 *h5 = NULL;
    int rc = 0;
    if (x.o.output_path && !(h5 = cc_h5_create(x.o.output_path, m, x.o.seed, err))) rc = -1;
    if (rc == 0) rc = replay_finished(&x, h5, err);
    cc_sim *sim = NULL;
    if (rc == 0 && c->has_current &&
        !(sim = cc_ckpt_restore_sim(m, c->seed, c->current, c->check_invariants, &c->sim, err)))
        rc = -1;
    size_t written = (size_t)x.n_done;
    if (rc == 0) {
        cc_interrupt_install();
        rc = run_samples(&x, h5, sim, c->has_current ? &c->cur : NULL, &written, err);
        cc_interrupt_restore();
    }
    if (rc < 0 && !h5) {
        ctx_free(&x);
        return -1;
    }
    rc = finish(&x, h5, rc, written, result, err);
    ctx_free(&x);
    return rc;
}
