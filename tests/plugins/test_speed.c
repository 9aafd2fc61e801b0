/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A sound speed_load test plugin: f(T) = gain * max(0, v0 - T). Two
 * descriptors, so a file holding several variants can be proven; the second
 * one (test_speed_env) exists only to be found through
 * CELLCLUTCH_PLUGIN_PATH under its own file name. */
#include <stddef.h>

#include "cellclutch/cellclutch.h"

typedef struct test_speed_config {
    double gain;
    long order;
    int clamp;
} test_speed_config;

static void test_speed_speed(void *instance, size_t n, const double *tension, double *speed)
{
    const test_speed_config *c = instance;
    for (size_t j = 0; j < n; j++) {
        double v = c->gain * (5.0 - tension[j]);
        speed[j] = v > 0 || !c->clamp ? v : 0.0;
    }
}

static const cc_speed_load_ops test_speed_ops = {
    .size = sizeof(cc_speed_load_ops),
    .speed = test_speed_speed,
};

static const cc_param_spec test_speed_params[] = {
    {.name = "gain",
     .type = CC_PARAM_REAL,
     .offset = offsetof(test_speed_config, gain),
     .default_value = 1.0,
     .min = 0.0,
     .max = 10.0,
     .flags = CC_PARAM_MIN_EXCLUSIVE,
     .unit = "",
     .help = "Scale of the speed."},
    {.name = "order",
     .type = CC_PARAM_INT,
     .offset = offsetof(test_speed_config, order),
     .default_value = 0,
     .min = 0,
     .max = 4,
     .flags = CC_PARAM_OPTIONAL,
     .unit = "",
     .help = "Unused order."},
    {.name = "clamp",
     .type = CC_PARAM_BOOL,
     .offset = offsetof(test_speed_config, clamp),
     .default_value = 1,
     .min = 0,
     .max = 1,
     .unit = "",
     .help = "Clamp at zero."},
};

static const cc_plugin_descriptor test_speed_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SPEED_LOAD,
    .name = "test_speed",
    .summary = "Test speed law.",
    .params = test_speed_params,
    .n_params = sizeof test_speed_params / sizeof test_speed_params[0],
    .config_size = sizeof(test_speed_config),
    .ops = &test_speed_ops,
};

static const cc_plugin_descriptor test_speed_env_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SPEED_LOAD,
    .name = "test_speed_env",
    .summary = "Test speed law found through the plugin path.",
    .params = test_speed_params,
    .n_params = sizeof test_speed_params / sizeof test_speed_params[0],
    .config_size = sizeof(test_speed_config),
    .ops = &test_speed_ops,
};

CC_PLUGIN_EXPORT(&test_speed_descriptor, &test_speed_env_descriptor)
