/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A broken test plugin: the default of `gain` lies outside its range. */
#include <stddef.h>

#include "cellclutch/cellclutch.h"

typedef struct bad_schema_config {
    double gain;
} bad_schema_config;

static void bad_schema_speed(void *instance, size_t n, const double *tension, double *speed)
{
    (void)instance;
    (void)tension;
    for (size_t j = 0; j < n; j++)
        speed[j] = 1.0;
}

static const cc_speed_load_ops bad_schema_ops = {.size = sizeof(cc_speed_load_ops),
                                                 .speed = bad_schema_speed};

static const cc_param_spec bad_schema_params[] = {
    {.name = "gain",
     .type = CC_PARAM_REAL,
     .offset = offsetof(bad_schema_config, gain),
     .default_value = 20.0,
     .min = 0.0,
     .max = 10.0,
     .unit = "",
     .help = "Out of range."},
};

static const cc_plugin_descriptor bad_schema_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SPEED_LOAD,
    .name = "bad_schema",
    .summary = "Default outside its range.",
    .params = bad_schema_params,
    .n_params = 1,
    .config_size = sizeof(bad_schema_config),
    .ops = &bad_schema_ops,
};

CC_PLUGIN_EXPORT(&bad_schema_descriptor)
