/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Two one-sided harmonic walls (models/MODEL.md §2, §7), shared by the `walls` and
 * `moving_walls` plugins: their state block, their terms of the equilibrium
 * system, their contact set, forces and limits. The left wall at W_L pushes
 * cell 0 by k_w max(0, W_L - a_0), the right wall at W_R pushes cell N-1 by
 * -k_w max(0, b_{N-1} - W_R); a wall acts only while touched, so which walls
 * touch at equilibrium is an active set (the energy is convex: one of the at
 * most four sets is consistent). */
#ifndef CC_PLUGIN_WALL_PAIR_H
#define CC_PLUGIN_WALL_PAIR_H

#include <float.h>
#include <math.h>
#include <stdio.h>

#include "cellclutch/cellclutch.h"

/* Relative rounding allowance of the contact test. */
#define WALL_CONTACT_SLACK (64 * DBL_EPSILON)

/* The state block the host keeps (kinds.h). */
typedef struct wall_pair_state {
    int present;           /* 1 until the walls are released */
    double left_x;         /* W_L, um */
    double right_x;        /* W_R, um */
    int contact_left;      /* the contact set of the current solve */
    int contact_right;     /* the contact set of the current solve */
    int guess_left;        /* the contacts before the solve */
    int guess_right;       /* the contacts before the solve */
    int tried;             /* contact sets solved so far in this equilibrium */
    int best_left;         /* the least inconsistent set so far */
    int best_right;        /* the least inconsistent set so far */
    double best_violation; /* its violation, um */
} wall_pair_state;

/* What the walls' terms need from the model. */
typedef struct wall_pair_physics {
    double k_w;  /* wall stiffness, nN/um */
    double F_hs; /* head-stop force, nN: a front stops F_hs / k_w deep in a wall */
} wall_pair_physics;

/* Warn (from create) when the walls are soft: a protruding head stops only
 * F_hs / k_w deep in a wall, more than the 2 r_contr L0 a cell shortens in
 * a contraction, so a cell may pass its front through the wall's depth. */
static inline void wall_pair_warn_soft(const wall_pair_physics *ph, const cc_params *model,
                                       const cc_host *host)
{
    if (!CC_HOST_HAS(host, warn) || !host->warn) return;
    double depth = ph->F_hs / ph->k_w, shortening = 2 * model->L0 * model->r_contr;
    if (!(depth > shortening)) return;
    char text[256];
    snprintf(text, sizeof text,
             "soft walls: a head stops only F_hs / k_w = %.3g um deep in a wall, more than the "
             "%.3g um a cell shortens in a contraction (2 r_contr L0)",
             depth, shortening);
    host->warn(host->context, "k_w", text);
}

static inline double wall_pair_left_end(const cc_cells_view *cells, double x0)
{
    return x0 - cells->half_length[0];
}

static inline double wall_pair_right_end(const cc_cells_view *cells, double x_last)
{
    return x_last + cells->half_length[cells->n - 1];
}

/* Forces on cell 0's left end and cell N-1's right end at midpoints x. */
static inline void wall_pair_forces(const wall_pair_physics *ph, const wall_pair_state *s,
                                    const cc_cells_view *cells, const double *x, double *left,
                                    double *right)
{
    *left = 0;
    *right = 0;
    if (!s->present || cells->n == 0) return;
    size_t last = cells->n - 1;
    double depth_left = s->left_x - wall_pair_left_end(cells, x[0]);
    double depth_right = wall_pair_right_end(cells, x[last]) - s->right_x;
    *left = depth_left > 0 ? ph->k_w * depth_left : 0.0;
    *right = depth_right > 0 ? -ph->k_w * depth_right : 0.0;
}

static inline void wall_pair_describe(const wall_pair_physics *ph, const wall_pair_state *s,
                                      cc_boundary_shape *shape)
{
    shape->period = NAN;
    shape->closed = 0;
    shape->left = s->present ? s->left_x : -HUGE_VAL;
    shape->right = s->present ? s->right_x : HUGE_VAL;
    /* A protruding front goes only F_hs / k_w deep, where the wall
     * head-stops it (models/MODEL.md §6.1). */
    double depth = ph->F_hs / ph->k_w;
    shape->protrude_left = s->present ? s->left_x - depth : -HUGE_VAL;
    shape->protrude_right = s->present ? s->right_x + depth : HUGE_VAL;
    shape->stiffness = s->present ? ph->k_w : 0;
}

