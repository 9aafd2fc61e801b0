/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Cell-substrate adhesions: placement at the start of a contraction cycle
 * (Eq 3), detachment (Eq 4) and attachment (models/MODEL.md §6 stages 2-3). The
 * detach and attach loops are the hot loops of the model: flat arrays, one
 * inlined uniform variate per adhesion, no indirect calls. */
#include <math.h>
#include <stdint.h>

#include "detach_law.h"
#include "rng.h"
#include "stages.h"
#include "truncnorm.h"

void cc_place_adhesions(cc_sim *sim, size_t j)
{
    cc_state *st = &sim->st;
    int nb = sim->P->N_back, nf = sim->P->N_front;
    size_t A = st->A, base = j * A, slot = 0;
    double *r = st->r + base;
    /* Eq 3: r = -1 and r = +1 exactly; back i = -N_back+1 .. -1 at
     * TN(i/N_back, 1/(4 N_back)); front i = 1 .. N_front-1 at
     * TN(i/N_front, 1/(4 N_front)); TN truncated to [-1, 1]. */
    r[slot++] = -1.0;
    for (int i = -nb + 1; i <= -1; i++)
        r[slot++] = cc_truncnorm(sim->rng, (double)i / nb, 1.0 / (4.0 * nb), -1.0, 1.0);
    for (int i = 1; i <= nf - 1; i++)
        r[slot++] = cc_truncnorm(sim->rng, (double)i / nf, 1.0 / (4.0 * nf), -1.0, 1.0);
    r[slot++] = 1.0;
    double x = st->x[j], pL = st->p[j] * st->L[j];
    for (size_t i = 0; i < A; i++) {
        st->s[base + i] = x + pL * r[i]; /* at rest */
        st->anchor[base + i] = NAN;      /* an elastic substrate places it (layer.h) */
        st->u[base + i] = 0;
        st->att[base + i] = 1;
        st->recent[base + i] = 0; /* placed, not attached by the attach stage */
    }
    cc_sums_refresh(st, j);
}

/* Both stages visit a cell's adhesions through its order (state.h), the
 * attached ones first, and test exactly the adhesions they may change: one
 * pass draws the variates and lists the adhesions that change (a store per
 * test, no branch), a second applies the changes in the same order, each
 * swapping the adhesion across the boundary of the attached prefix. That
 * order of swaps is the one a single pass would make: a swap only writes
 * places the pass has already left. It also leaves the adhesions that
 * detached in a step right after the attached prefix, where midstep's
 * attach stage finds them.
 *
 * run.integrator: midstep takes a step's events at its middle on average
 * [choice]: an adhesion that attached in the last attach stage has felt
 * half of that step besides this one, so its first detachment test is over
 * 3 dt / 2; one that detached in this step may attach again in its second
 * half, with P(K, dt / 2); and the detachment rate is integrated along the
 * step (cc_detaches_exactly). A cell that protruded in this step has new
 * adhesions that have felt only their present force. */

