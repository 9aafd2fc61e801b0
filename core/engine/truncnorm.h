/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The normal distribution truncated to an interval (Eq 3 placement, Eq 7
 * relocation). */
#ifndef CC_TRUNCNORM_H
#define CC_TRUNCNORM_H

#include <gsl/gsl_rng.h>

/* A draw from N(mu, sigma) conditioned on [lo, hi] (lo < hi). sigma = 0
 * gives mu clamped into [lo, hi]. */
double cc_truncnorm(gsl_rng *rng, double mu, double sigma, double lo, double hi);

/* Mean and variance of that distribution (for tests and checks). */
void cc_truncnorm_moments(double mu, double sigma, double lo, double hi, double *mean,
                          double *variance);

#endif
