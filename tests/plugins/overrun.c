/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Broken on purpose (plugin-check must catch it): writes one element past
 * the n it is asked for. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

static int overrun_create(const void *config, const cc_params *model, const cc_host *host,
                          void **instance, cc_error *err)
{
    (void)config;
    (void)host;
    double *v_f = malloc(sizeof *v_f);
    if (!v_f) return cc_error_set(err, "out of memory");
    *v_f = model->v_f;
    *instance = v_f;
    return 0;
}

static void overrun_destroy(void *instance)
{
    free(instance);
}

static void overrun_speed(void *instance, size_t n, const double *tension, double *speed)
{
    const double *v_f = instance;
    (void)tension;
    for (size_t j = 0; j <= n; ++j) /* the bug: <= */
        speed[j] = *v_f;
}

static const cc_speed_load_ops overrun_ops = {.size = sizeof(cc_speed_load_ops),
                                              .speed = overrun_speed};

static const cc_plugin_descriptor overrun_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SPEED_LOAD,
    .name = "overrun",
    .summary = "Writes past the end of its output",
    .create = overrun_create,
    .destroy = overrun_destroy,
    .ops = &overrun_ops,
};

CC_PLUGIN_EXPORT(&overrun_descriptor)
