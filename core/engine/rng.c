/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Seeding of the per-sample streams and their gsl_rng wrapper. A stream's
 * 256-bit state is filled by splitmix64 from a 64-bit key that hashes the
 * seed and the sample index together; distinct (seed, sample) keys give
 * statistically independent streams. */
#include "rng.h"

static uint64_t splitmix64(uint64_t *x)
{
    uint64_t z = (*x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

void cc_rng_seed(cc_rng *r, uint64_t seed, uint64_t sample)
{
    uint64_t a = seed, b = sample ^ 0xd1b54a32d192ed03ULL;
    uint64_t key = splitmix64(&a) ^ cc_rng_rotl(splitmix64(&b), 17);
    for (int i = 0; i < 4; i++)
        r->s[i] = splitmix64(&key);
    if ((r->s[0] | r->s[1] | r->s[2] | r->s[3]) == 0)
        r->s[0] = 1; /* the all-zero state is the one state xoshiro must avoid */
}

static void gsl_wrap_set(void *state, unsigned long seed)
{
    cc_rng_seed(state, seed, 0);
}
static unsigned long gsl_wrap_get(void *state)
{
    return (unsigned long)(cc_rng_next(state) >> 32);
}
static double gsl_wrap_get_double(void *state)
{
    return cc_rng_uniform(state);
}

static const gsl_rng_type cc_rng_gsl_type = {
    .name = "cellclutch-xoshiro256++",
    .max = 0xffffffffUL,
    .min = 0,
    .size = sizeof(cc_rng),
    .set = gsl_wrap_set,
    .get = gsl_wrap_get,
    .get_double = gsl_wrap_get_double,
};

gsl_rng *cc_rng_alloc(uint64_t seed, uint64_t sample)
{
    gsl_rng *g = gsl_rng_alloc(&cc_rng_gsl_type);
    if (g) cc_rng_seed(cc_rng_of(g), seed, sample);
    return g;
}
