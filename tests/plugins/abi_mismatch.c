/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A broken test plugin: built for a future ABI (99). */
#include <stddef.h>

#include "cellclutch/cellclutch.h"

static void abi_mismatch_speed(void *instance, size_t n, const double *tension, double *speed)
{
    (void)instance;
    for (size_t j = 0; j < n; j++)
        speed[j] = tension[j] * 0.0 + 1.0;
}

static const cc_speed_load_ops abi_mismatch_ops = {.size = sizeof(cc_speed_load_ops),
                                                   .speed = abi_mismatch_speed};

static const cc_plugin_descriptor abi_mismatch_descriptor = {
    .abi_major = 99,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SPEED_LOAD,
    .name = "abi_mismatch",
    .summary = "Built for ABI 99.",
    .ops = &abi_mismatch_ops,
};

CC_PLUGIN_EXPORT(&abi_mismatch_descriptor)
