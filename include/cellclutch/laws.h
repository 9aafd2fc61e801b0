/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The paper's laws (Deng et al. 2021; models/MODEL.md §5) as inline functions of
 * one cell or pair, for plugins to build their operations from: every
 * plugin that uses a law computes it the same way. Each returns a finite
 * value for any finite input, and a NaN input falls through to the value
 * that stops motion (0). */
#ifndef CELLCLUTCH_LAWS_H
#define CELLCLUTCH_LAWS_H

#include <float.h>
#include <math.h>

/* Eq 2, the speed-load law: f(T) = v_f for T <= 0, v_f (1 - T/T_s) for
 * 0 < T < T_s, 0 for T >= T_s. */
static inline double cc_law_speed_load(double T, double v_f, double T_s)
{
    if (T <= 0) return v_f;
    if (T < T_s) return v_f * (1.0 - T / T_s);
    return 0.0;
}

/* Eq 6, head stopping: g(F_h) = 1 for F_h >= 0, 1 + F_h/F_hs for
 * -F_hs < F_h < 0, 0 for F_h <= -F_hs. */
static inline double cc_law_head_factor(double F_h, double F_hs)
{
    if (F_h >= 0) return 1.0;
    if (F_h > -F_hs) return 1.0 + F_h / F_hs;
    return 0.0;
}

/* The exponent of Eq 7 is capped so that the rate stays finite for any
 * compression: exp(700) ~ 1e304 < DBL_MAX. A rate this large already makes
 * the event certain within any step, so the cap changes no outcome. */
#define CC_LAW_EXPONENT_MAX 700.0

/* Eq 7, the CIL rate K' exp(|t| / F_CIL) for the compression t of a
 * head-to-head spring; capped at DBL_MAX for a huge K'. */
static inline double cc_law_cil_rate(double compression, double K_prime, double F_CIL)
{
    double a = fmin(fabs(compression) / F_CIL, CC_LAW_EXPONENT_MAX);
    return fmin(K_prime * exp(a), DBL_MAX);
}

#endif
