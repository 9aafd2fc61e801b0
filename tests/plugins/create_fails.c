/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A test plugin whose create always fails with a message (for the host's
 * handling of a refused configuration). */
#include <stddef.h>

#include "cellclutch/cellclutch.h"

typedef struct create_fails_config {
    double limit;
} create_fails_config;

static void create_fails_speed(void *instance, size_t n, const double *tension, double *speed)
{
    (void)instance;
    (void)tension;
    for (size_t j = 0; j < n; j++)
        speed[j] = 0.0;
}

static int create_fails_create(const void *config, const cc_params *model, const cc_host *host,
                               void **instance, cc_error *err)
{
    const create_fails_config *c = config;
    (void)model;
    (void)host;
    (void)instance;
    return cc_error_set(err, "limit %g must exceed T_s", c->limit);
}

static const cc_speed_load_ops create_fails_ops = {.size = sizeof(cc_speed_load_ops),
                                                   .speed = create_fails_speed};

static const cc_param_spec create_fails_params[] = {
    {.name = "limit",
     .type = CC_PARAM_REAL,
     .offset = offsetof(create_fails_config, limit),
     .default_value = 1.0,
     .min = 0.0,
     .max = 1e300,
     .unit = "nN",
     .help = "Never enough."},
};

static const cc_plugin_descriptor create_fails_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SPEED_LOAD,
    .name = "create_fails",
    .summary = "Refuses every configuration.",
    .params = create_fails_params,
    .n_params = 1,
    .config_size = sizeof(create_fails_config),
    .create = create_fails_create,
    .ops = &create_fails_ops,
};

CC_PLUGIN_EXPORT(&create_fails_descriptor)