/* The first contact set: the walls that push at the positions before the
 * solve. */
static inline void wall_pair_begin_solve(const wall_pair_physics *ph, wall_pair_state *s,
                                         const cc_cells_view *cells)
{
    double left, right;
    wall_pair_forces(ph, s, cells, cells->x, &left, &right);
    s->guess_left = s->present && left > 0;
    s->guess_right = s->present && right < 0;
    s->contact_left = s->guess_left;
    s->contact_right = s->guess_right;
    s->tried = 0;
    s->best_left = s->guess_left;
    s->best_right = s->guess_right;
    s->best_violation = HUGE_VAL;
}

/* A touching wall is a spring to its place: k_w (W_L - (x_0 - L_0)) on row
 * 0, -k_w ((x_{N-1} + L_{N-1}) - W_R) on row N-1 (models/MODEL.md §3). */
static inline void wall_pair_assemble(const wall_pair_physics *ph, const wall_pair_state *s,
                                      const cc_cells_view *cells, cc_boundary_system *sys)
{
    size_t last = sys->n - 1;
    if (s->contact_left) {
        sys->diag[0] += ph->k_w;
        sys->rhs[0] += ph->k_w * (s->left_x + cells->half_length[0]);
    }
    if (s->contact_right) {
        sys->diag[last] += ph->k_w;
        sys->rhs[last] += ph->k_w * (s->right_x - cells->half_length[last]);
    }
    sys->anchored = s->contact_left || s->contact_right;
}

/* How far (um) a wall's solved contact state is from consistent: a wall in
 * the set must push (depth >= 0), a wall out of it must not be entered
 * (depth <= 0); within rounding of the positions either way is consistent
 * (a contact carrying no force is both). 0 when consistent. */
static inline double wall_pair_violation(int in_contact, double depth, double wall_x, double L)
{
    double slack = WALL_CONTACT_SLACK * (fabs(wall_x) + L);
    double v = in_contact ? -depth - slack : depth - slack;
    return v > 0 ? v : 0;
}

/* Accept a consistent solution; else try the next of the four sets (the
 * guess with the left, then the right, then both contacts flipped), and
 * after the last take the least inconsistent one, which rounding may leave
 * as the best there is. */
static inline cc_boundary_contacts wall_pair_check(wall_pair_state *s, const cc_cells_view *cells,
                                                   const double *x)
{
    if (!s->present) return CC_BOUNDARY_CONSISTENT;
    size_t last = cells->n - 1;
    double L0 = cells->half_length[0], L_last = cells->half_length[last];
    double violation = 0;
    violation = fmax(violation,
                     wall_pair_violation(s->contact_left, s->left_x - (x[0] - L0), s->left_x, L0));
    violation =
        fmax(violation, wall_pair_violation(s->contact_right, (x[last] + L_last) - s->right_x,
                                            s->right_x, L_last));
    if (violation == 0) return CC_BOUNDARY_CONSISTENT;
    if (violation < s->best_violation) {
        s->best_violation = violation;
        s->best_left = s->contact_left;
        s->best_right = s->contact_right;
    }
    s->tried++;
    if (s->tried < 4) {
        s->contact_left = s->guess_left ^ (s->tried & 1);
        s->contact_right = s->guess_right ^ (s->tried >> 1);
        return CC_BOUNDARY_RETRY;
    }
    s->contact_left = s->best_left;
    s->contact_right = s->best_right;
    return CC_BOUNDARY_FINAL;
}

/* Walls at left, right (NAN: touching that end of the initial cluster). */
static inline int wall_pair_place(wall_pair_state *s, const cc_cells_view *cells, double left,
                                  double right, cc_error *err)
{
    if (isnan(left) || isnan(right)) {
        if (cells->n == 0)
            return cc_error_set(err, "no cells to place the walls at: give `left` and `right`");
        if (isnan(left)) left = wall_pair_left_end(cells, cells->x[0]);
        if (isnan(right)) right = wall_pair_right_end(cells, cells->x[cells->n - 1]);
    }
    if (!(left < right))
        return cc_error_set(err,
                            "the left wall (`left`, %g um) must be left of the right wall "
                            "(`right`, %g um)",
                            left, right);
    s->present = 1;
    s->left_x = left;
    s->right_x = right;
    return 0;
}

#endif
