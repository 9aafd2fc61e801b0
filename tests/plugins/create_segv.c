/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Broken on purpose: create writes through a null pointer (SIGSEGV). The
 * host must name the plugin, its path and the phase before the process
 * dies of the signal. */
#include <stddef.h>

#include "cellclutch/cellclutch.h"

static void create_segv_speed(void *instance, size_t n, const double *tension, double *speed)
{
    (void)instance;
    (void)tension;
    for (size_t j = 0; j < n; j++)
        speed[j] = 1.0;
}

/* Undefined behaviour on purpose: the sanitizers would report it (and exit). */
__attribute__((no_sanitize("undefined"))) static int
create_segv_create(const void *config, const cc_params *model, const cc_host *host, void **instance,
                   cc_error *err)
{
    (void)config;
    (void)model;
    (void)host;
    (void)err;
    volatile int *volatile nowhere = NULL; /* volatile: the compiler cannot see it is null */
    *nowhere = 1;
    *instance = NULL;
    return 0;
}

static const cc_speed_load_ops create_segv_ops = {.size = sizeof(cc_speed_load_ops),
                                                  .speed = create_segv_speed};

static const cc_plugin_descriptor create_segv_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SPEED_LOAD,
    .name = "create_segv",
    .summary = "Crashes in create",
    .create = create_segv_create,
    .ops = &create_segv_ops,
};

CC_PLUGIN_EXPORT(&create_segv_descriptor)
