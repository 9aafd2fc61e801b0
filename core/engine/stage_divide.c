/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Stage 5: division (models/MODEL.md §6 stage 5).
 *
 * The division plugin gives each cell a rate from the stage-start state; the
 * host draws the events with the run's probability form, then applies them
 * one at a time, left to right, each seeing the geometry the last one left.
 * The daughter has the parent's polarity and goes left or right with
 * probability 1/2, centred in the gap to the neighbour with half-length
 * min(L0, gap/2), or, with no neighbour there, at rest distance l0 with
 * half-length L0. A gap shorter than 2 (1 - r_contr) L0, or a daughter that
 * would cross a wall or an open ring's seam, skips the division [choice]. */
#include <math.h>

#include "rng.h"
#include "stages.h"

/* Place a daughter of the cell at index q on `side`; returns 1 when placed,
 * 0 when skipped, -1 when the substrate plugin failed at its midpoint. */
static int divide_one(cc_sim *sim, size_t q, int side, cc_error *err)
{
    cc_state *st = &sim->st;
    const cc_params *P = sim->P;
    const cc_boundary_shape *b = &st->boundary.shape;
    double floor_L = (1.0 - P->r_contr) * P->L0;
    double parent_end = side > 0 ? cc_right_end(st, q) : cc_left_end(st, q);
    size_t nb;
    double facing;
    int across;
    int has = cc_neighbour(st, q, side, &nb, &facing, &across);
    /* Across an open ring's seam there is no spring: treat it as free space
     * that the daughter must not cross. */
    int open_seam = has && across && !cc_ring_closed(st);
    double x, L;
    if (has && !open_seam) {
        double gap = side * (facing - parent_end);
        if (gap < 2.0 * floor_L) return 0;
        x = 0.5 * (parent_end + facing);
        L = fmin(P->L0, 0.5 * gap);
    } else {
        L = P->L0;
        x = parent_end + side * (P->l0 + L);
        double outer = x + side * L;
        if (open_seam && side * (outer - facing) > 0) return 0;
    }
    double outer = x + side * L;
    if (side > 0 && q == st->n - 1 && outer > b->right) return 0;
    if (side < 0 && q == 0 && outer < b->left) return 0;

    /* Where the daughter goes in the order: after the parent on the right
     * (at the end for the seam gap of a closed ring), before it on the left
     * (at the front for the seam gap). */
    size_t at;
    if (side > 0)
        at = (has && across) ? st->n : q + 1;
    else
        at = (has && across) ? 0 : q;
    size_t parent = q;
    cc_state_insert_gap(st, at);
    if (at <= parent) parent++;
    st->x[at] = x;
    st->L[at] = L;
    st->p[at] = st->p[parent];
    st->id[at] = st->next_id++;
    st->parent[at] = st->id[parent];
    st->k[at] = st->k[parent];
    st->F_d[at] = st->F_d[parent];
    if (sim->plan.substrate_dynamic) { /* the daughter's own midpoint */
        cc_plugin_enter(&sim->call[CC_CALL_EVALUATE_DAUGHTER]);
        sim->substrate->evaluate(sim->mech[CC_KIND_SUBSTRATE].instance, 1, &st->x[at], &st->k[at],
                                 &st->F_d[at]);
        cc_plugin_leave();
    }
    if (cc_sim_check_plugin_values(sim, CC_KIND_SUBSTRATE, "k", "daughter", st->id + at, &st->k[at],
                                   1, 0, HUGE_VAL, 1, err) != 0 ||
        cc_sim_check_plugin_values(sim, CC_KIND_SUBSTRATE, "F_d", "daughter", st->id + at,
                                   &st->F_d[at], 1, 0, HUGE_VAL, 1, err) != 0)
        return -1;
    st->tension[at] = st->head_force[at] = st->traction[at] = 0;
    st->last_protrusion[at] = NAN;
    st->carry[at] = 0;
    cc_place_adhesions(sim, at);
    sim->totals.divisions++;
    cc_sim_event(sim, CC_EVENT_DIVISION, st->parent[at], st->id[at], sim->time + sim->dt);
    return 1;
}

int cc_stage_divide(cc_sim *sim, cc_error *err)
{
    cc_state *st = &sim->st;
    size_t n = st->n;
    cc_cells_view view = cc_state_view(st, sim->step, sim->time, sim->dt);
    cc_plugin_enter(&sim->call[CC_CALL_DIVISION_RATE]);
    sim->division->rate(sim->mech[CC_KIND_DIVISION].instance, &view, sim->rate);
    cc_plugin_leave();
    if (cc_sim_check_plugin_values(sim, CC_KIND_DIVISION, "rate", "cell", st->id, sim->rate, n, 0,
                                   HUGE_VAL, 0, err) != 0)
        return -1;
    cc_rng *stream = cc_rng_of(sim->rng);
    /* Decide from the stage-start state; remember the deciding cells by id
     * (indices shift as daughters are inserted). */
    size_t deciding = 0;
    for (size_t j = 0; j < n; j++) {
        double rate = sim->rate[j];
        if (rate > 0 && cc_rng_uniform(stream) < cc_probability(sim->form, rate, sim->dt)) {
            sim->pair_cell[deciding++] = (size_t)st->id[j];
        }
    }
    if (deciding == 0) return 0;
    int changed = 0;
    size_t search = 0;
    for (size_t d = 0; d < deciding; d++) {
        long id = (long)sim->pair_cell[d];
        if (cc_state_reserve(st, st->n + 1) != 0 || cc_sim_reserve(sim) != 0)
            return cc_error_set(err, "division: out of memory at %zu cells", st->n + 1);
        while (search < st->n && st->id[search] != id)
            search++;
        if (search == st->n) continue;
        int side = cc_rng_uniform(stream) < 0.5 ? -1 : 1;
        int placed = divide_one(sim, search, side, err);
        if (placed < 0) return -1;
        if (placed) {
            changed = 1;
            if (side < 0) /* the daughter went in before the parent */
                search++;
        }
    }
    return changed;
}
