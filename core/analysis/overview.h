/* SPDX-License-Identifier: GPL-3.0-or-later */
/* overview: the observables a sweep's summary carries per sample and per
 * point, and `analyze --what overview` prints, computed by the analyses of
 * analyze.h (one definition each):
 * - v1, t_cycle: as `--what speed` (after `transient` min);
 * - static, translating, head_on: the domain outcome as `--what domains`
 *   sees it at the last frame, 1 for the sample's outcome and 0 for the
 *   others (their mean over samples is the portion of samples): translating
 *   when the centre of mass moves at `static_speed` or faster over the last
 *   quarter; else static (a tug-of-war) when the polarities are sorted (the
 *   cells of the left domain polarised left, of the right one right); else
 *   head_on: some neighbours still face each other;
 * - cells_gained: cells at the last frame minus at the first;
 * - first_flip_time: of the first polarity flip (event kind 1), min; NaN
 *   when none;
 * - com_shift: centre of mass at the last frame minus at the first, um. */
#ifndef CC_OVERVIEW_H
#define CC_OVERVIEW_H

#include "analyze.h"

enum {
    CC_OV_V1,
    CC_OV_T_CYCLE,
    CC_OV_STATIC,
    CC_OV_TRANSLATING,
    CC_OV_HEAD_ON,
    CC_OV_CELLS_GAINED,
    CC_OV_FIRST_FLIP_TIME,
    CC_OV_COM_SHIFT,
    CC_OV_COUNT
};

/* "v1", "t_cycle", ... (the keys of the summary and of the JSON) and
 * their units ("" when none). */
extern const char *const cc_overview_names[CC_OV_COUNT];
extern const char *const cc_overview_units[CC_OV_COUNT];

typedef struct cc_overview_result {
    long n_samples;
    double transient, static_speed;
    double *value[CC_OV_COUNT]; /* per sample, NaN when undefined */
    cc_stat stat[CC_OV_COUNT];
} cc_overview_result;

int cc_analyze_overview(cc_h5r *r, double transient, double static_speed, cc_overview_result *out,
                        cc_error *err);
void cc_overview_result_free(cc_overview_result *res);

#endif
