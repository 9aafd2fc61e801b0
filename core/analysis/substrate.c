/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The substrate's displacement and elastic energy under the cells
 * (substrate.h), one sample at a time. */
#include "substrate.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

const char *const cc_substrate_names[CC_SUB_COUNT] = {
    [CC_SUB_MEAN_ABS_U] = "mean_abs_u",
    [CC_SUB_MAX_ABS_U] = "max_abs_u",
    [CC_SUB_ENERGY] = "energy",
    [CC_SUB_LEFT_EDGE_U] = "left_edge_u",
    [CC_SUB_RIGHT_EDGE_U] = "right_edge_u",
    [CC_SUB_MIDDLE_U] = "middle_u",
    [CC_SUB_MAX_ANCHOR_U] = "max_anchor_u",
    [CC_SUB_ANCHOR_ENERGY] = "anchor_energy",
};
const char *const cc_substrate_labels[CC_SUB_COUNT] = {
    [CC_SUB_MEAN_ABS_U] = "mean |u| over the cells",
    [CC_SUB_MAX_ABS_U] = "largest |u| of a cell",
    [CC_SUB_ENERGY] = "elastic energy",
    [CC_SUB_LEFT_EDGE_U] = "u, left edge cell",
    [CC_SUB_RIGHT_EDGE_U] = "u, right edge cell",
    [CC_SUB_MIDDLE_U] = "u, middle cell",
    [CC_SUB_MAX_ANCHOR_U] = "largest |u| at an anchor",
    [CC_SUB_ANCHOR_ENERGY] = "energy, 1/2 sum u F (anchors)",
};
const char *const cc_substrate_headlines[CC_SUB_COUNT] = {
    [CC_SUB_MEAN_ABS_U] = "mean |u|",        [CC_SUB_MAX_ABS_U] = "largest |u|",
    [CC_SUB_ENERGY] = "elastic energy",      [CC_SUB_LEFT_EDGE_U] = "u, left edge",
    [CC_SUB_RIGHT_EDGE_U] = "u, right edge", [CC_SUB_MIDDLE_U] = "u, middle cell",
    [CC_SUB_MAX_ANCHOR_U] = "anchor |u|",    [CC_SUB_ANCHOR_ENERGY] = "anchor energy",
};
const char *const cc_substrate_units[CC_SUB_COUNT] = {
    [CC_SUB_MEAN_ABS_U] = "um",   [CC_SUB_MAX_ABS_U] = "um",        [CC_SUB_ENERGY] = "nN um",
    [CC_SUB_LEFT_EDGE_U] = "um",  [CC_SUB_RIGHT_EDGE_U] = "um",     [CC_SUB_MIDDLE_U] = "um",
    [CC_SUB_MAX_ANCHOR_U] = "um", [CC_SUB_ANCHOR_ENERGY] = "nN um",
};

/* The sample's substrate columns, or an error naming the file and the first
 * one missing. */
static int need_substrate(const cc_h5r *r, const cc_h5r_sample *s, cc_error *err)
{
    if (!s->x || s->n_rows == 0)
        return cc_error_set(err,
                            "%s/samples/%06ld/cells: no per-cell data (record "
                            "output.observables: [cells, ...])",
                            cc_h5r_where(r), s->index);
    const char *missing = !s->substrate_u     ? "substrate_u"
                          : !s->strain_energy ? "strain_energy"
                                              : NULL;
    if (missing)
        return cc_error_set(err,
                            "%s/samples/%06ld/cells/%s: no such dataset (the file was written "
                            "before the elastic substrate was recorded; run the model again to "
                            "have it)",
                            cc_h5r_where(r), s->index, missing);
    return 0;
}

