/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Broken on purpose: speed writes through a null pointer on its call of
 * step `at_step` (speed is called once per step, from step 0), so the
 * host's message must name that step. */
#include <stddef.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

typedef struct step_segv_config {
    long at_step;
} step_segv_config;

typedef struct step_segv_instance {
    long at_step, calls;
} step_segv_instance;

static int step_segv_create(const void *config, const cc_params *model, const cc_host *host,
                            void **instance, cc_error *err)
{
    (void)model;
    (void)host;
    step_segv_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->at_step = ((const step_segv_config *)config)->at_step;
    self->calls = 0;
    *instance = self;
    return 0;
}

static void step_segv_destroy(void *instance)
{
    free(instance);
}

/* Undefined behaviour on purpose: the sanitizers would report it (and exit). */
__attribute__((no_sanitize("undefined"))) static void
step_segv_speed(void *instance, size_t n, const double *tension, double *speed)
{
    step_segv_instance *self = instance;
    (void)tension;
    if (self->calls++ == self->at_step) {
        volatile int *volatile nowhere = NULL;
        *nowhere = 1;
    }
    for (size_t j = 0; j < n; j++)
        speed[j] = 1.0;
}

static const cc_speed_load_ops step_segv_ops = {.size = sizeof(cc_speed_load_ops),
                                                .speed = step_segv_speed};

static const cc_param_spec step_segv_params[] = {
    {.name = "at_step",
     .type = CC_PARAM_INT,
     .offset = offsetof(step_segv_config, at_step),
     .default_value = 3,
     .min = 0,
     .max = 1e9,
     .unit = "",
     .help = "The step whose speed call crashes."},
};

static const cc_plugin_descriptor step_segv_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SPEED_LOAD,
    .name = "step_segv",
    .summary = "Crashes in speed at a given step",
    .params = step_segv_params,
    .n_params = 1,
    .config_size = sizeof(step_segv_config),
    .create = step_segv_create,
    .destroy = step_segv_destroy,
    .ops = &step_segv_ops,
};

CC_PLUGIN_EXPORT(&step_segv_descriptor)
