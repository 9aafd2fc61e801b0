/* Cell-substrate adhesions: placement at the start of a contraction cycle
 * (Eq 3), detachment (Eq 4) and attachment (MODEL.md §6 stages 2-3). The
 * detach and attach loops are the hot loops of the model: flat arrays, one
 * inlined uniform variate per adhesion, no indirect calls. */
#include <math.h>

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

/* Whether an attached adhesion with y = |f| / F_d detaches this step, for
 * the uniform variate u: u < P(k_off dt) with k_off dt = K dt e^y (Eq 4).
 * Since 1 + y <= e^y <= 1 + y + y^2 (for y <= 1.7), and 1 - e^-q >= q -
 * q^2 / 2, most decisions are settled by bounds without an exp; the bounds
 * are narrowed by a margin far above rounding, so the answer is always the
 * one the exact P gives. */
static inline int detaches(double u, double y, double K_dt, int linear)
{
    double lo = K_dt * (1 + y);
    double hi = y <= 1.7 ? K_dt * (1 + y + y * y) : HUGE_VAL;
    if (!linear) lo -= 0.5 * lo * lo;
    if (u < lo * (1 - 1e-12)) return 1;
    if (u >= hi * (1 + 1e-12)) return 0;
    double q = K_dt * exp(y);
    double P = linear ? (q < 1 ? q : 1) : -expm1(-q);
    return u < P;
}

/* Both loops visit a cell's adhesions through its order (state.h), the
 * attached ones first: each tests exactly the adhesions it may change, and
 * a change swaps the adhesion across the boundary of the attached prefix. */

int cc_stage_detach(cc_sim *sim)
{
    cc_state *st = &sim->st;
    /* A local copy of the stream stays in registers: stores to att and order
     * might alias the stream's state and force a reload per variate. */
    cc_rng stream = *cc_rng_of(sim->rng), *rng = &stream;
    size_t A = st->A;
    double K_dt = sim->P->K * sim->dt;
    int linear = sim->form == CC_PROBABILITY_LINEAR;
    int changed = 0;
    for (size_t j = 0; j < st->n; j++) {
        double x = st->x[j], pL = st->p[j] * st->L[j], kj = st->k[j];
        double inv_Fd = 1.0 / st->F_d[j];
        const double *r = st->r + j * A, *s = st->s + j * A;
        unsigned char *att = st->att + j * A;
        unsigned *order = st->order + j * A;
        /* Downwards, so the attached one swapped in from the end of the
         * prefix has been tested already. */
        for (size_t k = (size_t)st->attached[j]; k-- > 0;) {
            unsigned i = order[k];
            double f = kj * (s[i] - (x + pL * r[i]));
            if (detaches(cc_rng_uniform(rng), fabs(f) * inv_Fd, K_dt, linear)) {
                att[i] = 0;
                cc_sums_change(st, j, j * A + i, -1);
                size_t last = (size_t)st->attached[j];
                order[k] = order[last];
                order[last] = i;
                changed = 1;
            }
        }
    }
    *cc_rng_of(sim->rng) = stream;
    return changed;
}

void cc_stage_attach(cc_sim *sim)
{
    cc_state *st = &sim->st;
    cc_rng stream = *cc_rng_of(sim->rng), *rng = &stream; /* as in cc_stage_detach */
    size_t A = st->A;
    double P = cc_probability(sim->form, sim->P->K, sim->dt);
    for (size_t j = 0; j < st->n; j++) {
        double x = st->x[j], pL = st->p[j] * st->L[j];
        const double *r = st->r + j * A;
        double *s = st->s + j * A;
        unsigned char *att = st->att + j * A;
        unsigned *order = st->order + j * A;
        /* Upwards: the detached one swapped in from the start of the
         * detached part has been tested already. */
        for (size_t k = (size_t)st->attached[j]; k < A; k++) {
            unsigned i = order[k];
            if (cc_rng_uniform(rng) < P) {
                att[i] = 1;
                s[i] = x + pL * r[i]; /* anchored where it is: no force */
                size_t first = (size_t)st->attached[j];
                cc_sums_change(st, j, j * A + i, +1);
                order[k] = order[first];
                order[first] = i;
            }
        }
    }
    *cc_rng_of(sim->rng) = stream;
}
