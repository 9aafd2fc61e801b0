/* Parallel samples with ordered output (core/ensemble.h).
 *
 * Workers claim jobs in index order from a shared counter, but only while
 * the job lies inside a window of 2 x threads jobs past the last one
 * written; a finished job's buffer goes into slot job % window. The worker
 * that finds the writer free becomes the writer and commits ready slots in
 * job order until the next one is not ready; the hand-over happens inside
 * one critical section, so a ready slot is never left behind. HDF5 is only
 * ever called by the current writer, one thread at a time. */
#include "ensemble.h"

#include <limits.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "run.h"
#include "sample_buffer.h"

/* ---- progress --------------------------------------------------------------- */

struct cc_progress {
    int enabled;
    double started;
    long total_steps, n_samples, n_points;
    atomic_long steps, samples, points;
    atomic_long last_draw_ms;
    atomic_flag drawing;
};

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void draw(cc_progress *p, int final)
{
    double elapsed = now_seconds() - p->started;
    long steps = atomic_load(&p->steps);
    double frac = p->total_steps > 0 ? (double)steps / (double)p->total_steps : 1.0;
    if (final) frac = 1.0;
    if (frac > 1) frac = 1;
    double eta = frac > 0 ? elapsed * (1.0 - frac) / frac : 0.0;
    int width = 30, filled = (int)(frac * width);
    char bar[31];
    for (int i = 0; i < width; i++)
        bar[i] = i < filled ? '#' : '.';
    bar[width] = '\0';
    char points[48] = "";
    if (p->n_points > 0)
        snprintf(points, sizeof points, "  %ld/%ld points", atomic_load(&p->points), p->n_points);
    fprintf(stderr, "\r[%s] %5.1f%%  %ld/%ld samples%s  %s %6.1fs ", bar, 100.0 * frac,
            atomic_load(&p->samples), p->n_samples, points, final ? "took" : "eta",
            final ? elapsed : eta);
    fflush(stderr);
}

static void maybe_draw(cc_progress *p)
{
    long now_ms = (long)((now_seconds() - p->started) * 1000.0);
    if (now_ms - atomic_load(&p->last_draw_ms) < 100) return;
    if (atomic_flag_test_and_set(&p->drawing)) return;
    atomic_store(&p->last_draw_ms, now_ms);
    draw(p, 0);
    atomic_flag_clear(&p->drawing);
}

void cc_progress_steps(cc_progress *p, long steps)
{
    if (!p || !p->enabled) return;
    atomic_fetch_add(&p->steps, steps);
    maybe_draw(p);
}

static void progress_init(cc_progress *p, const cc_ensemble *e)
{
    p->enabled = e->progress;
    p->started = now_seconds();
    p->total_steps = 0;
    for (size_t j = 0; j < e->n_jobs; j++)
        p->total_steps += e->jobs[j].model->steps;
    p->n_samples = (long)e->n_jobs;
    p->n_points = 0;
    if (e->n_points > 0 && e->n_jobs > 0) {
        p->n_points = 1;
        for (size_t j = 1; j < e->n_jobs; j++)
            if (e->jobs[j].point != e->jobs[j - 1].point) p->n_points++;
    }
    atomic_init(&p->steps, 0);
    atomic_init(&p->samples, 0);
    atomic_init(&p->points, 0);
    atomic_init(&p->last_draw_ms, -1000);
    atomic_flag_clear(&p->drawing);
}

/* Job j was written: count it, and its point when it was the point's last. */
static void progress_committed(cc_progress *p, const cc_ensemble *e, size_t j)
{
    if (!p->enabled) return;
    atomic_fetch_add(&p->samples, 1);
    if (j + 1 == e->n_jobs || e->jobs[j + 1].point != e->jobs[j].point)
        atomic_fetch_add(&p->points, 1);
    maybe_draw(p);
}

/* ---- one job ------------------------------------------------------------------ */

int cc_ensemble_threads(int requested)
{
#ifdef _OPENMP
    if (requested <= 0) requested = omp_get_num_procs();
    return requested > 0 ? requested : 1;
#else
    (void)requested;
    return 1;
#endif
}

static int begin_sample(const cc_ensemble *e, const cc_job *job, cc_error *err)
{
    if (e->n_points > 0) return cc_h5_begin_point_sample(e->h5, job->point, job->sample, err);
    return cc_h5_begin_sample(e->h5, job->sample, err);
}

/* Write a finished job: its sample group from the buffer, then its summary. */
static int commit(const cc_ensemble *e, size_t j, const cc_sample_buffer *buf,
                  const cc_sample_summary *s, cc_error *err)
{
    if (!e->h5) return 0;
    if (begin_sample(e, &e->jobs[j], err) != 0 || cc_sbuf_replay(buf, e->h5, err) != 0 ||
        cc_h5_end_sample(e->h5, s, err) != 0)
        return -1;
    return 0;
}

