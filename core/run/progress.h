/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The progress line of a run: steps, samples and points done, drawn on
 * stderr with an estimate of the time left, at most ten times a second,
 * from any thread. The sample driver (sample_run.c) counts steps into it as
 * they are done; the ensemble (ensemble.c) sets it up and counts the
 * samples it writes. */
#ifndef CC_PROGRESS_H
#define CC_PROGRESS_H

#include <stdatomic.h>

typedef struct cc_progress {
    int enabled;
    double started;
    long total_steps, n_samples, n_points;
    atomic_long steps, samples, points;
    atomic_long last_draw_ms;
    atomic_flag drawing;
} cc_progress;

/* Start the count: drawn only when `enabled`; n_points 0 shows no points. */
void cc_progress_init(cc_progress *p, int enabled, long total_steps, long n_samples, long n_points);
/* Steps done (p may be NULL). */
void cc_progress_steps(cc_progress *p, long steps);
/* A sample was written, and with it its point when point_done. */
void cc_progress_sample(cc_progress *p, int point_done);
/* The last line (final: the time taken rather than the time left). */
void cc_progress_draw(cc_progress *p, int final);

#endif
