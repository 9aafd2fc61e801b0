/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Broken on purpose: a boundary whose assemble writes through a null
 * pointer on its call number `at_call` (assemble runs in every solve), so
 * the host's last message must name assemble, an equilibrium operation
 * the core calls from its solver, not from a stage. */
#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "cellclutch/cellclutch.h"

typedef struct assemble_segv_config {
    long at_call;
} assemble_segv_config;

typedef struct assemble_segv_state {
    long calls;
} assemble_segv_state;

static void assemble_segv_describe(const void *instance, const void *state,
                                   cc_boundary_shape *shape)
{
    (void)instance;
    (void)state;
    *shape = (cc_boundary_shape){.period = NAN,
                                 .left = -HUGE_VAL,
                                 .right = HUGE_VAL,
                                 .protrude_left = -HUGE_VAL,
                                 .protrude_right = HUGE_VAL};
}

/* Undefined behaviour on purpose: the sanitizers would report it (and exit). */
__attribute__((no_sanitize("undefined"))) static void
assemble_segv_assemble(const void *instance, const void *state, const cc_cells_view *cells,
                       cc_boundary_system *system)
{
    const assemble_segv_config *c = instance;
    assemble_segv_state *s = (assemble_segv_state *)(uintptr_t)state;
    (void)cells;
    (void)system;
    if (s->calls++ == c->at_call) {
        volatile int *volatile nowhere = NULL;
        *nowhere = 1;
    }
}

static const cc_boundary_ops assemble_segv_ops = {.size = sizeof(cc_boundary_ops),
                                                  .state_size = sizeof(assemble_segv_state),
                                                  .describe = assemble_segv_describe,
                                                  .assemble = assemble_segv_assemble};

static const cc_param_spec assemble_segv_params[] = {
    {.name = "at_call",
     .type = CC_PARAM_INT,
     .offset = offsetof(assemble_segv_config, at_call),
     .default_value = 5,
     .min = 0,
     .max = 1e9,
     .unit = "",
     .help = "The assemble call that crashes (0: the first)."},
};

static const cc_plugin_descriptor assemble_segv_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_BOUNDARY,
    .name = "assemble_segv",
    .summary = "Crashes in assemble at a given call",
    .params = assemble_segv_params,
    .n_params = 1,
    .config_size = sizeof(assemble_segv_config),
    .ops = &assemble_segv_ops,
};

CC_PLUGIN_EXPORT(&assemble_segv_descriptor)
