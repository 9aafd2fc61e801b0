/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Running many samples (of one model, or of every point of a sweep) on
 * several threads with output that does not depend on the thread count.
 *
 * A job is one (point, sample). Each worker simulates a job into its own
 * sample buffer; buffers are committed to the HDF5 file strictly in job
 * order by whichever worker finds the next one ready, one writer at a time.
 * A job is only started while fewer than 2 x threads jobs are unwritten, so
 * memory holds at most that many sample records however long the run. With
 * one thread (or a build without OpenMP) samples stream straight into the
 * file. Each sample's stream depends only on (seed, sample), so the file and
 * summaries are the same for any thread count. */
#ifndef CC_ENSEMBLE_H
#define CC_ENSEMBLE_H

#include <stddef.h>

#include "cellclutch/error.h"
#include "model.h"
#include "output_h5.h"
#include "progress.h"
#include "record.h"
#include "sample_buffer.h"

typedef struct cc_job {
    const cc_model *model;
    unsigned long long seed;
    long point;  /* index of the sweep point (0 for a plain run) */
    long sample; /* sample index within the point */
} cc_job;

typedef struct cc_ensemble {
    const cc_job *jobs; /* in the order they are written */
    size_t n_jobs;
    int threads;          /* <= 0: every core */
    int check_invariants; /* read by the per-job function of cc_ensemble_run (run_plain.h) */
    int progress;         /* draw a progress line on stderr */
    long n_points; /* > 0: sweep layout (samples under /points/P) and points in the progress line */
    cc_h5 *h5;     /* NULL: nothing is recorded */
    int mpi;       /* run over the ranks of MPI_COMM_WORLD (builds with CELLCLUTCH_MPI) */
    int recording; /* with mpi: rank 0 writes a file, so workers record their samples */
    size_t *n_written; /* when not NULL: receives the number of jobs written */
} cc_ensemble;

/* What the ensemble runs for each job (it knows no driver by name): simulate
 * `job`, recording into h5 (its sample open) or else buf (NULL: nowhere),
 * counting steps into prog (may be NULL). Returns 0 with the summary,
 * CC_RUN_INTERRUPTED (sample_run.h) with the summary of the steps done, or
 * -1 with a message naming the sample. Called from several threads at once
 * (never with the same h5), and on the MPI ranks that simulate. */
typedef int cc_job_fn(void *user, const cc_job *job, cc_h5 *h5, cc_sample_buffer *buf,
                      cc_progress *prog, cc_sample_summary *summary, cc_error *err);

/* The number of threads `requested` means here (<= 0: every core; 1 without
 * OpenMP). */
int cc_ensemble_threads(int requested);

/* Run every job with run_job(user, ...); summaries (n_jobs entries) receive each job's scalars in
 * job order. Returns 0, or -1 with a message naming the failing sample (the
 * HDF5 handle is then only fit to be aborted), or CC_RUN_INTERRUPTED when a
 * signal stopped the run (interrupt.h): no job starts after it, the running
 * ones stop at their next step boundary and are written as far as they got,
 * and *n_written says how many (a prefix of the job list) were written.
 *
 * With e->mpi, every rank calls this with the same job list: rank 0 hands
 * out jobs one at a time to ranks 1..R-1 as they become free (at most
 * 2 jobs past the last one written), receives their sample buffers
 * and writes them in job order to its h5, so the file is the one a serial
 * run writes. Other ranks pass h5 NULL and get no summaries. */
int cc_ensemble_run_jobs(const cc_ensemble *e, cc_job_fn *run_job, void *user,
                         cc_sample_summary *summaries, cc_error *err);

/* MPI (builds with CELLCLUTCH_MPI): start MPI when launched by mpirun or
 * srun (not otherwise), and this process's rank and the number of ranks
 * (0 and 1 without MPI). cc_mpi_finish ends it when it was started. */
void cc_mpi_start(int *argc, char ***argv, int *rank, int *size);
void cc_mpi_finish(void);
/* 1 when `ok` is true on every rank (collective; just `ok` without MPI). */
int cc_mpi_all_ok(int ok);

#endif
