/* template_name: a boundary plugin for cellclutch: what the ends of the
 * cluster meet (walls, a ring, nothing), described as data in a
 * cc_boundary_state that the host turns into terms of the equilibrium
 * system (MODEL.md §7). Replace this paragraph with what your boundary
 * models and cite its source.
 *
 * As written: two walls placed `gap` um beyond the ends of the initial
 * cluster, never released. To change the state during a run (release,
 * close a ring), give begin_step in the ops table and return the event it
 * caused. Edit template_name_init below.
 *
 *   build: cc -shared -fPIC $(pkg-config --cflags cellclutch) template_name.c -o template_name.so
 *   check: cellclutch plugin-check ./template_name.so
 *   use:   CELLCLUTCH_PLUGIN_PATH=$PWD cellclutch run \
 *              --set mechanisms.boundary.plugin=template_name
 *          or, in a model file:
 *              mechanisms: {boundary: {plugin: ./template_name.so}}
 *
 * The rules (cellclutch/plugin.h, kinds.h): no mutable static variables (two
 * instances and parallel samples share this code); no printf, exit or abort
 * (report failures from create through cc_error_set); operations work on
 * whole arrays, do not allocate, and write a finite value for each of the n
 * elements they are asked for. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

/* The plugin's own parameters: the host reads them from the YAML block
 * `mechanisms: {boundary: {plugin: template_name, gap: 2}}` (or
 * `--set mechanisms.boundary.gap=2`), checks them against the schema below,
 * fills in the defaults and hands this struct to create. */
typedef struct template_name_config {
    double gap; /* um */
} template_name_config;

/* One entry per parameter: the schema is the single truth about it (YAML
 * validation, `cellclutch plugins`, plugins/README.md are made from it). */
static const cc_param_spec template_name_params[] = {
    {
        .name = "gap",
        .type = CC_PARAM_REAL,
        .offset = offsetof(template_name_config, gap),
        .default_value = 0.0,
        .min = 0.0,
        .max = 1e6,
        .flags = 0,
        .unit = "um",
        .help = "Distance from each end of the initial cluster to its wall.",
    },
};

/* What the operations need, copied at create time. */
typedef struct template_name_instance {
    double gap; /* um */
} template_name_instance;

/* Called once per run sample, before the first step. Cross-field checks go
 * here: on failure return cc_error_set(err, ...) and leave *instance alone. */
static int template_name_create(const void *config, const cc_params *model, const cc_host *host,
                                void **instance, cc_error *err)
{
    const template_name_config *cfg = config;
    (void)model;
    (void)host;
    template_name_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->gap = cfg->gap;
    *instance = self;
    return 0;
}

static void template_name_destroy(void *instance)
{
    free(instance);
}

/* Called once, after the initial cells are laid out: set the initial state
 * (it arrives zeroed, circumference = NAN, wall_stiffness = k_w). */
static int template_name_init(void *instance, const cc_cells_view *cells, cc_boundary_state *state,
                              cc_error *err)
{
    const template_name_instance *self = instance;
    if (cells->n == 0) return cc_error_set(err, "no cells to put walls around");
    size_t last = cells->n - 1;
    state->wall_left = 1;
    state->wall_left_x = cells->x[0] - cells->half_length[0] - self->gap;
    state->wall_right = 1;
    state->wall_right_x = cells->x[last] + cells->half_length[last] + self->gap;
    return 0;
}

static const cc_boundary_ops template_name_ops = {
    .size = sizeof(cc_boundary_ops),
    .init = template_name_init,
    .begin_step = NULL, /* the walls never change */
};

static const cc_plugin_descriptor template_name_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_BOUNDARY,
    .name = "template_name", /* [a-z0-9_]+, the name used in YAML */
    .summary = "Fixed walls `gap` um beyond the ends of the initial cluster",
    .params = template_name_params,
    .n_params = sizeof template_name_params / sizeof template_name_params[0],
    .config_size = sizeof(template_name_config),
    .create = template_name_create,
    .destroy = template_name_destroy,
    .ops = &template_name_ops,
};

/* The one exported symbol, cc_plugin_entry. */
CC_PLUGIN_EXPORT(&template_name_descriptor)
