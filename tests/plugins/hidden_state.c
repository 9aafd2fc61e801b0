/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Broken on purpose (plugin-check must catch it): each call slows the next,
 * through a counter in the instance. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

typedef struct hidden_state_instance {
    double v_f;
    long calls;
} hidden_state_instance;

static int hidden_state_create(const void *config, const cc_params *model, const cc_host *host,
                               void **instance, cc_error *err)
{
    (void)config;
    (void)host;
    hidden_state_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->v_f = model->v_f;
    self->calls = 0;
    *instance = self;
    return 0;
}

static void hidden_state_destroy(void *instance)
{
    free(instance);
}

static void hidden_state_speed(void *instance, size_t n, const double *tension, double *speed)
{
    hidden_state_instance *self = instance;
    (void)tension;
    self->calls++;
    for (size_t j = 0; j < n; ++j)
        speed[j] = self->v_f / (double)self->calls;
}

static const cc_speed_load_ops hidden_state_ops = {.size = sizeof(cc_speed_load_ops),
                                                   .speed = hidden_state_speed};

static const cc_plugin_descriptor hidden_state_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SPEED_LOAD,
    .name = "hidden_state",
    .summary = "Remembers how often it was called",
    .create = hidden_state_create,
    .destroy = hidden_state_destroy,
    .ops = &hidden_state_ops,
};

CC_PLUGIN_EXPORT(&hidden_state_descriptor)
