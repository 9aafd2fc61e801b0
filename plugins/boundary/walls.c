/* SPDX-License-Identifier: GPL-3.0-or-later */
/* walls: pre-confinement between two one-sided harmonic walls of stiffness
 * k_w (models/MODEL.md §2, §7; the paper's Fig 4). The left wall at W_L pushes cell
 * 0 by k_w max(0, W_L - a_0), the right wall at W_R pushes cell N-1 by
 * -k_w max(0, b_{N-1} - W_R) (wall_pair.h). Unless given, each wall starts
 * touching the outer end of the cluster at t = 0; both walls go at the
 * start of step `release_step`, or never. The instance is read-only after
 * create: whether the walls are still there, and which touch, is in the
 * state block the host keeps. */
#include <math.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"
#include "wall_pair.h"

typedef struct walls_config {
    double left;       /* W_L, um; NAN: a_0 at t = 0 */
    double right;      /* W_R, um; NAN: b_{N-1} at t = 0 */
    long release_step; /* CC_PARAM_UNSET_INT: never */
    double k_w;        /* nN/um */
} walls_config;

static const cc_param_spec walls_params[] = {
    {
        .name = "left",
        .type = CC_PARAM_REAL,
        .offset = offsetof(walls_config, left),
        .default_value = NAN,
        .min = -HUGE_VAL,
        .max = HUGE_VAL,
        .flags = CC_PARAM_OPTIONAL | CC_PARAM_MIN_EXCLUSIVE | CC_PARAM_MAX_EXCLUSIVE,
        .unit = "um",
        .help = "Position W_L of the left wall; unset: touching the left end a_0 of cell 0 at "
                "t = 0. A wall inside the cluster compresses it.",
    },
    {
        .name = "right",
        .type = CC_PARAM_REAL,
        .offset = offsetof(walls_config, right),
        .default_value = NAN,
        .min = -HUGE_VAL,
        .max = HUGE_VAL,
        .flags = CC_PARAM_OPTIONAL | CC_PARAM_MIN_EXCLUSIVE | CC_PARAM_MAX_EXCLUSIVE,
        .unit = "um",
        .help = "Position W_R of the right wall (> left); unset: touching the right end b_{N-1} "
                "of the last cell at t = 0. A wall inside the cluster compresses it.",
    },
    {
        .name = "release_step",
        .type = CC_PARAM_INT,
        .offset = offsetof(walls_config, release_step),
        .default_value = 0,
        .min = 0,
        .max = HUGE_VAL,
        .flags = CC_PARAM_OPTIONAL,
        .unit = "",
        .help = "Both walls are removed at the start of this step (counting from 0); unset: "
                "never.",
    },
    {
        .name = "k_w",
        .type = CC_PARAM_REAL,
        .offset = offsetof(walls_config, k_w),
        .default_value = 10,
        .min = 0,
        .max = HUGE_VAL,
        .flags = CC_PARAM_MIN_EXCLUSIVE | CC_PARAM_MAX_EXCLUSIVE,
        .unit = "nN/um",
        .help = "Wall stiffness k_w [choice: the paper gives none]; a protruding front goes "
                "F_hs / k_w deep into a wall.",
    },
};

typedef struct walls_instance {
    double left, right; /* NAN: from the cells at init */
    long release_step;  /* CC_PARAM_UNSET_INT: never */
    wall_pair_physics physics;
} walls_instance;

_Static_assert(sizeof(wall_pair_state) <= CC_BOUNDARY_STATE_MAX, "the state block is too big");

static int walls_create(const void *config, const cc_params *model, const cc_host *host,
                        void **instance, cc_error *err)
{
    const walls_config *cfg = config;
    if (!model) return cc_error_set(err, "no model parameters given");
    if (!(isfinite(cfg->k_w) && cfg->k_w > 0))
        return cc_error_set(err, "`k_w` must be finite and > 0 (got %g)", cfg->k_w);
    if (!isnan(cfg->left) && !isnan(cfg->right) && !(cfg->left < cfg->right))
        return cc_error_set(err, "`left` (%g um) must be < `right` (%g um)", cfg->left, cfg->right);
    walls_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->left = cfg->left;
    self->right = cfg->right;
    self->release_step = cfg->release_step;
    self->physics = (wall_pair_physics){.k_w = cfg->k_w, .F_hs = model->F_hs};
    wall_pair_warn_soft(&self->physics, model, host);
    *instance = self;
    return 0;
}

static void walls_destroy(void *instance)
{
    free(instance);
}

static int walls_init(void *instance, const cc_cells_view *cells, void *state, cc_error *err)
{
    const walls_instance *self = instance;
    return wall_pair_place(state, cells, self->left, self->right, err);
}

/* The walls go at the start of step release_step (once: the state says
 * whether they are still there). */
static cc_boundary_event walls_begin_step(void *instance, const cc_cells_view *cells, void *state)
{
    const walls_instance *self = instance;
    wall_pair_state *s = state;
    if (self->release_step == CC_PARAM_UNSET_INT) return CC_BOUNDARY_NONE;
    if (cells->step < self->release_step) return CC_BOUNDARY_NONE;
    if (!s->present) return CC_BOUNDARY_NONE;
    s->present = 0;
    return CC_BOUNDARY_WALLS_RELEASED;
}

static void walls_describe(const void *instance, const void *state, cc_boundary_shape *shape)
{
    const walls_instance *self = instance;
    wall_pair_describe(&self->physics, state, shape);
}

static void walls_begin_solve(const void *instance, void *state, const cc_cells_view *cells)
{
    const walls_instance *self = instance;
    wall_pair_begin_solve(&self->physics, state, cells);
}

static void walls_assemble(const void *instance, const void *state, const cc_cells_view *cells,
                           cc_boundary_system *sys)
{
    const walls_instance *self = instance;
    wall_pair_assemble(&self->physics, state, cells, sys);
}

static cc_boundary_contacts walls_check_solution(const void *instance, void *state,
                                                 const cc_cells_view *cells, const double *x)
{
    (void)instance;
    return wall_pair_check(state, cells, x);
}

static void walls_end_forces(const void *instance, const void *state, const cc_cells_view *cells,
                             double *left, double *right)
{
    const walls_instance *self = instance;
    wall_pair_forces(&self->physics, state, cells, cells->x, left, right);
}

static const cc_boundary_ops walls_ops = {
    .size = sizeof(cc_boundary_ops),
    .state_size = sizeof(wall_pair_state),
    .init = walls_init,
    .begin_step = walls_begin_step,
    .describe = walls_describe,
    .begin_solve = walls_begin_solve,
    .assemble = walls_assemble,
    .check_solution = walls_check_solution,
    .end_forces = walls_end_forces,
};

static const cc_plugin_descriptor walls_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_BOUNDARY,
    .name = "walls",
    .summary = "One-sided harmonic walls of stiffness k_w, removed at release_step",
    .params = walls_params,
    .n_params = sizeof walls_params / sizeof walls_params[0],
    .config_size = sizeof(walls_config),
    .create = walls_create,
    .destroy = walls_destroy,
    .ops = &walls_ops,
};

CC_PLUGIN_EXPORT(&walls_descriptor)
