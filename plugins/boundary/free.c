/* free: open ends, the default boundary (MODEL.md §7). Nothing meets the
 * outermost cells, so the state the host hands to init (no walls, no ring)
 * is already right and never changes: init leaves it as it is and
 * begin_step is NULL. The plugin keeps no state. */
#include <stddef.h>

#include "cellclutch/cellclutch.h"

static int free_init(void *instance, const cc_cells_view *cells, cc_boundary_state *state,
                     cc_error *err)
{
    (void)instance;
    (void)cells;
    (void)state;
    (void)err;
    return 0;
}

static const cc_boundary_ops free_ops = {
    .size = sizeof(cc_boundary_ops),
    .init = free_init,
    .begin_step = NULL, /* the boundary never changes */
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
