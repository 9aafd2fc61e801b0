/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The overview of a run (overview.h). */
#include "overview.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

const char *const cc_overview_names[CC_OV_COUNT] = {
    [CC_OV_V1] = "v1",
    [CC_OV_T_CYCLE] = "t_cycle",
    [CC_OV_STATIC] = "static",
    [CC_OV_TRANSLATING] = "translating",
    [CC_OV_HEAD_ON] = "head_on",
    [CC_OV_CELLS_GAINED] = "cells_gained",
    [CC_OV_FIRST_FLIP_TIME] = "first_flip_time",
    [CC_OV_COM_SHIFT] = "com_shift",
};

const char *const cc_overview_units[CC_OV_COUNT] = {
    [CC_OV_V1] = "um/min",           [CC_OV_T_CYCLE] = "min",  [CC_OV_STATIC] = "",
    [CC_OV_TRANSLATING] = "",        [CC_OV_HEAD_ON] = "",     [CC_OV_CELLS_GAINED] = "",
    [CC_OV_FIRST_FLIP_TIME] = "min", [CC_OV_COM_SHIFT] = "um",
};

void cc_overview_result_free(cc_overview_result *res)
{
    for (int q = 0; q < CC_OV_COUNT; q++)
        free(res->value[q]);
    memset(res, 0, sizeof *res);
}

static double com_of(const cc_h5r_sample *s, size_t f)
{
    size_t a = (size_t)s->cell_offset[f], n = cc_h5r_frame_cells(s, f);
    double sum = 0;
    for (size_t i = 0; i < n; i++)
        sum += s->x[a + i];
    return n ? sum / (double)n : NAN;
}

/* cells_gained, first_flip_time, com_shift of sample k. */
static int sample_changes(cc_h5r *r, long k, cc_overview_result *out, cc_error *err)
{
    cc_h5r_sample s;
    if (cc_h5r_read_sample(r, k, &s, err) != 0) return -1;
    size_t last = s.n_frames - 1;
    out->value[CC_OV_CELLS_GAINED][k] =
        (double)cc_h5r_frame_cells(&s, last) - (double)cc_h5r_frame_cells(&s, 0);
    for (size_t e = 0; e < s.n_events; e++)
        if (s.ev_kind[e] == 1) {
            out->value[CC_OV_FIRST_FLIP_TIME][k] = s.ev_time[e];
            break;
        }
    if (s.x) out->value[CC_OV_COM_SHIFT][k] = com_of(&s, last) - com_of(&s, 0);
    cc_h5r_sample_free(&s);
    return 0;
}

int cc_analyze_overview(cc_h5r *r, double transient, double static_speed, cc_overview_result *out,
                        cc_error *err)
{
    memset(out, 0, sizeof *out);
    long ns = cc_h5r_get_info(r)->samples;
    out->n_samples = ns;
    out->transient = transient;
    out->static_speed = static_speed;
    for (int q = 0; q < CC_OV_COUNT; q++) {
        out->value[q] = malloc((size_t)(ns ? ns : 1) * sizeof(double));
        if (!out->value[q]) {
            cc_overview_result_free(out);
            return cc_error_set(err, "out of memory");
        }
        for (long k = 0; k < ns; k++)
            out->value[q][k] = NAN;
    }
    cc_speed_result sp;
    if (cc_analyze_speed(r, transient, &sp, err) != 0) {
        cc_overview_result_free(out);
        return -1;
    }
    memcpy(out->value[CC_OV_V1], sp.v1, (size_t)ns * sizeof(double));
    memcpy(out->value[CC_OV_T_CYCLE], sp.t_cycle, (size_t)ns * sizeof(double));
    cc_speed_result_free(&sp);
    cc_domains_result dom;
    if (cc_analyze_domains_at(r, static_speed, &dom, err) != 0) {
        cc_overview_result_free(out);
        return -1;
    }
    for (long k = 0; k < ns; k++) {
        if (!isfinite(dom.com_speed[k])) continue; /* too few frames to tell */
        int translating = !dom.is_static[k];
        int tug = !translating && dom.sorted[k];
        out->value[CC_OV_TRANSLATING][k] = translating;
        out->value[CC_OV_STATIC][k] = tug;
        out->value[CC_OV_HEAD_ON][k] = !translating && !tug;
    }
    cc_domains_result_free(&dom);
    for (long k = 0; k < ns; k++)
        if (sample_changes(r, k, out, err) != 0) {
            cc_overview_result_free(out);
            return -1;
        }
    for (int q = 0; q < CC_OV_COUNT; q++)
        out->stat[q] = cc_stat_of(out->value[q], (size_t)ns);
    return 0;
}
