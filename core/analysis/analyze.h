/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The paper's observables (models/MODEL.md §10) computed from an output file, one
 * sample at a time, for `cellclutch analyze` and `cellclutch plot --what
 * com`. Every function fills a caller-owned result (free it with the
 * matching *_free) and returns 0, or -1 with err set. Statistics over
 * samples: mean, standard deviation (SD, n-1) and standard error (SE). */
#ifndef CC_ANALYZE_H
#define CC_ANALYZE_H

#include <stddef.h>

#include "cellclutch/error.h"
#include "h5_read.h"

typedef struct cc_stat {
    long n; /* finite values */
    double mean, sd, se;
} cc_stat;

/* Statistics of the finite entries of v[0..n-1] (NaN mean when none). */
cc_stat cc_stat_of(const double *v, size_t n);

/* speed: v1 = |net displacement| / time of the cell (its centre of mass for
 * more than one cell) after `transient` min; T_cycle = mean time between
 * successive protrusions of a cell, counting the intervals that start after
 * the transient. Per sample, then over samples. */
typedef struct cc_speed_result {
    double transient;
    long n_samples;
    double *v1, *t_cycle; /* per sample, NaN when undefined */
    cc_stat v1_stat, t_cycle_stat;
} cc_speed_result;
int cc_analyze_speed(cc_h5r *r, double transient, cc_speed_result *out, cc_error *err);
void cc_speed_result_free(cc_speed_result *res);

/* com: centre of mass minus its initial value, per recorded frame, mean and
 * SD over samples (frames common to every sample); likewise the cluster's
 * width (right end of the last cell minus left end of the first, µm) and
 * its cell count. */
typedef struct cc_com_result {
    long n_samples;
    size_t n_frames;
    double *time, *mean, *sd; /* n_frames */
    double *width, *width_sd; /* n_frames */
    double *cells;            /* n_frames: mean cell count */
} cc_com_result;
int cc_analyze_com(cc_h5r *r, cc_com_result *out, cc_error *err);
void cc_com_result_free(cc_com_result *res);

/* traction-profile: mean traction (nN, signed, +x) of the i-th cell counted
 * from the left and from the right edge (i = 0 outermost) over the frames of
 * the second half of each run, i < n/2; mean and SE over samples; and the
 * Fig 2g theory: <tau(i)> = c <f(T(i))>, T(i) = sum_{i'<i} |tau(i')|,
 * calibrated on cell 0 (c f(0) = the measured <tau(0)>). */
typedef struct cc_traction_result {
    long n_samples;
    size_t n; /* cells per side reported */
    double *left, *left_se, *right, *right_se;
    double *left_theory, *right_theory;
} cc_traction_result;
int cc_analyze_traction(cc_h5r *r, size_t max_cells, cc_traction_result *out, cc_error *err);
void cc_traction_result_free(cc_traction_result *res);

/* release-wave: activation time of each initial cell = first recorded time
 * after the wall release at which g(F_h) > 0 (F_h > -F_hs); speed = least-
 * squares slope of the cell's initial distance from its edge against its
 * activation time, per half (the first and last floor(n/2) cells), averaged
 * over the halves. Theories (models/MODEL.md §10) need v1 (NaN: not given);
 * the division-wave estimate needs T_cycle (NaN: not given). */
typedef struct cc_release_result {
    long n_samples;
    double release_time;                      /* of sample 0, min */
    double spacing;                           /* initial midpoint spacing Δx of sample 0, µm */
    double *speed, *speed_left, *speed_right; /* per sample, µm/min */
    cc_stat speed_stat;
    size_t n_cells;           /* of sample 0 */
    double *activation;       /* sample 0: per initial cell, min after release (NaN: never) */
    double *activation_mean;  /* per initial cell, over samples */
    double v1, naive, better; /* µm/min */
    double t_cycle, division_wave;
} cc_release_result;
int cc_analyze_release(cc_h5r *r, double v1, double t_cycle, cc_release_result *out, cc_error *err);
void cc_release_result_free(cc_release_result *res);

/* domains: at the last frame of each sample, the portion of cells with
 * polarity -1 (the left domain), whether the polarities are sorted (one
 * domain wall: all -1 then all +1), a 10-bin histogram of the portion.
 * Outcome (Fig 2-3: static tug-of-war or translation): the centre-of-mass
 * speed over the last quarter of the run (least-squares slope, um/min); a
 * sample is static when |speed| < static_speed. The time of its last flip
 * (NaN: none) says whether the polarities had settled. */
