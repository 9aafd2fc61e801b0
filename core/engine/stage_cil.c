/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Stage 4: contact inhibition of locomotion by relocation (Eq 7, models/MODEL.md
 * §6 stage 4).
 *
 * A head-to-head pair is a cell with p = +1 whose right neighbour (across
 * the closing spring too) has p = -1, joined by a compressed spring. In both
 * cells every detached front-half adhesion but the front-end one relocates
 * with probability P(k_r, dt) into the back half: an interval between
 * consecutive stage-start back-half ratios (closed by r = 0) is chosen with
 * probability proportional to its length l, and the new ratio drawn from
 * TN(centre, l/8) on [-1, 1]. A cell whose back half then holds more
 * adhesions than its front half flips. World places do not change, so no
 * force does. A plugin with a flip_rate operation (kinds.h) instead gives
 * each pair one event at its rate, which flips one of the two cells chosen
 * at random (the SI §2 scheme). The registry filled the table to the host's
 * size, so both operations can be read (NULL when the plugin lacks one). */
#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "rng.h"
#include "stages.h"
#include "truncnorm.h"

/* The back-half ratios of a cell (r <= 0) in increasing order, closed by
 * the midpoint r = 0 at back[m]; returns m. Insertion sort: at most A
 * entries, nearly always a few. */
static size_t back_intervals(const double *r, size_t A, double *back)
{
    size_t m = 0;
    for (size_t i = 0; i < A; i++) {
        if (!(r[i] <= 0)) continue;
        size_t q = m++;
        for (; q > 0 && back[q - 1] > r[i]; q--)
            back[q] = back[q - 1];
        back[q] = r[i];
    }
    back[m] = 0.0;
    return m;
}

/* Flip cell j: p <- -p and every r <- -r (world places are unchanged). */
static void flip_cell(cc_sim *sim, size_t j)
{
    cc_state *st = &sim->st;
    double *r = st->r + j * st->A;
    st->p[j] = -st->p[j];
    for (size_t i = 0; i < st->A; i++)
        r[i] = -r[i];
    cc_sums_refresh(st, j);
}

/* Relocate the eligible adhesions of cell j; returns 1 if the cell flipped. */
static int relocate_cell(cc_sim *sim, size_t j, double rate)
{
    cc_state *st = &sim->st;
    size_t A = st->A;
    double *r = st->r + j * A;
    const unsigned char *att = st->att + j * A;
    double P = cc_probability(sim->form, rate, sim->dt);
    cc_rng *stream = cc_rng_of(sim->rng);

    /* The back-half intervals as they are at stage start: found at the
     * first relocation, before it changes any ratio. */
    double *back = sim->back_ratios, span = 0;
    size_t m = 0;

    int moved = 0;
    for (size_t i = 0; i < A; i++) {
        if (att[i] || !(r[i] > 0) || r[i] == 1.0)
            continue; /* attached, back half, or the front-end adhesion */
        if (!(cc_rng_uniform(stream) < P)) continue;
        if (!moved) {
            m = back_intervals(r, A, back);
            span = back[m] - back[0];
        }
        double u = cc_rng_uniform(stream) * span, acc = 0;
        size_t q = 0;
        for (; q + 1 < m + 1; q++) {
            double l = back[q + 1] - back[q];
            if (u < acc + l) break;
            acc += l;
        }
        if (q >= m) q = m - 1;
        double l = back[q + 1] - back[q];
        r[i] = cc_truncnorm(sim->rng, back[q] + 0.5 * l, l / 8.0, -1.0, 1.0);
        moved = 1;
    }
    if (!moved) return 0;
    size_t n_back = 0;
    for (size_t i = 0; i < A; i++)
        n_back += r[i] <= 0;
    if (n_back <= A - n_back) return 0;
    flip_cell(sim, j); /* front and back swap */
    return 1;
}

/* flip_rate: the pair's event happens with probability P(rate, dt);
 * it flips the left or the right cell with probability 1/2 each. Returns the
 * cell flipped, or SIZE_MAX for none. */
static size_t flip_one(cc_sim *sim, size_t left, size_t right, double rate)
{
    cc_rng *stream = cc_rng_of(sim->rng);
    if (!(cc_rng_uniform(stream) < cc_probability(sim->form, rate, sim->dt))) return SIZE_MAX;
    size_t j = cc_rng_uniform(stream) < 0.5 ? left : right;
    flip_cell(sim, j);
    return j;
}

int cc_stage_cil(cc_sim *sim, cc_error *err)
{
    cc_state *st = &sim->st;
    size_t n = st->n, pairs = 0;
    for (size_t j = 0; j + 1 < n; j++) {
        if (st->p[j] > 0 && st->p[j + 1] < 0 && st->spring[j] < 0) {
            sim->pair_cell[pairs] = j;
            sim->pair_compression[pairs++] = -st->spring[j];
        }
    }
    if (cc_ring_closed(st) && n >= 2 && st->p[n - 1] > 0 && st->p[0] < 0 && st->spring[n - 1] < 0) {
        sim->pair_cell[pairs] = n - 1;
        sim->pair_compression[pairs++] = -st->spring[n - 1];
    }
    if (pairs == 0) return 0;
    int one = sim->cil->flip_rate != NULL;
    cc_plugin_enter(&sim->call[one ? CC_CALL_FLIP_RATE : CC_CALL_RELOCATION_RATE]);
    (one ? sim->cil->flip_rate : sim->cil->relocation_rate)(sim->mech[CC_KIND_CIL].instance, pairs,
                                                            sim->pair_compression, sim->pair_rate);
    cc_plugin_leave();
    if (cc_sim_check_plugin_values(sim, CC_KIND_CIL, one ? "flip rate" : "relocation rate",
                                   "head-to-head pair", NULL, sim->pair_rate, pairs, 0, HUGE_VAL, 0,
                                   err) != 0)
        return -1;
    int flipped = 0;
    for (size_t q = 0; q < pairs; q++) {
        size_t left = sim->pair_cell[q], right = (left + 1) % n;
        double rate = sim->pair_rate[q];
        size_t cells[2] = {left, right};
        size_t chosen = one ? flip_one(sim, left, right, rate) : SIZE_MAX;
        for (int c = 0; c < 2; c++) {
            size_t j = cells[c];
            if (one ? j == chosen : relocate_cell(sim, j, rate)) {
                flipped = 1;
                sim->totals.flips++;
                double t_end = sim->time + sim->dt;
                if (isnan(sim->totals.first_flip_time)) sim->totals.first_flip_time = t_end;
                cc_sim_event(sim, CC_EVENT_FLIP, st->id[j], st->p[j], t_end);
            }
        }
    }
    return flipped;
}
