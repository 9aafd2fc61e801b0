/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Broken on purpose (plugin-check must catch it): the speed depends on how
 * many cells are in the call, so batching changes the result. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

static int batch_dependent_create(const void *config, const cc_params *model, const cc_host *host,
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

static void batch_dependent_destroy(void *instance)
{
    free(instance);
}

static void batch_dependent_speed(void *instance, size_t n, const double *tension, double *speed)
{
    const double *v_f = instance;
    (void)tension;
    for (size_t j = 0; j < n; ++j)
        speed[j] = n > 1 ? 0.5 * *v_f : *v_f;
}

static const cc_speed_load_ops batch_dependent_ops = {.size = sizeof(cc_speed_load_ops),
                                                      .speed = batch_dependent_speed};

static const cc_plugin_descriptor batch_dependent_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SPEED_LOAD,
    .name = "batch_dependent",
    .summary = "Speed depends on the batch size",
    .create = batch_dependent_create,
    .destroy = batch_dependent_destroy,
    .ops = &batch_dependent_ops,
};

CC_PLUGIN_EXPORT(&batch_dependent_descriptor)
