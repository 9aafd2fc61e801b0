/* SPDX-License-Identifier: GPL-3.0-or-later */
/* substrate: what an elastic substrate (models/MODEL.md §8.1) shows under
 * the cells, from the recorded cells/substrate_u (the substrate's
 * displacement at a cell's midpoint, um) and cells/strain_energy (the
 * cell's share of the layer's elastic energy, nN um). Over the frames of
 * the second half of each sample's recorded frames (t >= t_end / 2, the
 * window of the profiles), the mean over those frames of:
 * - mean_abs_u: the mean |substrate_u| over the cells of a frame, um;
 * - max_abs_u: the largest |substrate_u| of a cell of the frame, um;
 * - energy: the layer's elastic energy, the sum of strain_energy over the
 *   cells of the frame, nN um;
 * - left_edge_u, right_edge_u: substrate_u of the first and of the last
 *   cell, signed (+ towards +x), um;
 * - middle_u: substrate_u of the middle cell (the mean of the two middle
 *   cells of an even count), signed, um;
 * and from the anchors (anchors/u and anchors/force, what traction force
 * microscopy would see under the adhesions; NaN in a file without them):
 * - max_anchor_u: the largest |u| at an anchor of the frame, um;
 * - anchor_energy: the layer's elastic energy from its loads, 1/2 sum of
 *   u F over the anchors, nN um (equal to energy: the layer's energy is
 *   half the work of the forces on it).
 * Per sample, then mean, SD and SE over samples (cc_stat_of). A rigid
 * substrate records both columns as exactly 0; `rigid` says every value
 * of every sample is. A file written before the columns were recorded
 * lacks them: refused, naming the file and the dataset. */
#ifndef CC_SUBSTRATE_H
#define CC_SUBSTRATE_H

#include "analyze.h"

enum {
    CC_SUB_MEAN_ABS_U,
    CC_SUB_MAX_ABS_U,
    CC_SUB_ENERGY,
    CC_SUB_LEFT_EDGE_U,
    CC_SUB_RIGHT_EDGE_U,
    CC_SUB_MIDDLE_U,
    CC_SUB_CELL_COUNT, /* the values above are the cells', those below the anchors' */
    CC_SUB_MAX_ANCHOR_U = CC_SUB_CELL_COUNT,
    CC_SUB_ANCHOR_ENERGY,
    CC_SUB_COUNT
};

/* "mean_abs_u", ... (the keys of the JSON), the rows' labels of the
 * table, the names of the headline numbers (short: a sweep's columns) and
 * their units. */
extern const char *const cc_substrate_names[CC_SUB_COUNT];
extern const char *const cc_substrate_labels[CC_SUB_COUNT];
extern const char *const cc_substrate_headlines[CC_SUB_COUNT];
extern const char *const cc_substrate_units[CC_SUB_COUNT];

/* What `analyze` says of a rigid substrate instead of its zeros. */
#define CC_SUBSTRATE_RIGID_NOTE "rigid substrate: the substrate is not displaced"

typedef struct cc_substrate_result {
    long n_samples;
    int rigid;                   /* every substrate_u and strain_energy is exactly 0 */
    double *window_start;        /* per sample: the first time of its window, min */
    long *window_frames;         /* per sample: the frames of its window */
    double *value[CC_SUB_COUNT]; /* per sample, NaN when its window has no cells */
    cc_stat stat[CC_SUB_COUNT];
} cc_substrate_result;

int cc_analyze_substrate(cc_h5r *r, cc_substrate_result *out, cc_error *err);
void cc_substrate_result_free(cc_substrate_result *res);

#endif
