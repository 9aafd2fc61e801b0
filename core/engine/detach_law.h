/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The detachment decision of one adhesion in one step (Eq 4), settled by
 * bounds on e^y for nearly every variate and exactly for the rest: the
 * engine's detach loop (adhesions.c) and the benchmark's floor
 * (tests/bench/bench_step.c) make it the same way. */
#ifndef CC_DETACH_LAW_H
#define CC_DETACH_LAW_H

#include <math.h>
#include <stdint.h>

/* Eq 4: an attached adhesion with y = |f| / F_d detaches this step when its
 * uniform variate u < P(k_off dt), k_off dt = K dt e^y; P = min(1, k_off dt)
 * (linear) or 1 - e^-k_off dt (exact). With run.integrator: midstep, K dt
 * e^y is replaced by K dt times the mean of e^y along the step, y taken
 * linear in time from y0 (the force at the start of the step) to y (after
 * contraction): e^y0 (e^d - 1) / d with d = y - y0 [choice]. This is that
 * test done exactly, for the few variates the bounds below leave open;
 * K_dt is K times the adhesion's exposure (dt, or 3 dt / 2 for midstep's
 * recent attachments). */
static __attribute__((noinline, unused)) int cc_detaches_exactly(uint64_t bits, double y0, double y,
                                                                 double K_dt, int linear)
{
    double u = (double)(bits >> 11) * 0x1.0p-53; /* as cc_rng_uniform */
    double d = y - y0;
    double q = K_dt * exp(y0) * (d == 0 ? 1 : expm1(d) / d);
    double P = linear ? (q < 1 ? q : 1) : -expm1(-q);
    return u < P;
}

/* The same test, settled without exp for nearly every variate. In units of
 * K dt (w = u / (K dt)): e^y <= 1 + y + y^2 for 0 <= y <= 1.7 and P <=
 * k_off dt, so w >= 1 + y + y^2 means it stays; e^y >= 1 + y, and 1 - e^-q
 * >= q - q^2 / 2, so w below (1 + y) (or its exact-form bound) means it
 * detaches. Averaged over a step along which y runs linearly from y0 to y,
 * the same bounds hold with the means of y and y^2: (y0 + y) / 2 and (y0^2
 * + y0 y + y^2) / 3. Each bound is narrowed by a margin far above rounding
 * (1e-11 absolute on a bound >= 1, 1e-12 relative), so the answer is always
 * the one cc_detaches_exactly gives. Both bounds are compared without a branch
 * (the answer is a coin toss the predictor cannot learn); only the rare
 * open case branches. `linear` and `midstep` are constants where this is
 * inlined; without midstep y0 is y. */
static inline __attribute__((always_inline)) int
cc_detaches(uint64_t bits, double w, double y0, double y, double K_dt, int linear, int midstep)
{
    double mean_y = midstep ? 0.5 * (y0 + y) : y;
    /* times 1/3, not over 3: no division in the loop, and a rounding
     * difference far inside the margins, so the same answers */
    double mean_y2 = midstep ? (y0 * y0 + y0 * y + y * y) * (1.0 / 3) : y * y;
    double t = 1 + mean_y;
    double lo = linear ? t : t * (1 - 0.5 * K_dt * t);
    int stays = (!midstep | (y0 <= 1.7)) & (y <= 1.7) & (w >= t + mean_y2 + 1e-11);
    int goes = w < lo * (1 - 1e-12);
    if (__builtin_expect(stays + goes == 0, 0))
        return cc_detaches_exactly(bits, y0, y, K_dt, linear);
    return goes;
}

#endif
