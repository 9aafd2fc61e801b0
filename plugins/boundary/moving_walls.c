/* SPDX-License-Identifier: GPL-3.0-or-later */
/* moving_walls: two one-sided harmonic walls of stiffness k_w (as `walls`,
 * models/MODEL.md §7) that move at set speeds: compression (walls approaching)
 * or expansion (receding) experiments, optionally followed by a release.
 * Each wall starts at its given place (unset: touching that end of the
 * initial cluster), stands still until the start of step `start_step`,
 * then moves at its speed, v_L for the left wall and v_R for the right
 * (um/min, > 0 towards +x), so at the start of step s >= start_step it
 * stands at W(0) + v (s - start_step) dt. Both walls go at the start of
 * step `release_step`, or never. With both speeds 0 it is `walls`, byte for
 * byte (a wall that does not move causes no new equilibrium). The instance is read-only after
 * create; where the walls stand, and which touch, is in the state block the host keeps. */
#include <math.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"
#include "wall_pair.h"

typedef struct moving_walls_config {
    double left;       /* W_L(0), um; NAN: a_0 at t = 0 */
    double right;      /* W_R(0), um; NAN: b_{N-1} at t = 0 */
    double left_speed; /* v_L, um/min */
    double right_speed;
    long start_step;
    long release_step; /* CC_PARAM_UNSET_INT: never */
    double k_w;        /* nN/um */
} moving_walls_config;

static const cc_param_spec moving_walls_params[] = {
    {
        .name = "left",
        .type = CC_PARAM_REAL,
        .offset = offsetof(moving_walls_config, left),
        .default_value = NAN,
        .min = -HUGE_VAL,
        .max = HUGE_VAL,
        .flags = CC_PARAM_OPTIONAL | CC_PARAM_MIN_EXCLUSIVE | CC_PARAM_MAX_EXCLUSIVE,
        .unit = "um",
        .help = "Starting position W_L of the left wall; unset: touching the left end a_0 of "
                "cell 0 at t = 0.",
    },
    {
        .name = "right",
        .type = CC_PARAM_REAL,
        .offset = offsetof(moving_walls_config, right),
        .default_value = NAN,
        .min = -HUGE_VAL,
        .max = HUGE_VAL,
        .flags = CC_PARAM_OPTIONAL | CC_PARAM_MIN_EXCLUSIVE | CC_PARAM_MAX_EXCLUSIVE,
        .unit = "um",
        .help = "Starting position W_R of the right wall (> left); unset: touching the right "
                "end b_{N-1} of the last cell at t = 0.",
    },
    {
        .name = "left_speed",
        .type = CC_PARAM_REAL,
        .offset = offsetof(moving_walls_config, left_speed),
        .default_value = 0,
        .min = -1e6,
        .max = 1e6,
        .flags = 0,
        .unit = "um/min",
        .help = "Velocity of the left wall from start_step on (> 0: towards +x, inwards).",
    },
    {
        .name = "right_speed",
        .type = CC_PARAM_REAL,
        .offset = offsetof(moving_walls_config, right_speed),
        .default_value = 0,
        .min = -1e6,
        .max = 1e6,
        .flags = 0,
        .unit = "um/min",
        .help = "Velocity of the right wall from start_step on (< 0: towards -x, inwards).",
    },
    {
        .name = "start_step",
        .type = CC_PARAM_INT,
        .offset = offsetof(moving_walls_config, start_step),
        .default_value = 0,
        .min = 0,
        .max = HUGE_VAL,
        .flags = 0,
        .unit = "",
        .help = "The walls stand still until the start of this step, then move.",
    },
    {
        .name = "release_step",
        .type = CC_PARAM_INT,
        .offset = offsetof(moving_walls_config, release_step),
        .default_value = 0,
        .min = 0,
        .max = HUGE_VAL,
        .flags = CC_PARAM_OPTIONAL,
        .unit = "",
        .help = "Both walls are removed at the start of this step; unset: never.",
    },
    {
        .name = "k_w",
        .type = CC_PARAM_REAL,
        .offset = offsetof(moving_walls_config, k_w),
        .default_value = 10,
        .min = 0,
        .max = HUGE_VAL,
        .flags = CC_PARAM_MIN_EXCLUSIVE | CC_PARAM_MAX_EXCLUSIVE,
        .unit = "nN/um",
        .help = "Wall stiffness k_w; a protruding front goes F_hs / k_w deep into a wall.",
    },
};

typedef struct moving_walls_instance {
    double left, right; /* NAN: from the cells at init */
    double left_speed, right_speed;
    long start_step;
    long release_step; /* CC_PARAM_UNSET_INT: never */
    wall_pair_physics physics;
} moving_walls_instance;

/* The walls' places at the start of step 0 (the state's), kept beside the
 * shared wall state so that each later place is computed from them, not
 * summed step by step. */
typedef struct moving_walls_state {
    wall_pair_state walls;
    double left0, right0;
} moving_walls_state;

_Static_assert(sizeof(moving_walls_state) <= CC_BOUNDARY_STATE_MAX, "the state block is too big");

