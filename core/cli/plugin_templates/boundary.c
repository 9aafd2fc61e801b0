/* SPDX-License-Identifier: GPL-3.0-or-later */
/* template_name: a boundary plugin for cellclutch: what the ends of the
 * cluster meet (walls, a ring, nothing). The plugin owns the boundary's
 * physics: it adds its own terms to the equilibrium system, gives the
 * forces on the two outer ends, and keeps what must persist in a state
 * block that the host allocates and checkpoints (kinds.h, models/MODEL.md §7).
 * Replace this paragraph with what your boundary models and cite its source.
 *
 * As written: each outer end tied by a two-sided spring of stiffness
 * `stiffness` to a post `gap` um beyond it in the initial cluster, so
 * cell 0 feels k_t (P_L - a_0) and cell N-1 k_t (P_R - b_{N-1}). The terms
 * are linear, so no contact set is needed; a one-sided contact (a wall that
 * pushes only when touched) also gives begin_solve and check_solution (see
 * plugins/boundary/wall_pair.h of the sources). To change the state during
 * a run (release, close a ring, move a post), give begin_step and return
 * the event it caused (CC_BOUNDARY_MOVED for a change without one).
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
    double gap;       /* um */
    double stiffness; /* nN/um */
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
        .unit = "um",
        .help = "Distance from each end of the initial cluster to its post.",
    },
    {
        .name = "stiffness",
        .type = CC_PARAM_REAL,
        .offset = offsetof(template_name_config, stiffness),
        .default_value = 1.0,
        .min = 0.0,
        .max = 1e6,
        .flags = CC_PARAM_MIN_EXCLUSIVE,
        .unit = "nN/um",
        .help = "Stiffness k_t of the spring from each outer end to its post.",
    },
};

/* What the operations need, copied at create time. */
typedef struct template_name_instance {
    double gap;       /* um */
    double stiffness; /* nN/um */
} template_name_instance;

/* What must persist between steps: plain data (no pointers), which the host
 * allocates zeroed, hands to every operation and saves in checkpoints. */
typedef struct template_name_state {
    double post_left, post_right; /* P_L, P_R, um */
} template_name_state;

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
    self->stiffness = cfg->stiffness;
    *instance = self;
    return 0;
}

static void template_name_destroy(void *instance)
{
    free(instance);
}

/* Called once, after the initial cells are laid out: set the initial state
 * (it arrives zeroed). */
static int template_name_init(void *instance, const cc_cells_view *cells, void *state,
                              cc_error *err)
{
    const template_name_instance *self = instance;
    template_name_state *s = state;
    if (cells->n == 0) return cc_error_set(err, "no cells to put posts beside");
    size_t last = cells->n - 1;
    s->post_left = cells->x[0] - cells->half_length[0] - self->gap;
    s->post_right = cells->x[last] + cells->half_length[last] + self->gap;
    return 0;
}

/* What the other stages see: a line (no seam), nothing stopping a front or
 * a daughter, and the largest stiffness the terms put on a row. */
static void template_name_describe(const void *instance, const void *state,
                                   cc_boundary_shape *shape)
{
    const template_name_instance *self = instance;
    (void)state;
    *shape = (cc_boundary_shape){.period = NAN,
                                 .closed = 0,
                                 .left = -HUGE_VAL,
                                 .right = HUGE_VAL,
                                 .protrude_left = -HUGE_VAL,
                                 .protrude_right = HUGE_VAL,
                                 .stiffness = self->stiffness};
}

/* Once per solve: the tethers' terms. k_t (P_L - (x_0 - L_0)) on row 0 is
 * k_t on the diagonal and k_t (P_L + L_0) on the right-hand side. */
static void template_name_assemble(const void *instance, const void *state,
                                   const cc_cells_view *cells, cc_boundary_system *sys)
{
    const template_name_instance *self = instance;
    const template_name_state *s = state;
    size_t last = sys->n - 1;
    double k = self->stiffness;
    sys->diag[0] += k;
    sys->rhs[0] += k * (s->post_left + cells->half_length[0]);
    sys->diag[last] += k;
    sys->rhs[last] += k * (s->post_right - cells->half_length[last]);
    sys->anchored = 1; /* the posts hold the cluster in place */
}

/* The forces of those terms at the current positions (tension, Eq 5). */
static void template_name_end_forces(const void *instance, const void *state,
                                     const cc_cells_view *cells, double *left, double *right)
{
    const template_name_instance *self = instance;
    const template_name_state *s = state;
    size_t last = cells->n - 1;
    *left = self->stiffness * (s->post_left - (cells->x[0] - cells->half_length[0]));
    *right = self->stiffness * (s->post_right - (cells->x[last] + cells->half_length[last]));
}

static const cc_boundary_ops template_name_ops = {
    .size = sizeof(cc_boundary_ops),
    .state_size = sizeof(template_name_state),
    .init = template_name_init,
    .begin_step = NULL, /* the posts never move */
    .describe = template_name_describe,
    .begin_solve = NULL, /* no contact set */
    .assemble = template_name_assemble,
    .check_solution = NULL, /* the terms are linear: every solution is consistent */
    .end_forces = template_name_end_forces,
};

static const cc_plugin_descriptor template_name_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_BOUNDARY,
    .name = "template_name", /* [a-z0-9_]+, the name used in YAML */
    .summary = "Outer ends tethered by springs to posts `gap` um beyond the initial cluster",
    .params = template_name_params,
    .n_params = sizeof template_name_params / sizeof template_name_params[0],
    .config_size = sizeof(template_name_config),
    .create = template_name_create,
    .destroy = template_name_destroy,
    .ops = &template_name_ops,
};

/* The one exported symbol, cc_plugin_entry. */
CC_PLUGIN_EXPORT(&template_name_descriptor)
