/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Broken on purpose: create calls exit(0), which without the host's guard
 * ends the run with status 0 and no output, as if it had succeeded. */
#include <stddef.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

static void create_exit_speed(void *instance, size_t n, const double *tension, double *speed)
{
    (void)instance;
    (void)tension;
    for (size_t j = 0; j < n; j++)
        speed[j] = 1.0;
}

static int create_exit_create(const void *config, const cc_params *model, const cc_host *host,
                              void **instance, cc_error *err)
{
    (void)config;
    (void)model;
    (void)host;
    (void)instance;
    (void)err;
    exit(0);
}

static const cc_speed_load_ops create_exit_ops = {.size = sizeof(cc_speed_load_ops),
                                                  .speed = create_exit_speed};

static const cc_plugin_descriptor create_exit_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SPEED_LOAD,
    .name = "create_exit",
    .summary = "Calls exit(0) in create",
    .create = create_exit_create,
    .ops = &create_exit_ops,
};

CC_PLUGIN_EXPORT(&create_exit_descriptor)