static int moving_walls_create(const void *config, const cc_params *model, const cc_host *host,
                               void **instance, cc_error *err)
{
    const moving_walls_config *cfg = config;
    if (!model) return cc_error_set(err, "no model parameters given");
    if (!(isfinite(cfg->k_w) && cfg->k_w > 0))
        return cc_error_set(err, "`k_w` must be finite and > 0 (got %g)", cfg->k_w);
    if (!isnan(cfg->left) && !isnan(cfg->right) && !(cfg->left < cfg->right))
        return cc_error_set(err, "`left` (%g um) must be < `right` (%g um)", cfg->left, cfg->right);
    if (cfg->release_step != CC_PARAM_UNSET_INT && cfg->release_step < cfg->start_step)
        return cc_error_set(err, "`release_step` (%ld) must be >= `start_step` (%ld)",
                            cfg->release_step, cfg->start_step);
    moving_walls_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->left = cfg->left;
    self->right = cfg->right;
    self->left_speed = cfg->left_speed;
    self->right_speed = cfg->right_speed;
    self->start_step = cfg->start_step;
    self->release_step = cfg->release_step;
    self->physics = (wall_pair_physics){.k_w = cfg->k_w, .F_hs = model->F_hs};
    wall_pair_warn_soft(&self->physics, model, host);
    *instance = self;
    return 0;
}

static void moving_walls_destroy(void *instance)
{
    free(instance);
}

static int moving_walls_init(void *instance, const cc_cells_view *cells, void *state, cc_error *err)
{
    const moving_walls_instance *self = instance;
    moving_walls_state *s = state;
    if (wall_pair_place(&s->walls, cells, self->left, self->right, err) != 0) return -1;
    s->left0 = s->walls.left_x;
    s->right0 = s->walls.right_x;
    return 0;
}

/* At the start of each step: the walls' places, then the release. Walls
 * that would cross stop where they meet. */
static cc_boundary_event moving_walls_begin_step(void *instance, const cc_cells_view *cells,
                                                 void *state)
{
    const moving_walls_instance *self = instance;
    moving_walls_state *s = state;
    if (!s->walls.present) return CC_BOUNDARY_NONE;
    if (self->release_step != CC_PARAM_UNSET_INT && cells->step >= self->release_step) {
        s->walls.present = 0;
        return CC_BOUNDARY_WALLS_RELEASED;
    }
    if (cells->step <= self->start_step) return CC_BOUNDARY_NONE;
    double moving = (double)(cells->step - self->start_step) * cells->dt; /* min */
    double left = s->left0 + self->left_speed * moving;
    double right = s->right0 + self->right_speed * moving;
    if (left > right) left = right = 0.5 * (left + right);
    if (left == s->walls.left_x && right == s->walls.right_x) return CC_BOUNDARY_NONE;
    s->walls.left_x = left;
    s->walls.right_x = right;
    return CC_BOUNDARY_MOVED;
}

static void moving_walls_describe(const void *instance, const void *state, cc_boundary_shape *shape)
{
    const moving_walls_instance *self = instance;
    const moving_walls_state *s = state;
    wall_pair_describe(&self->physics, &s->walls, shape);
}

static void moving_walls_begin_solve(const void *instance, void *state, const cc_cells_view *cells)
{
    const moving_walls_instance *self = instance;
    moving_walls_state *s = state;
    wall_pair_begin_solve(&self->physics, &s->walls, cells);
}

static void moving_walls_assemble(const void *instance, const void *state,
                                  const cc_cells_view *cells, cc_boundary_system *sys)
{
    const moving_walls_instance *self = instance;
    const moving_walls_state *s = state;
    wall_pair_assemble(&self->physics, &s->walls, cells, sys);
}

static cc_boundary_contacts moving_walls_check_solution(const void *instance, void *state,
                                                        const cc_cells_view *cells, const double *x)
{
    moving_walls_state *s = state;
    (void)instance;
    return wall_pair_check(&s->walls, cells, x);
}

static void moving_walls_end_forces(const void *instance, const void *state,
                                    const cc_cells_view *cells, double *left, double *right)
{
    const moving_walls_instance *self = instance;
    const moving_walls_state *s = state;
    wall_pair_forces(&self->physics, &s->walls, cells, cells->x, left, right);
}

static const cc_boundary_ops moving_walls_ops = {
    .size = sizeof(cc_boundary_ops),
    .state_size = sizeof(moving_walls_state),
    .init = moving_walls_init,
    .begin_step = moving_walls_begin_step,
    .describe = moving_walls_describe,
    .begin_solve = moving_walls_begin_solve,
    .assemble = moving_walls_assemble,
    .check_solution = moving_walls_check_solution,
    .end_forces = moving_walls_end_forces,
};

static const cc_plugin_descriptor moving_walls_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_BOUNDARY,
    .name = "moving_walls",
    .summary = "Harmonic walls of stiffness k_w moving at set speeds from start_step, removed at "
               "release_step",
    .params = moving_walls_params,
    .n_params = sizeof moving_walls_params / sizeof moving_walls_params[0],
    .config_size = sizeof(moving_walls_config),
    .create = moving_walls_create,
    .destroy = moving_walls_destroy,
    .ops = &moving_walls_ops,
};

CC_PLUGIN_EXPORT(&moving_walls_descriptor)
