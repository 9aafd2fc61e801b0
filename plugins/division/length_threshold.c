/* SPDX-License-Identifier: GPL-3.0-or-later */
/* length_threshold: a cell divides at the rate k_div while its half-length
 * L_j is at least L_div, and never once it has contracted below L_div. It
 * couples division to the contraction cycle instead of to tension: a cell
 * divides only while nearly extended, early in its cycle (models/MODEL.md §11).
 *
 * It reads the current half-length L_j of the view: the view carries no
 * rest length of its own per cell (every cell's rest half-length is L0), so
 * a threshold on the rest length would treat every cell alike; L_j is what
 * the cycle changes, from L0 down to (1 - r_contr) L0. L_div and k_div are
 * this plugin's; L_div defaults to (1 - r_contr/2) L0, halfway down the
 * contraction, computed in create. Written against the public ABI only. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"
#include "division_warnings.h"

typedef struct length_threshold_config {
    double L_div; /* threshold half-length, um; NAN: (1 - r_contr/2) L0 */
    double k_div; /* division rate at or above L_div, 1/min */
} length_threshold_config;

static const cc_param_spec length_threshold_params[] = {
    {
        .name = "L_div",
        .type = CC_PARAM_REAL,
        .offset = offsetof(length_threshold_config, L_div),
        .min = 0.0,
        .max = HUGE_VAL,
        .flags = CC_PARAM_OPTIONAL,
        .unit = "um",
        .help = "A cell divides while its half-length L >= L_div; default (1 - r_contr/2) L0, "
                "halfway down a contraction [choice].",
    },
    {
        .name = "k_div",
        .type = CC_PARAM_REAL,
        .offset = offsetof(length_threshold_config, k_div),
        .default_value = 1.0,
        .min = 0.0,
        .max = HUGE_VAL,
        .unit = "1/min",
        .help = "Division rate of a cell whose half-length is at least L_div.",
    },
};

typedef struct length_threshold_instance {
    double L_div, k_div;
} length_threshold_instance;

static int length_threshold_create(const void *config, const cc_params *model, const cc_host *host,
                                   void **instance, cc_error *err)
{
    const length_threshold_config *cfg = config;
    double floor_L = (1 - model->r_contr) * model->L0;
    double L_div = isnan(cfg->L_div) ? (1 - 0.5 * model->r_contr) * model->L0 : cfg->L_div;
    length_threshold_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    *self = (length_threshold_instance){.L_div = L_div, .k_div = cfg->k_div};
    char text[256];
    if (L_div > model->L0) {
        snprintf(text, sizeof text,
                 "L_div = %g um exceeds the rest half-length L0 = %g um: no cell gets there, so "
                 "none divides",
                 L_div, model->L0);
        division_warn(host, "L_div", text);
    } else if (L_div <= floor_L) {
        snprintf(text, sizeof text,
                 "L_div = %g um is at or below the floor (1 - r_contr) L0 = %g um: every cell "
                 "divides at k_div whatever its length",
                 L_div, floor_L);
        division_warn(host, "L_div", text);
    }
    division_warn_rate(host, cfg->k_div);
    *instance = self;
    return 0;
}

static void length_threshold_destroy(void *instance)
{
    free(instance);
}

/* rate_j = k_div if L_j >= L_div, else 0 (a NaN length never divides). */
static void length_threshold_rate(void *instance, const cc_cells_view *cells, double *rate)
{
    const length_threshold_instance *self = instance;
    for (size_t j = 0; j < cells->n; ++j)
        rate[j] = cells->half_length[j] >= self->L_div ? self->k_div : 0.0;
}

static const cc_division_ops length_threshold_ops = {
    .size = sizeof(cc_division_ops),
    .rate = length_threshold_rate,
};

static const cc_plugin_descriptor length_threshold_descriptor = {
    .size = sizeof(cc_plugin_descriptor),
    .abi_major = CC_ABI_MAJOR,
    .kind = CC_KIND_DIVISION,
    .name = "length_threshold",
    .summary = "A cell divides at rate k_div while its half-length L >= L_div",
    .params = length_threshold_params,
    .n_params = sizeof length_threshold_params / sizeof length_threshold_params[0],
    .config_size = sizeof(length_threshold_config),
    .create = length_threshold_create,
    .destroy = length_threshold_destroy,
    .ops = &length_threshold_ops,
};

CC_PLUGIN_EXPORT(&length_threshold_descriptor)
