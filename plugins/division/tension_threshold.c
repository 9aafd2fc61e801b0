/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tension_threshold: the paper's division rule (Deng et al. 2021). A cell
 * whose midpoint tension has reached the threshold T_div divides at the rate
 * k_div; below it, never. The host draws the events with the run's
 * probability form (the paper's dt k_div) and places the daughters
 * (models/MODEL.md §6 stage 5). T_div and k_div are this plugin's parameters;
 * T_div defaults to 0.99 T_s (Table 1), computed in create. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"
#include "division_warnings.h"

typedef struct tension_threshold_config {
    double T_div; /* division threshold tension, nN; NAN: 0.99 T_s */
    double k_div; /* division rate at or above T_div, 1/min */
} tension_threshold_config;

static const cc_param_spec tension_threshold_params[] = {
    {
        .name = "T_div",
        .type = CC_PARAM_REAL,
        .offset = offsetof(tension_threshold_config, T_div),
        .min = 0.0,
        .max = HUGE_VAL,
        .flags = CC_PARAM_OPTIONAL | CC_PARAM_MIN_EXCLUSIVE,
        .unit = "nN",
        .help = "Division threshold tension; default 0.99 T_s (Table 1).",
    },
    {
        .name = "k_div",
        .type = CC_PARAM_REAL,
        .offset = offsetof(tension_threshold_config, k_div),
        .default_value = 1.0,
        .min = 0.0,
        .max = HUGE_VAL,
        .unit = "1/min",
        .help = "Division rate of a cell whose tension is at least T_div.",
    },
};

typedef struct tension_threshold_instance {
    double T_div, k_div;
} tension_threshold_instance;

static int tension_threshold_create(const void *config, const cc_params *model, const cc_host *host,
                                    void **instance, cc_error *err)
{
    const tension_threshold_config *cfg = config;
    double T_div = isnan(cfg->T_div) ? 0.99 * model->T_s : cfg->T_div; /* models/MODEL.md §9 */
    if (!(T_div > 0)) return cc_error_set(err, "T_div must be > 0 (got %g)", T_div);
    tension_threshold_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    *self = (tension_threshold_instance){.T_div = T_div, .k_div = cfg->k_div};
    char text[256];
    if (T_div > model->T_s) {
        snprintf(text, sizeof text,
                 "T_div = %g nN exceeds the stall tension T_s = %g nN: tension rarely gets "
                 "there, so cells will seldom divide",
                 T_div, model->T_s);
        division_warn(host, "T_div", text);
    }
    division_warn_rate(host, cfg->k_div);
    *instance = self;
    return 0;
}

static void tension_threshold_destroy(void *instance)
{
    free(instance);
}

/* rate_j = k_div if T_j >= T_div, else 0. */
static void tension_threshold_rate(void *instance, const cc_cells_view *cells, double *rate)
{
    const tension_threshold_instance *self = instance;
    for (size_t j = 0; j < cells->n; ++j)
        rate[j] = cells->tension[j] >= self->T_div ? self->k_div : 0.0;
}

static const cc_division_ops tension_threshold_ops = {
    .size = sizeof(cc_division_ops),
    .rate = tension_threshold_rate,
};

static const cc_plugin_descriptor tension_threshold_descriptor = {
    .size = sizeof(cc_plugin_descriptor),
    .abi_major = CC_ABI_MAJOR,
    .kind = CC_KIND_DIVISION,
    .name = "tension_threshold",
    .summary = "A cell divides at rate k_div once its tension T >= T_div",
    .params = tension_threshold_params,
    .n_params = sizeof tension_threshold_params / sizeof tension_threshold_params[0],
    .config_size = sizeof(tension_threshold_config),
    .create = tension_threshold_create,
    .destroy = tension_threshold_destroy,
    .ops = &tension_threshold_ops,
};

CC_PLUGIN_EXPORT(&tension_threshold_descriptor)
