/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Broken on purpose (plugin-check must catch it): create keeps the free
 * speed in a static variable, so the last instance made decides the speed
 * of every instance. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

static double leaky_state_v_f; /* the bug: shared by every instance */

static int leaky_state_create(const void *config, const cc_params *model, const cc_host *host,
                              void **instance, cc_error *err)
{
    (void)config;
    (void)host;
    double *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    *self = model->v_f;
    leaky_state_v_f = model->v_f;
    *instance = self;
    return 0;
}

static void leaky_state_destroy(void *instance)
{
    free(instance);
}

static void leaky_state_speed(void *instance, size_t n, const double *tension, double *speed)
{
    (void)instance;
    for (size_t j = 0; j < n; ++j)
        speed[j] = tension[j] > 0 ? 0.0 : leaky_state_v_f;
}

static const cc_speed_load_ops leaky_state_ops = {.size = sizeof(cc_speed_load_ops),
                                                  .speed = leaky_state_speed};

static const cc_plugin_descriptor leaky_state_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SPEED_LOAD,
    .name = "leaky_state",
    .summary = "Keeps its speed in a static",
    .create = leaky_state_create,
    .destroy = leaky_state_destroy,
    .ops = &leaky_state_ops,
};

CC_PLUGIN_EXPORT(&leaky_state_descriptor)
