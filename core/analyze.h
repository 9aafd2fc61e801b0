/* The paper's observables (MODEL.md §10) computed from an output file, one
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
 * SD over samples (frames common to every sample). */
typedef struct cc_com_result {
    long n_samples;
    size_t n_frames;
    double *time, *mean, *sd; /* n_frames */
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
 * over the halves. Theories (MODEL.md §10) need v1 (NaN: not given);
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
 * domain wall: all -1 then all +1), a 10-bin histogram of the portion. */
typedef struct cc_domains_result {
    long n_samples;
    double *portion; /* per sample */
    int *sorted;     /* per sample */
    long n_sorted;
    cc_stat portion_stat;
    long histogram[10]; /* [k/10, (k+1)/10), the last bin closed */
} cc_domains_result;
int cc_analyze_domains(cc_h5r *r, cc_domains_result *out, cc_error *err);
void cc_domains_result_free(cc_domains_result *res);

#endif
