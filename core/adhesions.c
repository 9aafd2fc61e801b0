/* Cell-substrate adhesions: placement at the start of a contraction cycle
 * (Eq 3), detachment (Eq 4) and attachment (MODEL.md §6 stages 2-3). The
 * detach and attach loops are the hot loops of the model: flat arrays, one
 * inlined uniform variate per adhesion, no indirect calls. */
#include <math.h>
#include <stdint.h>

#include "rng.h"
#include "sim.h"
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
        st->att[base + i] = 1;
    }
    cc_sums_refresh(st, j);
}

/* Eq 4: an attached adhesion with y = |f| / F_d detaches this step when its
 * uniform variate u < P(k_off dt), k_off dt = K dt e^y; P = min(1, k_off dt)
 * (linear) or 1 - e^-k_off dt (exact). This is that test done exactly, for
 * the few variates the bounds below leave open. */
static __attribute__((noinline)) int detaches_exactly(uint64_t bits, double y, double K_dt,
                                                      int linear)
{
    double u = (double)(bits >> 11) * 0x1.0p-53; /* as cc_rng_uniform */
    double q = K_dt * exp(y);
    double P = linear ? (q < 1 ? q : 1) : -expm1(-q);
    return u < P;
}

/* The same test, settled without exp for nearly every variate. In units of
 * K dt (w = u / (K dt)): e^y <= 1 + y + y^2 for y <= 1.7, and P <= k_off dt,
 * so w >= 1 + y + y^2 means it stays; e^y >= 1 + y, and 1 - e^-q >= q -
 * q^2 / 2, so w below (1 + y) (or its exact-form bound) means it detaches.
 * Each bound is narrowed by a margin far above rounding (1e-11 absolute on
 * a bound >= 1, 1e-12 relative), so the answer is always the one
 * detaches_exactly gives. Both bounds are compared without a branch (the
 * answer is a coin toss the predictor cannot learn); only the rare open
 * case branches. `linear` is a constant where this is inlined. */
static inline __attribute__((always_inline)) int detaches(uint64_t bits, double w, double y,
                                                          double K_dt, int linear)
{
    double t = 1 + y;
    double lo = linear ? t : t * (1 - 0.5 * K_dt * t);
    int stays = (y <= 1.7) & (w >= t + y * y + 1e-11);
    int goes = w < lo * (1 - 1e-12);
    if (__builtin_expect(stays + goes == 0, 0)) return detaches_exactly(bits, y, K_dt, linear);
    return goes;
}

/* Both stages visit a cell's adhesions through its order (state.h), the
 * attached ones first, and test exactly the adhesions they may change: one
 * pass draws the variates and lists the adhesions that change (a store per
 * test, no branch), a second applies the changes in the same order, each
 * swapping the adhesion across the boundary of the attached prefix. That
 * order of swaps is the one a single pass would make: a swap only writes
 * places the pass has already left. */

static inline __attribute__((always_inline)) int detach_cells(cc_sim *sim, int linear)
{
    cc_state *st = &sim->st;
    /* A local copy of the stream stays in registers: stores to the change
     * list might alias the stream's state and force a reload per variate. */
    cc_rng stream = *cc_rng_of(sim->rng), *rng = &stream;
    size_t A = st->A, n_changes = 0;
    unsigned *changes = sim->adhesion_changes;
    double K_dt = sim->P->K * sim->dt;
    /* w = u / (K dt) straight from the variate's 53 bits. */
    double w_per_bit = 0x1.0p-53 / K_dt;
    for (size_t j = 0; j < st->n; j++) {
        double x = st->x[j], pL = st->p[j] * st->L[j], kj = st->k[j];
        double inv_Fd = 1.0 / st->F_d[j];
        const double *r = st->r + j * A, *s = st->s + j * A;
        const unsigned *order = st->order + j * A;
        /* Downwards, so a swap with the end of the prefix brings in one
         * already tested. */
        for (size_t k = (size_t)st->attached[j]; k-- > 0;) {
            unsigned i = order[k];
            double f = kj * (s[i] - (x + pL * r[i]));
            uint64_t bits = cc_rng_next(rng);
            double w = (double)(bits >> 11) * w_per_bit;
            changes[n_changes] = (unsigned)(j * A + k);
            n_changes += (size_t)detaches(bits, w, fabs(f) * inv_Fd, K_dt, linear);
        }
    }
    *cc_rng_of(sim->rng) = stream;
    for (size_t c = 0; c < n_changes; c++) {
        size_t j = changes[c] / A, k = changes[c] % A;
        unsigned *order = st->order + j * A, i = order[k];
        st->att[j * A + i] = 0;
        cc_sums_change(st, j, j * A + i, -1);
        size_t last = (size_t)st->attached[j];
        order[k] = order[last];
        order[last] = i;
    }
    return n_changes > 0;
}

int cc_stage_detach(cc_sim *sim)
{
    return sim->form == CC_PROBABILITY_LINEAR ? detach_cells(sim, 1) : detach_cells(sim, 0);
}

void cc_stage_attach(cc_sim *sim)
{
    cc_state *st = &sim->st;
    cc_rng stream = *cc_rng_of(sim->rng), *rng = &stream; /* as in cc_stage_detach */
    size_t A = st->A, n_changes = 0;
    unsigned *changes = sim->adhesion_changes;
    double P = cc_probability(sim->form, sim->P->K, sim->dt);
    for (size_t j = 0; j < st->n; j++) {
        /* Upwards, so a swap with the start of the detached part brings in
         * one already tested. */
        for (size_t k = (size_t)st->attached[j]; k < A; k++) {
            changes[n_changes] = (unsigned)(j * A + k);
            n_changes += cc_rng_uniform(rng) < P;
        }
    }
    *cc_rng_of(sim->rng) = stream;
    for (size_t c = 0; c < n_changes; c++) {
        size_t j = changes[c] / A, k = changes[c] % A;
        unsigned *order = st->order + j * A, i = order[k];
        st->att[j * A + i] = 1;
        st->s[j * A + i] = st->x[j] + st->p[j] * st->L[j] * st->r[j * A + i]; /* no force */
        size_t first = (size_t)st->attached[j];
        cc_sums_change(st, j, j * A + i, +1);
        order[k] = order[first];
        order[first] = i;
    }
}
