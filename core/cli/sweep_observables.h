/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The observables of a sweep's summary (summary_json.h), read back from
 * the sweep file by analyze's code (overview.h) for `sweep` and `merge`:
 * the run and io rooms cannot use the analysis room, the command line can,
 * and so a summary's observables are those `analyze OUT.h5 --what
 * overview` prints. */
#ifndef CC_SWEEP_OBSERVABLES_H
#define CC_SWEEP_OBSERVABLES_H

#include <stddef.h>

#include "summary_json.h"

/* The observables of the n_points points of the sweep file at h5_path:
 * values[p] (malloc'd, samples x obs->n, sample by sample) and obs; on a
 * failure every values[p] is NULL and obs->note says why. */
void cc_sweep_observe(const char *h5_path, size_t n_points, double **values,
                      cc_summary_observables *obs);

#endif
