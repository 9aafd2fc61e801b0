/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Parallel samples with ordered output (core/run/ensemble.h).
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
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif
#ifdef CC_HAVE_MPI
#include <mpi.h>
#endif

#include "interrupt.h"
#include "sample_run.h"
#include "sample_buffer.h"
#include "sample_bytes.h"

/* ---- progress --------------------------------------------------------------- */

static void progress_init(cc_progress *p, const cc_ensemble *e)
{
    long total_steps = 0, n_points = 0;
    for (size_t j = 0; j < e->n_jobs; j++)
        total_steps += e->jobs[j].model->steps;
    if (e->n_points > 0 && e->n_jobs > 0) {
        n_points = 1;
        for (size_t j = 1; j < e->n_jobs; j++)
            if (e->jobs[j].point != e->jobs[j - 1].point) n_points++;
    }
    cc_progress_init(p, e->progress, total_steps, (long)e->n_jobs, n_points);
}

/* Job j was written: count it, and its point when it was the point's last. */
static void progress_committed(cc_progress *p, const cc_ensemble *e, size_t j)
{
    cc_progress_sample(p, j + 1 == e->n_jobs || e->jobs[j + 1].point != e->jobs[j].point);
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

/* The per-job function and its user pointer. */
typedef struct job_runner {
    cc_job_fn *run;
    void *user;
} job_runner;

static int run_serial(const cc_ensemble *e, const job_runner *jr, cc_progress *prog,
                      cc_sample_summary *out, size_t *written, cc_error *err)
{
    for (size_t j = 0; j < e->n_jobs; j++) {
        const cc_job *job = &e->jobs[j];
        if (cc_interrupt_signal) return CC_RUN_INTERRUPTED;
        if (e->h5 && begin_sample(e, job, err) != 0) return -1;
        int rc = jr->run(jr->user, job, e->h5, NULL, prog, &out[j], err);
        if (rc < 0) return -1;
        if (e->h5 && cc_h5_end_sample(e->h5, &out[j], err) != 0) return -1;
        *written = j + 1;
        if (rc == CC_RUN_INTERRUPTED) return CC_RUN_INTERRUPTED;
        progress_committed(prog, e, j);
    }
    return 0;
}

static void pause_briefly(void)
{
    struct timespec ts = {0, 200000};
    nanosleep(&ts, NULL);
}

typedef struct slot {
    int ready;
    cc_sample_buffer buf;
    cc_sample_summary summary;
} slot;

#ifdef _OPENMP

static int run_parallel(const cc_ensemble *e, const job_runner *jr, int threads, cc_progress *prog,
                        cc_sample_summary *out, size_t *written, cc_error *err)
{
    size_t window = 2 * (size_t)threads;
    slot *slots = calloc(window, sizeof *slots);
    if (!slots) return cc_error_set(err, "out of memory for %zu sample slots", window);
    size_t next = 0, committed = 0;
    int writer_busy = 0, failed = 0, cut_short = 0;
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
                if (failed || next >= e->n_jobs || cc_interrupt_signal)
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
            int rc = jr->run(jr->user, job, NULL, e->h5 ? &buf : NULL, prog, &summary, &mine);
            if (rc == CC_RUN_INTERRUPTED) { /* written as far as it got */
                rc = 0;
#pragma omp atomic write
                cut_short = 1;
            }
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
    *written = committed;
    if (cut_short || (cc_interrupt_signal && committed < e->n_jobs)) return CC_RUN_INTERRUPTED;
    if (committed != e->n_jobs)
        return cc_error_set(err, "internal: %zu of %zu samples written", committed, e->n_jobs);
    return 0;
}
#endif

#ifdef CC_HAVE_MPI
/* ---- MPI: rank 0 hands out jobs and writes; the other ranks simulate ------ */

enum { TAG_READY = 1, TAG_JOB, TAG_STOP, TAG_RESULT, TAG_ERROR };

static int mpi_started;

void cc_mpi_start(int *argc, char ***argv, int *rank, int *size)
{
    *rank = 0;
    *size = 1;
    if (!getenv("OMPI_COMM_WORLD_SIZE") && !getenv("PMI_SIZE") && !getenv("PMIX_RANK"))
        return; /* not launched by mpirun or srun: no MPI */
    int ready = 0;
    MPI_Initialized(&ready);
    if (!ready) {
        MPI_Init(argc, argv);
        mpi_started = 1;
    }
    MPI_Comm_rank(MPI_COMM_WORLD, rank);
    MPI_Comm_size(MPI_COMM_WORLD, size);
}

void cc_mpi_finish(void)
{
    if (mpi_started) MPI_Finalize();
    mpi_started = 0;
}

int cc_mpi_all_ok(int ok)
{
    if (!mpi_started) return ok;
    int mine = ok != 0, all = 0;
    MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_LAND, MPI_COMM_WORLD);
    return all;
}