static int run_serial(const cc_ensemble *e, cc_progress *prog, cc_sample_summary *out,
                      cc_error *err)
{
    for (size_t j = 0; j < e->n_jobs; j++) {
        const cc_job *job = &e->jobs[j];
        if (e->h5 && begin_sample(e, job, err) != 0) return -1;
        if (cc_run_sample(job->model, job->seed, job->sample, e->check_invariants, e->h5, NULL,
                          prog, &out[j], err) != 0)
            return -1;
        if (e->h5 && cc_h5_end_sample(e->h5, &out[j], err) != 0) return -1;
        progress_committed(prog, e, j);
    }
    return 0;
}

#ifdef _OPENMP
typedef struct slot {
    int ready;
    cc_sample_buffer buf;
    cc_sample_summary summary;
} slot;

static void pause_briefly(void)
{
    struct timespec ts = {0, 200000};
    nanosleep(&ts, NULL);
}

static int run_parallel(const cc_ensemble *e, int threads, cc_progress *prog,
                        cc_sample_summary *out, cc_error *err)
{
    size_t window = 2 * (size_t)threads;
    slot *slots = calloc(window, sizeof *slots);
    if (!slots) return cc_error_set(err, "out of memory for %zu sample slots", window);
    size_t next = 0, committed = 0;
    int writer_busy = 0, failed = 0;
    size_t failed_job = (size_t)-1;
    cc_error first = {{0}};

#pragma omp parallel num_threads(threads)
    {
        cc_error mine = {{0}};
        for (;;) {
            size_t j = 0;
            int got = 0, stop = 0;
#pragma omp critical(cc_ensemble)
            {
                if (failed || next >= e->n_jobs)
                    stop = 1;
                else if (next < committed + window) {
                    j = next++;
                    got = 1;
                }
            }
            if (stop) break;
            if (!got) {
                pause_briefly();
                continue;
            }
            const cc_job *job = &e->jobs[j];
            cc_sample_buffer buf = {0};
            cc_sample_summary summary;
            int rc = cc_run_sample(job->model, job->seed, job->sample, e->check_invariants, NULL,
                                   e->h5 ? &buf : NULL, prog, &summary, &mine);
            int write = 0;
#pragma omp critical(cc_ensemble)
            {
                if (rc != 0) {
                    if (!failed || j < failed_job) {
                        failed_job = j;
                        first = mine;
                    }
                    failed = 1;
                } else {
                    slots[j % window].buf = buf;
                    slots[j % window].summary = summary;
                    slots[j % window].ready = 1;
                    if (!writer_busy && !failed) writer_busy = write = 1;
                }
            }
            if (rc != 0) cc_sbuf_free(&buf);
            while (write) {
                size_t c = 0;
                slot s;
                int have = 0;
#pragma omp critical(cc_ensemble)
                {
                    if (!failed && committed < e->n_jobs && slots[committed % window].ready) {
                        c = committed;
                        s = slots[c % window];
                        slots[c % window].ready = 0;
                        memset(&slots[c % window].buf, 0, sizeof s.buf);
                        have = 1;
                    } else {
                        writer_busy = 0;
                    }
                }
                if (!have) break;
                int wrc = commit(e, c, &s.buf, &s.summary, &mine);
                cc_sbuf_free(&s.buf);
                out[c] = s.summary;
#pragma omp critical(cc_ensemble)
                {
                    if (wrc != 0) {
                        if (!failed || c < failed_job) {
                            failed_job = c;
                            first = mine;
                        }
                        failed = 1;
                    } else {
                        committed++;
                    }
                }
                if (wrc == 0) progress_committed(prog, e, c);
            }
        }
    }
    for (size_t i = 0; i < window; i++)
        cc_sbuf_free(&slots[i].buf);
    free(slots);
    if (failed) {
        *err = first;
        return -1;
    }
    if (committed != e->n_jobs)
        return cc_error_set(err, "internal: %zu of %zu samples written", committed, e->n_jobs);
    return 0;
}
#endif

int cc_ensemble_run(const cc_ensemble *e, cc_sample_summary *summaries, cc_error *err)
{
    cc_progress prog;
    progress_init(&prog, e);
    int threads = cc_ensemble_threads(e->threads);
    if ((size_t)threads > e->n_jobs) threads = e->n_jobs > 0 ? (int)e->n_jobs : 1;
    int rc;
#ifdef _OPENMP
    if (threads > 1)
        rc = run_parallel(e, threads, &prog, summaries, err);
    else
#endif
        rc = run_serial(e, &prog, summaries, err);
    if (prog.enabled) {
        if (rc == 0) draw(&prog, 1);
        fputc('\n', stderr);
    }
    return rc;
}