typedef struct cc_domains_result {
    long n_samples;
    double *portion; /* per sample */
    int *sorted;     /* per sample */
    long n_sorted;
    cc_stat portion_stat;
    long histogram[10]; /* [k/10, (k+1)/10), the last bin closed */
    double static_speed;
    double *com_speed, *last_flip; /* per sample */
    int *is_static;                /* per sample */
    long n_static;
    cc_stat last_flip_stat;
} cc_domains_result;
int cc_analyze_domains(cc_h5r *r, cc_domains_result *out, cc_error *err);
/* The same with a static threshold (cc_analyze_domains uses 0.5 um/min). */
int cc_analyze_domains_at(cc_h5r *r, double static_speed, cc_domains_result *out, cc_error *err);
void cc_domains_result_free(cc_domains_result *res);

/* tension-profile (Fig 4h, SI Fig 4): mean midpoint tension T (nN) of the
 * i-th cell counted from the left and from the right edge, and mean tension
 * of the i-th spring from each edge, over the frames of the second half of
 * each run, i < n/2 of the smallest cluster of that half; mean and SE over
 * samples. Summaries: mean T over every cell of the second half (per
 * sample, then over samples); the peak of the edge-averaged profile
 * (left + right)/2; its rise: the first i at which that profile reaches 90%
 * of the peak (a sharper profile rises in fewer cells). */
typedef struct cc_tension_result {
    long n_samples;
    size_t n; /* cells per side reported */
    double *left, *left_se, *right, *right_se;
    double *spring_left, *spring_right; /* n - 1 springs per side; NaN if not recorded */
    double *mean_per_sample;
    cc_stat mean_stat;
    double peak; /* nN */
    long rise;   /* cells from the edge */
} cc_tension_result;
int cc_analyze_tension_profile(cc_h5r *r, size_t max_cells, cc_tension_result *out, cc_error *err);
void cc_tension_result_free(cc_tension_result *res);

/* division-wave (Fig 4g): for each division (event kind 2) at time t_d, the
 * cells of the first frame at or after t_d that were stalled (no protrusion,
 * birth or start of the run within `stalled` min before t_d) and are
 * activated (protrude) before the next division of the sample; per side of
 * the mother, the least-squares slope of their distance from the mother (at
 * that frame) on their activation time t - t_d, kept when at least 3 cells
 * give a positive slope. Speed: mean ± SE over every kept fit of every
 * sample. The estimate (l0 + T_s/k + 2 L0)/T_cycle needs T_cycle (NaN: not
 * given). */
typedef struct cc_division_wave_result {
    long n_samples;
    long n_divisions; /* over every sample */
    long n_fits;
    double *fit_speed; /* n_fits, um/min */
    cc_stat speed_stat;
    double stalled, t_cycle, estimate;
} cc_division_wave_result;
int cc_analyze_division_wave(cc_h5r *r, double stalled, double t_cycle,
                             cc_division_wave_result *out, cc_error *err);
void cc_division_wave_result_free(cc_division_wave_result *res);

/* ring (Fig 5): after the ring closure (event kind 4) at t_c, per sample:
 * the polarity order parameter |<p>| (the mean polarity of the cells of a
 * frame) averaged over the last half of the frames after closure; the
 * rotation speed, least-squares slope of the centre of mass on time over
 * the same frames (um/min, signed); whether its sign is the sign of <p>;
 * the mean spring and midpoint tension over those frames (nN); the
 * reversal time: first time after t_c at which |<p>| >= 0.9 (NaN: never);
 * the flips after t_c. Mean ± SE over samples. */
typedef struct cc_ring_result {
    long n_samples;
    double *close_time, *order, *speed, *spring, *tension, *reversal;
    int *agrees;
    long *flips;
    cc_stat order_stat, speed_stat, abs_speed_stat, spring_stat, tension_stat, reversal_stat;
    long n_agree;
} cc_ring_result;
int cc_analyze_ring(cc_h5r *r, cc_ring_result *out, cc_error *err);
void cc_ring_result_free(cc_ring_result *res);

#endif
