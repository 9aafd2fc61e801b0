/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Truncated normal variates: plain rejection from GSL's Gaussian while the
 * interval holds a fair share of the mass, otherwise inversion of the CDF on
 * the retained range. */
#include "truncnorm.h"

#include <math.h>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>

static double clamp(double v, double lo, double hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

double cc_truncnorm(gsl_rng *rng, double mu, double sigma, double lo, double hi)
{
    if (!(sigma > 0)) return clamp(mu, lo, hi);
    double alpha = (lo - mu) / sigma, beta = (hi - mu) / sigma;
    /* An interval holding [-1, 0] or [0, 1] of the standard normal holds at
     * least 0.34 of its mass: rejection without evaluating the CDF (the
     * adhesion placements of Eq 3 are all such). */
    int wide = (alpha <= -1 && beta >= 0) || (alpha <= 0 && beta >= 1);
    if (wide || gsl_cdf_ugaussian_P(beta) - gsl_cdf_ugaussian_P(alpha) > 0.25) {
        for (;;) {
            double v = mu + gsl_ran_gaussian_ziggurat(rng, sigma);
            if (v >= lo && v <= hi) return v;
        }
    }
    /* Inversion; use the tail nearer the interval for accuracy. */
    double u = gsl_rng_uniform(rng);
    double v;
    if (alpha > 0) {
        double qa = gsl_cdf_ugaussian_Q(alpha), qb = gsl_cdf_ugaussian_Q(beta);
        v = mu + sigma * gsl_cdf_ugaussian_Qinv(qa - u * (qa - qb));
    } else {
        double pa = gsl_cdf_ugaussian_P(alpha), pb = gsl_cdf_ugaussian_P(beta);
        v = mu + sigma * gsl_cdf_ugaussian_Pinv(pa + u * (pb - pa));
    }
    return clamp(v, lo, hi);
}

void cc_truncnorm_moments(double mu, double sigma, double lo, double hi, double *mean,
                          double *variance)
{
    double a = (lo - mu) / sigma, b = (hi - mu) / sigma;
    double pa = gsl_ran_ugaussian_pdf(a), pb = gsl_ran_ugaussian_pdf(b);
    double z = gsl_cdf_ugaussian_P(b) - gsl_cdf_ugaussian_P(a);
    double m = (pa - pb) / z;
    *mean = mu + sigma * m;
    *variance = sigma * sigma * (1 + (a * pa - b * pb) / z - m * m);
}