/* The values of frame f into v[CC_SUB_COUNT] (its cells: n >= 1). */
static void frame_values(const cc_h5r_sample *s, size_t f, double *v)
{
    size_t a = (size_t)s->cell_offset[f], n = cc_h5r_frame_cells(s, f);
    const double *u = s->substrate_u + a, *e = s->strain_energy + a;
    double sum_abs = 0, max_abs = 0, energy = 0;
    for (size_t i = 0; i < n; i++) {
        sum_abs += fabs(u[i]);
        max_abs = fmax(max_abs, fabs(u[i]));
        energy += e[i];
    }
    v[CC_SUB_MEAN_ABS_U] = sum_abs / (double)n;
    v[CC_SUB_MAX_ABS_U] = max_abs;
    v[CC_SUB_ENERGY] = energy;
    v[CC_SUB_LEFT_EDGE_U] = u[0];
    v[CC_SUB_RIGHT_EDGE_U] = u[n - 1];
    v[CC_SUB_MIDDLE_U] = n % 2 ? u[n / 2] : 0.5 * u[n / 2 - 1] + 0.5 * u[n / 2];
    v[CC_SUB_MAX_ANCHOR_U] = v[CC_SUB_ANCHOR_ENERGY] = NAN;
    if (!s->anchor_offset) return;
    double max_u = 0, work = 0;
    for (int64_t i = s->anchor_offset[f]; i < s->anchor_offset[f + 1]; i++) {
        max_u = fmax(max_u, fabs(s->anchor_u[i]));
        work += s->anchor_u[i] * s->anchor_force[i];
    }
    v[CC_SUB_MAX_ANCHOR_U] = max_u;
    v[CC_SUB_ANCHOR_ENERGY] = 0.5 * work;
}

/* Whether every row of both columns is exactly 0. */
static int sample_rigid(const cc_h5r_sample *s)
{
    for (size_t i = 0; i < s->n_rows; i++)
        if (s->substrate_u[i] != 0 || s->strain_energy[i] != 0) return 0;
    return 1;
}

/* Sample s's window means into out's column k. */
static void sample_values(const cc_h5r_sample *s, size_t k, cc_substrate_result *out)
{
    double t_half = s->time[s->n_frames - 1] / 2, sum[CC_SUB_COUNT] = {0};
    long frames = 0;
    for (size_t f = 0; f < s->n_frames; f++) {
        if (s->time[f] < t_half - 1e-9) continue;
        if (isnan(out->window_start[k])) out->window_start[k] = s->time[f];
        if (cc_h5r_frame_cells(s, f) == 0) continue; /* nothing under no cells */
        double v[CC_SUB_COUNT];
        frame_values(s, f, v);
        for (int q = 0; q < CC_SUB_COUNT; q++)
            sum[q] += v[q];
        frames++;
    }
    out->window_frames[k] = frames;
    for (int q = 0; q < CC_SUB_COUNT && frames > 0; q++)
        out->value[q][k] = sum[q] / (double)frames;
}

int cc_analyze_substrate(cc_h5r *r, cc_substrate_result *out, cc_error *err)
{
    memset(out, 0, sizeof *out);
    const cc_h5r_info *in = cc_h5r_get_info(r);
    size_t ns = in->samples > 0 ? (size_t)in->samples : 0;
    out->n_samples = (long)ns;
    out->rigid = 1;
    int ok = ns <= SIZE_MAX / sizeof(double);
    out->window_start = ok ? malloc((ns ? ns : 1) * sizeof *out->window_start) : NULL;
    out->window_frames = ok ? calloc(ns ? ns : 1, sizeof *out->window_frames) : NULL;
    ok = ok && out->window_start && out->window_frames;
    for (int q = 0; q < CC_SUB_COUNT && ok; q++)
        ok = (out->value[q] = malloc((ns ? ns : 1) * sizeof(double))) != NULL;
    if (!ok) {
        cc_substrate_result_free(out);
        return cc_error_set(err, "out of memory");
    }
    for (size_t k = 0; k < ns; k++) {
        out->window_start[k] = NAN;
        for (int q = 0; q < CC_SUB_COUNT; q++)
            out->value[q][k] = NAN;
    }
    for (size_t k = 0; k < ns; k++) {
        cc_h5r_sample s;
        if (cc_h5r_read_sample(r, (long)k, &s, err) != 0 || need_substrate(r, &s, err) != 0) {
            cc_h5r_sample_free(&s);
            cc_substrate_result_free(out);
            return -1;
        }
        if (!sample_rigid(&s)) out->rigid = 0;
        sample_values(&s, k, out);
        cc_h5r_sample_free(&s);
    }
    for (int q = 0; q < CC_SUB_COUNT; q++)
        out->stat[q] = cc_stat_of(out->value[q], ns);
    return 0;
}

void cc_substrate_result_free(cc_substrate_result *res)
{
    free(res->window_start);
    free(res->window_frames);
    for (int q = 0; q < CC_SUB_COUNT; q++)
        free(res->value[q]);
    memset(res, 0, sizeof *res);
}
