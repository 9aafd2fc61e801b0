/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Random streams. Every sample owns one stream, derived only from
 * (seed, sample), so a result never depends on thread count or on which
 * process ran which sample. The stream is a xoshiro256++ generator: inlined
 * for the per-adhesion hot loops, and wrapped as a gsl_rng so that GSL's
 * distributions draw from the same stream everywhere else. */
#ifndef CC_RNG_H
#define CC_RNG_H

#include <math.h>
#include <stdint.h>

#include <gsl/gsl_rng.h>

typedef struct cc_rng {
    uint64_t s[4];
} cc_rng;

/* A gsl_rng whose state is a cc_rng seeded from (seed, sample). */
gsl_rng *cc_rng_alloc(uint64_t seed, uint64_t sample);
void cc_rng_seed(cc_rng *r, uint64_t seed, uint64_t sample);

/* The stream inside a gsl_rng made by cc_rng_alloc. */
static inline cc_rng *cc_rng_of(gsl_rng *g)
{
    return (cc_rng *)g->state;
}

static inline uint64_t cc_rng_rotl(uint64_t x, int k)
{
    return (x << k) | (x >> (64 - k));
}

/* xoshiro256++ (Blackman & Vigna 2019). */
static inline uint64_t cc_rng_next(cc_rng *r)
{
    uint64_t *s = r->s;
    uint64_t result = cc_rng_rotl(s[0] + s[3], 23) + s[0];
    uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = cc_rng_rotl(s[3], 45);
    return result;
}

/* Uniform on [0, 1) with 53 random bits. */
static inline double cc_rng_uniform(cc_rng *r)
{
    return (double)(cc_rng_next(r) >> 11) * 0x1.0p-53;
}

/* The largest 64-bit variate whose uniform is below P: bits <= T exactly
 * when cc_rng_uniform's (bits >> 11) 2^-53 < P, that is when bits >> 11 <
 * ceil(P 2^53), so a test u < P is one integer compare. P >= 1 takes every
 * variate; P <= 0 is taken as the smallest nonzero P (one variate in 2^64),
 * since a test of it never runs: its rates are positive. */
static inline uint64_t cc_rng_threshold(double P)
{
    if (!(P > 0)) return 0;
    if (P >= 1) return UINT64_MAX;
    return ((uint64_t)ceil(ldexp(P, 53)) << 11) - 1;
}

#endif