static inline __attribute__((always_inline)) int detach_cells(cc_sim *sim, int linear, int midstep)
{
    cc_state *st = &sim->st;
    /* A local copy of the stream stays in registers: stores to the change
     * list might alias the stream's state and force a reload per variate. */
    cc_rng stream = *cc_rng_of(sim->rng), *rng = &stream;
    size_t A = st->A, n_changes = 0;
    unsigned *changes = sim->adhesion_changes;
    double K_dt = sim->P->K * sim->dt, K_dt_recent = 1.5 * K_dt;
    /* w = u / (K dt) straight from the variate's 53 bits. */
    double w_per_bit = 0x1.0p-53 / K_dt, w_per_bit_recent = 0x1.0p-53 / K_dt_recent;
    for (size_t j = 0; j < st->n; j++) {
        double x = st->x[j], pL = st->p[j] * st->L[j], kj = st->k[j];
        double inv_Fd = 1.0 / st->F_d[j];
        /* Midstep: the cell at the start of the step, as cc_stage_contract
         * kept it. */
        double x0 = x, pL0 = pL;
        if (midstep && sim->at_floor[j] != 2) {
            x0 = sim->new_x[j];
            pL0 = st->p[j] * sim->old_L[j];
        }
        const double *r = st->r + j * A, *s = st->s + j * A;
        unsigned char *recent = st->recent + j * A;
        const unsigned *order = st->order + j * A;
        /* Downwards, so a swap with the end of the prefix brings in one
         * already tested. */
        for (size_t k = (size_t)st->attached[j]; k-- > 0;) {
            unsigned i = order[k];
            double y = fabs(kj * (s[i] - (x + pL * r[i]))) * inv_Fd;
            double y0 = y, exposure = K_dt, scale = w_per_bit;
            if (midstep) {
                y0 = fabs(kj * (s[i] - (x0 + pL0 * r[i]))) * inv_Fd;
                if (recent[i]) exposure = K_dt_recent, scale = w_per_bit_recent;
                recent[i] = 0;
            }
            uint64_t bits = cc_rng_next(rng);
            double w = (double)(bits >> 11) * scale;
            changes[n_changes] = (unsigned)(j * A + k);
            n_changes += (size_t)cc_detaches(bits, w, y0, y, exposure, linear, midstep);
        }
    }
    *cc_rng_of(sim->rng) = stream;
    if (midstep)
        for (size_t j = 0; j < st->n; j++)
            sim->detached_now[j] = 0;
    for (size_t c = 0; c < n_changes; c++) {
        size_t j = changes[c] / A, k = changes[c] % A;
        unsigned *order = st->order + j * A, i = order[k];
        st->att[j * A + i] = 0;
        cc_sums_change(st, j, j * A + i, -1);
        size_t last = (size_t)st->attached[j];
        order[k] = order[last];
        order[last] = i;
        if (midstep) sim->detached_now[j]++;
    }
    return n_changes > 0;
}

int cc_stage_detach(cc_sim *sim)
{
    int linear = sim->form == CC_PROBABILITY_LINEAR;
    if (sim->integrator == CC_INTEGRATOR_MIDSTEP)
        return linear ? detach_cells(sim, 1, 1) : detach_cells(sim, 0, 1);
    return linear ? detach_cells(sim, 1, 0) : detach_cells(sim, 0, 0);
}

void cc_stage_attach(cc_sim *sim)
{
    cc_state *st = &sim->st;
    cc_rng stream = *cc_rng_of(sim->rng), *rng = &stream; /* as in cc_stage_detach */
    size_t A = st->A, n_changes = 0;
    unsigned *changes = sim->adhesion_changes;
    int midstep = sim->integrator == CC_INTEGRATOR_MIDSTEP;
    /* u < P as one integer compare per variate (uniform_below). */
    uint64_t T = cc_rng_threshold(cc_probability(sim->form, sim->P->K, sim->dt));
    uint64_t T_half = cc_rng_threshold(cc_probability(sim->form, sim->P->K, 0.5 * sim->dt));
    for (size_t j = 0; j < st->n; j++) {
        size_t k = (size_t)st->attached[j];
        if (midstep) /* those that detached in this step: half of it left */
            for (size_t end = k + (size_t)sim->detached_now[j]; k < end; k++) {
                changes[n_changes] = (unsigned)(j * A + k);
                n_changes += cc_rng_next(rng) <= T_half;
            }
        /* Upwards, so a swap with the start of the detached part brings in
         * one already tested. */
        for (; k < A; k++) {
            changes[n_changes] = (unsigned)(j * A + k);
            n_changes += cc_rng_next(rng) <= T;
        }
    }
    *cc_rng_of(sim->rng) = stream;
    for (size_t c = 0; c < n_changes; c++) {
        size_t j = changes[c] / A, k = changes[c] % A;
        unsigned *order = st->order + j * A, i = order[k];
        st->att[j * A + i] = 1;
        st->recent[j * A + i] = (unsigned char)midstep;
        st->s[j * A + i] = st->x[j] + st->p[j] * st->L[j] * st->r[j * A + i]; /* no force */
        st->anchor[j * A + i] = NAN; /* an elastic substrate places it (layer.h) */
        st->u[j * A + i] = 0;
        size_t first = (size_t)st->attached[j];
        cc_sums_change(st, j, j * A + i, +1);
        order[k] = order[first];
        order[first] = i;
    }
}
