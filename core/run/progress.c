/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The progress line (core/run/progress.h). */
#include "progress.h"

#include <stdio.h>

#include "wall_clock.h"

void cc_progress_draw(cc_progress *p, int final)
{
    double elapsed = cc_wall_seconds() - p->started;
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
    long now_ms = (long)((cc_wall_seconds() - p->started) * 1000.0);
    if (now_ms - atomic_load(&p->last_draw_ms) < 100) return;
    if (atomic_flag_test_and_set(&p->drawing)) return;
    atomic_store(&p->last_draw_ms, now_ms);
    cc_progress_draw(p, 0);
    atomic_flag_clear(&p->drawing);
}

void cc_progress_steps(cc_progress *p, long steps)
{
    if (!p || !p->enabled) return;
    atomic_fetch_add(&p->steps, steps);
    maybe_draw(p);
}

void cc_progress_init(cc_progress *p, int enabled, long total_steps, long n_samples, long n_points)
{
    p->enabled = enabled;
    p->started = cc_wall_seconds();
    p->total_steps = total_steps;
    p->n_samples = n_samples;
    p->n_points = n_points;
    atomic_init(&p->steps, 0);
    atomic_init(&p->samples, 0);
    atomic_init(&p->points, 0);
    atomic_init(&p->last_draw_ms, -1000);
    atomic_flag_clear(&p->drawing);
}

void cc_progress_sample(cc_progress *p, int point_done)
{
    if (!p->enabled) return;
    atomic_fetch_add(&p->samples, 1);
    if (point_done) atomic_fetch_add(&p->points, 1);
    maybe_draw(p);
}
