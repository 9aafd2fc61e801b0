/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Broken on purpose: a division plugin whose rate calls exit(code) on its
 * call of step `at_step` (rate is called once per step, from step 0). */
#include <stddef.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

typedef struct step_exit_config {
    long at_step, code;
} step_exit_config;

typedef struct step_exit_instance {
    long at_step, code, calls;
} step_exit_instance;

static int step_exit_create(const void *config, const cc_params *model, const cc_host *host,
                            void **instance, cc_error *err)
{
    const step_exit_config *c = config;
    (void)model;
    (void)host;
    step_exit_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    *self = (step_exit_instance){.at_step = c->at_step, .code = c->code};
    *instance = self;
    return 0;
}

static void step_exit_destroy(void *instance)
{
    free(instance);
}

static void step_exit_rate(void *instance, const cc_cells_view *cells, double *rate)
{
    step_exit_instance *self = instance;
    if (self->calls++ == self->at_step) exit((int)self->code);
    for (size_t j = 0; j < cells->n; j++)
        rate[j] = 0.0;
}

static const cc_division_ops step_exit_ops = {.size = sizeof(cc_division_ops),
                                              .rate = step_exit_rate};

static const cc_param_spec step_exit_params[] = {
    {.name = "at_step",
     .type = CC_PARAM_INT,
     .offset = offsetof(step_exit_config, at_step),
     .default_value = 2,
     .min = 0,
     .max = 1e9,
     .unit = "",
     .help = "The step whose rate call exits."},
    {.name = "code",
     .type = CC_PARAM_INT,
     .offset = offsetof(step_exit_config, code),
     .default_value = 0,
     .min = 0,
     .max = 255,
     .unit = "",
     .help = "The status it exits with."},
};

static const cc_plugin_descriptor step_exit_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_DIVISION,
    .name = "step_exit",
    .summary = "Calls exit in rate at a given step",
    .params = step_exit_params,
    .n_params = 2,
    .config_size = sizeof(step_exit_config),
    .create = step_exit_create,
    .destroy = step_exit_destroy,
    .ops = &step_exit_ops,
};

CC_PLUGIN_EXPORT(&step_exit_descriptor)
