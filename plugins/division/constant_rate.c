/* SPDX-License-Identifier: GPL-3.0-or-later */
/* constant_rate: every cell divides at the same rate k_div, whatever its
 * tension. A control for the paper's tension-triggered division: it keeps the
 * mean growth rate but removes the coupling of division to mechanics. k_div
 * is this plugin's parameter; the config is the instance. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>

#include "cellclutch/cellclutch.h"
#include "division_warnings.h"

typedef struct constant_rate_config {
    double k_div; /* division rate of every cell, 1/min */
} constant_rate_config;

static const cc_param_spec constant_rate_params[] = {
    {
        .name = "k_div",
        .type = CC_PARAM_REAL,
        .offset = offsetof(constant_rate_config, k_div),
        .default_value = 1.0,
        .min = 0.0,
        .max = HUGE_VAL,
        .unit = "1/min",
        .help = "Division rate of every cell.",
    },
};

/* The config is the instance; create only warns. */
static int constant_rate_create(const void *config, const cc_params *model, const cc_host *host,
                                void **instance, cc_error *err)
{
    const constant_rate_config *cfg = config;
    (void)model;
    (void)err;
    division_warn_rate(host, cfg->k_div);
    *instance = (void *)cfg;
    return 0;
}

/* rate_j = k_div for every cell. */
static void constant_rate_rate(void *instance, const cc_cells_view *cells, double *rate)
{
    const constant_rate_config *self = instance;
    for (size_t j = 0; j < cells->n; ++j)
        rate[j] = self->k_div;
}

static const cc_division_ops constant_rate_ops = {
    .size = sizeof(cc_division_ops),
    .rate = constant_rate_rate,
};

static const cc_plugin_descriptor constant_rate_descriptor = {
    .size = sizeof(cc_plugin_descriptor),
    .abi_major = CC_ABI_MAJOR,
    .kind = CC_KIND_DIVISION,
    .name = "constant_rate",
    .summary = "Every cell divides at rate k_div, independent of tension (control)",
    .params = constant_rate_params,
    .n_params = sizeof constant_rate_params / sizeof constant_rate_params[0],
    .config_size = sizeof(constant_rate_config),
    .create = constant_rate_create,
    .destroy = NULL,
    .ops = &constant_rate_ops,
};

CC_PLUGIN_EXPORT(&constant_rate_descriptor)
