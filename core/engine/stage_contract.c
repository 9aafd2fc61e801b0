/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Stage 1: contract and protrude (Eq 1, models/MODEL.md §6 stage 1).
 *
 * Every decision uses the stage-start state: speeds from the stage-start
 * tension and head force, protrusion limits from the stage-start ends.
 * With run.integrator: midstep the floor is reached within the step, where
 * the contraction rate takes the cell to it, and the new cycle gets the rest
 * of the step in its first contraction [choice]. */
#include <math.h>

#include "stages.h"

#define BLOCKED_MARGIN 1e-9 /* µm: a protrusion must gain more than this */

/* Ratio of the rear-most attached adhesion of cell j. */
static double rear_ratio(const cc_state *st, size_t j)
{
    const double *r = st->r + j * st->A;
    const unsigned char *att = st->att + j * st->A;
    double rear = 2.0;
    for (size_t i = 0; i < st->A; i++)
        if (att[i] && r[i] < rear) rear = r[i];
    return rear;
}

/* Where the front of protruding cell j may reach (models/MODEL.md §6 stage 1). */
static double protrusion_front(const cc_sim *sim, size_t j, double target)
{
    const cc_state *st = &sim->st;
    int p = st->p[j];
    double front = target;
    size_t nb;
    double facing;
    int across;
    if (cc_neighbour(st, j, p, &nb, &facing, &across)) {
        double limit = facing;
        /* Two fronts facing across one gap, both at the floor: each reaches
         * at most the middle of the gap between the stage-start fronts. */
        if (st->p[nb] == -p && sim->at_floor[nb]) {
            double own_front = st->x[j] + p * sim->old_L[j];
            limit = 0.5 * (own_front + facing);
        }
        front = p > 0 ? fmin(front, limit) : fmax(front, limit);
    }
    /* Only as far as the boundary lets an outer front go (a wall head-stops
     * it F_hs / k_w deep). */
    const cc_boundary_shape *b = &st->boundary.shape;
    if (p > 0 && j == st->n - 1) front = fmin(front, b->protrude_right);
    if (p < 0 && j == 0) front = fmax(front, b->protrude_left);
    return front;
}

int cc_stage_contract(cc_sim *sim, cc_error *err)
{
    cc_state *st = &sim->st;
    size_t n = st->n;
    const cc_params *P = sim->P;
    double floor_L = (1.0 - P->r_contr) * P->L0, dt = sim->dt;
    int midstep = sim->integrator == CC_INTEGRATOR_MIDSTEP;

    cc_plugin_enter(&sim->call[CC_CALL_SPEED]);
    sim->speed_load->speed(sim->mech[CC_KIND_SPEED_LOAD].instance, n, st->tension, sim->speed);
    cc_plugin_leave();
    if (cc_sim_check_plugin_values(sim, CC_KIND_SPEED_LOAD, "f(T)", "cell", st->id, sim->speed, n,
                                   0, HUGE_VAL, 0, err))
        return -1;
    if (sim->plan.head_factor) {
        cc_plugin_enter(&sim->call[CC_CALL_HEAD_FACTOR]);
        sim->cil->head_factor(sim->mech[CC_KIND_CIL].instance, n, st->head_force, sim->g);
        cc_plugin_leave();
        if (cc_sim_check_plugin_values(sim, CC_KIND_CIL, "g(F_h)", "cell", st->id, sim->g, n, 0, 1,
                                       0, err))
            return -1;
    }

    int changed = 0;
    for (size_t j = 0; j < n; j++) {
        sim->old_L[j] = st->L[j];
        sim->new_x[j] = st->x[j];
        sim->at_floor[j] = 0;
        if (st->attached[j] == 0) { /* a cell with no attached adhesion waits */
            sim->new_L[j] = st->L[j];
            continue;
        }
        double g = sim->plan.head_factor ? sim->g[j] : 1.0;
        /* Midstep: a cycle that began within the last step is owed the rest
         * of that step. */
        double span = dt + (midstep ? st->carry[j] : 0);
        double L = st->L[j] - span * sim->speed[j] * g; /* Eq 1 */
        if (L <= floor_L) {
            /* Midstep: the floor is crossed within the span, where the rate
             * reaches it; what is left of the span goes to the next cycle
             * (kept only if the cell protrudes, at most dt). */
            if (midstep) {
                double rate = sim->speed[j] * g;
                double left = rate > 0 ? span - (st->L[j] - floor_L) / rate : 0;
                st->carry[j] = left < 0 ? 0 : (left > dt ? dt : left);
            }
            L = floor_L;
            sim->at_floor[j] = 1;
        } else if (midstep) {
            st->carry[j] = 0;
        }
        sim->new_L[j] = L;
        if (L != st->L[j]) changed = 1;
    }

    /* Protrusion: back end to the rear-most attached adhesion, front 2 L0
     * ahead, within the limits. Marks protruding cells with at_floor = 2. */
    for (size_t j = 0; j < n; j++) {
        if (!sim->at_floor[j]) continue;
        int p = st->p[j];
        double back = st->x[j] + p * rear_ratio(st, j) * sim->new_L[j];
        double front = protrusion_front(sim, j, back + p * 2.0 * P->L0);
        double half = 0.5 * p * (front - back);
        if (half <= floor_L + BLOCKED_MARGIN)
            continue; /* blocked: keep place, floor length and adhesions */
        sim->new_x[j] = 0.5 * (back + front);
        sim->new_L[j] = half;
        sim->at_floor[j] = 2;
    }
    for (size_t j = 0; j < n; j++) {
        st->L[j] = sim->new_L[j];
        if (sim->at_floor[j] != 2) {
            if (midstep && sim->at_floor[j] == 1) st->carry[j] = 0; /* blocked: it waits */
            continue;
        }
        st->x[j] = sim->new_x[j];
        cc_place_adhesions(sim, j); /* a new contraction cycle */
        double t_end = sim->time + dt;
        if (!isnan(st->last_protrusion[j])) {
            sim->cycle_sum += t_end - st->last_protrusion[j];
            sim->cycle_count++;
        }
        st->last_protrusion[j] = t_end;
        sim->totals.protrusions++;
        cc_sim_event(sim, CC_EVENT_PROTRUSION, st->id[j], -1, t_end);
        changed = 1;
    }
    return changed;
}
