/* SPDX-License-Identifier: GPL-3.0-or-later */
/* free: open ends, the default boundary (models/MODEL.md §7). Nothing meets the
 * outermost cells: the plugin adds no term to the equilibrium system and
 * no end force, its shape is a line with nothing at the ends, and it never
 * changes (begin_step is NULL). It keeps no state. */
#include <math.h>
#include <stddef.h>

#include "cellclutch/cellclutch.h"

static int free_init(void *instance, const cc_cells_view *cells, void *state, cc_error *err)
{
    (void)instance;
    (void)cells;
    (void)state;
    (void)err;
    return 0;
}

static void free_describe(const void *instance, const void *state, cc_boundary_shape *shape)
{
    (void)instance;
    (void)state;
    *shape = (cc_boundary_shape){.period = NAN,
                                 .closed = 0,
                                 .left = -HUGE_VAL,
                                 .right = HUGE_VAL,
                                 .protrude_left = -HUGE_VAL,
                                 .protrude_right = HUGE_VAL,
                                 .stiffness = 0};
}

static const cc_boundary_ops free_ops = {
    .size = sizeof(cc_boundary_ops),
    .state_size = 0,
    .init = free_init,
    .begin_step = NULL, /* the boundary never changes */
    .describe = free_describe,
    /* no terms, no contact set, no end forces */
};

static const cc_plugin_descriptor free_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_BOUNDARY,
    .name = "free",
    .summary = "Open ends: nothing acts on the outermost cells",
    .params = NULL,
    .n_params = 0,
    .config_size = 0,
    .create = NULL,
    .destroy = NULL,
    .ops = &free_ops,
};

CC_PLUGIN_EXPORT(&free_descriptor)