/* A result as bytes: the job index, then the sample (sample_bytes.h). */
typedef struct packer {
    unsigned char *p; /* NULL: only count */
    size_t at;
} packer;

static void pack_put(void *context, const void *v, size_t n)
{
    packer *k = context;
    if (k->p) memcpy(k->p + k->at, v, n);
    k->at += n;
}

static size_t pack(unsigned char *out, uint64_t job, const cc_sample_summary *s,
                   const cc_sample_buffer *b)
{
    packer k = {out, 0};
    cc_byte_sink sink = {pack_put, &k};
    pack_put(&k, &job, sizeof job);
    cc_sample_bytes_put_summary(&sink, s);
    cc_sample_bytes_put_buffer(&sink, b);
    return k.at;
}

static int unpack(const unsigned char *in, size_t len, uint64_t *job, cc_sample_summary *s,
                  cc_sample_buffer *b)
{
    cc_byte_reader r = {.p = in, .n = len, .field = "job", .sample = -1};
    *job = cc_bytes_u64(&r);
    cc_sample_bytes_get_summary(&r, s);
    cc_sample_bytes_get_buffer(&r, b);
    if (!r.bad && r.at == len) return 0;
    cc_sbuf_free(b);
    return -1;
}

static int mpi_worker(const cc_ensemble *e, const job_runner *jr)
{
    MPI_Send(NULL, 0, MPI_BYTE, 0, TAG_READY, MPI_COMM_WORLD);
    for (;;) {
        uint64_t job;
        MPI_Status st;
        MPI_Recv(&job, 1, MPI_UINT64_T, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
        if (st.MPI_TAG == TAG_STOP) return 0;
        const cc_job *j = &e->jobs[job];
        cc_sample_buffer buf = {0};
        cc_sample_summary summary;
        cc_error err = {{0}};
        int rc = jr->run(jr->user, j, NULL, e->recording ? &buf : NULL, NULL, &summary, &err);
        if (rc == CC_RUN_INTERRUPTED)
            snprintf(err.message, sizeof err.message, "sample %ld: stopped by signal %d", j->sample,
                     (int)cc_interrupt_signal);
        if (rc != 0) {
            cc_sbuf_free(&buf);
            MPI_Send(err.message, (int)strlen(err.message) + 1, MPI_CHAR, 0, TAG_ERROR,
                     MPI_COMM_WORLD);
            continue; /* rank 0 answers with stop */
        }
        size_t len = pack(NULL, job, &summary, &buf);
        unsigned char *bytes = len <= INT_MAX ? malloc(len) : NULL;
        if (!bytes) {
            cc_sbuf_free(&buf);
            snprintf(err.message, sizeof err.message,
                     "sample %ld: its record (%zu bytes) is too large to send", j->sample, len);
            MPI_Send(err.message, (int)strlen(err.message) + 1, MPI_CHAR, 0, TAG_ERROR,
                     MPI_COMM_WORLD);
            continue;
        }
        pack(bytes, job, &summary, &buf);
        cc_sbuf_free(&buf);
        MPI_Send(bytes, (int)len, MPI_BYTE, 0, TAG_RESULT, MPI_COMM_WORLD);
        free(bytes);
    }
}

static int mpi_master(const cc_ensemble *e, int ranks, cc_progress *prog, cc_sample_summary *out,
                      cc_error *err)
{
    size_t window = 2 * (size_t)(ranks - 1);
    slot *slots = calloc(window, sizeof *slots);
    int *waiting = calloc((size_t)ranks, sizeof *waiting);
    if (!slots || !waiting) {
        free(slots);
        free(waiting);
        MPI_Abort(MPI_COMM_WORLD, 1);
        return cc_error_set(err, "out of memory");
    }
    size_t next = 0, committed = 0, n_waiting = 0;
    int active = ranks - 1, failed = 0;
    while (active > 0) {
        /* Poll with pauses rather than MPI_Probe, which spins: rank 0 mostly
         * waits, and with one rank per core it must leave its core to the
         * ranks that simulate. */
        MPI_Status st;
        int arrived = 0;
        for (;;) {
            MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &st);
            if (arrived) break;
            pause_briefly();
        }
        int len = 0;
        MPI_Get_count(&st, MPI_BYTE, &len);
        unsigned char *bytes = malloc(len > 0 ? (size_t)len : 1);
        if (!bytes) MPI_Abort(MPI_COMM_WORLD, 1);
        MPI_Recv(bytes, len, MPI_BYTE, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE);
        if (st.MPI_TAG == TAG_ERROR) {
            if (!failed) cc_error_set(err, "rank %d: %.*s", st.MPI_SOURCE, len, (char *)bytes);
            failed = 1;
        } else if (st.MPI_TAG == TAG_RESULT) {
            uint64_t job;
            slot s = {0};
            if (unpack(bytes, (size_t)len, &job, &s.summary, &s.buf) != 0 || job >= e->n_jobs) {
                if (!failed) cc_error_set(err, "rank %d sent a malformed result", st.MPI_SOURCE);
                failed = 1;
            } else {
                s.ready = 1;
                slots[job % window] = s;
            }
        }
        free(bytes);
        /* write every result that is next in order */
        while (!failed && committed < e->n_jobs && slots[committed % window].ready) {
            slot *s = &slots[committed % window];
            if (commit(e, committed, &s->buf, &s->summary, err) != 0) failed = 1;
            out[committed] = s->summary;
            cc_sbuf_free(&s->buf);
            s->ready = 0;
            if (failed) break;
            cc_progress_steps(prog, e->jobs[committed].model->steps);
            progress_committed(prog, e, committed);
            committed++;
        }
        /* the sender is free; so may be ranks waiting for the window */
        waiting[n_waiting++] = st.MPI_SOURCE;
        size_t still = 0;
        for (size_t i = 0; i < n_waiting; i++) {
            int r = waiting[i];
            uint64_t job = next;
            if (failed || next >= e->n_jobs) {
                MPI_Send(&job, 1, MPI_UINT64_T, r, TAG_STOP, MPI_COMM_WORLD);
                active--;
            } else if (next < committed + window) {
                MPI_Send(&job, 1, MPI_UINT64_T, r, TAG_JOB, MPI_COMM_WORLD);
                next++;
            } else {
                waiting[still++] = r;
            }
        }
        n_waiting = still;
    }
    for (size_t i = 0; i < window; i++)
        cc_sbuf_free(&slots[i].buf);
    free(slots);
    free(waiting);
    if (!failed && committed != e->n_jobs)
        return cc_error_set(err, "internal: %zu of %zu samples written", committed, e->n_jobs);
    return failed ? -1 : 0;
}

