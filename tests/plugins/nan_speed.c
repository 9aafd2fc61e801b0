/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Broken on purpose (plugin-check must catch it): the speed is NaN under
 * any tensile load. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

typedef struct nan_speed_instance {
    double v_f;
} nan_speed_instance;

static int nan_speed_create(const void *config, const cc_params *model, const cc_host *host,
                            void **instance, cc_error *err)
{
    (void)config;
    (void)host;
    nan_speed_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->v_f = model->v_f;
    *instance = self;
    return 0;
}

static void nan_speed_destroy(void *instance)
{
    free(instance);
}

static void nan_speed_speed(void *instance, size_t n, const double *tension, double *speed)
{
    const nan_speed_instance *self = instance;
    for (size_t j = 0; j < n; ++j)
        speed[j] = tension[j] > 0 ? NAN : self->v_f;
}

static const cc_speed_load_ops nan_speed_ops = {.size = sizeof(cc_speed_load_ops),
                                                .speed = nan_speed_speed};

static const cc_plugin_descriptor nan_speed_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SPEED_LOAD,
    .name = "nan_speed",
    .summary = "NaN under load",
    .create = nan_speed_create,
    .destroy = nan_speed_destroy,
    .ops = &nan_speed_ops,
};

CC_PLUGIN_EXPORT(&nan_speed_descriptor)
