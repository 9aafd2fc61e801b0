/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A sweep's observables from its file (sweep_observables.h). */
#include "sweep_observables.h"

#include <stdio.h>
#include <stdlib.h>

#include "h5_read.h"
#include "overview.h"

void cc_sweep_observe(const char *h5_path, size_t n_points, double **values,
                      cc_summary_observables *obs)
{
    *obs = (cc_summary_observables){.transient = 10, .static_speed = 0.5};
    cc_error err = {{0}};
    for (size_t p = 0; p < n_points; p++) {
        cc_h5r *h = cc_h5r_open_point(h5_path, (long)p, 0, &err);
        cc_overview_result res;
        int rc = h ? cc_analyze_overview(h, obs->transient, obs->static_speed, &res, &err) : -1;
        cc_h5r_close(h);
        if (rc == 0)
            values[p] =
                malloc((size_t)(res.n_samples ? res.n_samples : 1) * CC_OV_COUNT * sizeof(double));
        if (rc != 0 || !values[p]) {
            if (rc == 0) cc_overview_result_free(&res);
            static char note[sizeof err.message + 64];
            snprintf(note, sizeof note, "not computed: %s", rc ? err.message : "out of memory");
            obs->note = note;
            for (size_t q = 0; q <= p; q++) {
                free(values[q]);
                values[q] = NULL;
            }
            return;
        }
        for (long k = 0; k < res.n_samples; k++)
            for (int q = 0; q < CC_OV_COUNT; q++)
                values[p][(size_t)k * CC_OV_COUNT + (size_t)q] = res.value[q][k];
        cc_overview_result_free(&res);
    }
    obs->names = cc_overview_names;
    obs->n = CC_OV_COUNT;
}