static int run_mpi(const cc_ensemble *e, const job_runner *jr, cc_progress *prog,
                   cc_sample_summary *out, size_t *written, cc_error *err)
{
    int rank, size;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    int rc;
    if (size < 2)
        rc = run_serial(e, jr, prog, out, written, err);
    else if (rank == 0)
        rc = mpi_master(e, size, prog, out, err);
    else
        rc = mpi_worker(e, jr);
    /* every rank learns whether the run failed */
    int failed = rc != 0, any = 0;
    MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
    if (any && rc == 0) rc = cc_error_set(err, "the run failed on another rank");
    return rc;
}
#else
void cc_mpi_start(int *argc, char ***argv, int *rank, int *size)
{
    (void)argc;
    (void)argv;
    *rank = 0;
    *size = 1;
}

void cc_mpi_finish(void) {}

int cc_mpi_all_ok(int ok)
{
    return ok;
}
#endif

int cc_ensemble_run_jobs(const cc_ensemble *e, cc_job_fn *run_job, void *user,
                         cc_sample_summary *summaries, cc_error *err)
{
    if (!run_job) return cc_error_set(err, "internal: an ensemble without a job function");
    job_runner jr = {run_job, user};
    cc_progress prog;
    progress_init(&prog, e);
    size_t written_here = 0, *written = e->n_written ? e->n_written : &written_here;
    *written = 0;
    int threads = cc_ensemble_threads(e->threads);
    if ((size_t)threads > e->n_jobs) threads = e->n_jobs > 0 ? (int)e->n_jobs : 1;
    int rc;
#ifdef CC_HAVE_MPI
    if (e->mpi) {
        rc = run_mpi(e, &jr, &prog, summaries, written, err);
        if (prog.enabled) {
            if (rc == 0) cc_progress_draw(&prog, 1);
            fputc('\n', stderr);
        }
        return rc;
    }
#endif
#ifdef _OPENMP
    if (threads > 1)
        rc = run_parallel(e, &jr, threads, &prog, summaries, written, err);
    else
#endif
        rc = run_serial(e, &jr, &prog, summaries, written, err);
    if (prog.enabled) {
        if (rc == 0) cc_progress_draw(&prog, 1);
        fputc('\n', stderr);
    }
    return rc;
}
