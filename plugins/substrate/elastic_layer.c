/* SPDX-License-Identifier: GPL-3.0-or-later */
/* elastic_layer: a thin elastic layer on a rigid base (models/MODEL.md §8.1).
 * The layer has membrane stiffness E_h (Young's modulus times thickness, nN)
 * and is anchored to its base with stiffness kappa (nN/µm^2); its
 * displacement u(x) under point forces F_i at the anchors a_i minimises
 *   ∫ [ (E_h/2) u'^2 + (kappa/2) u^2 ] dx - Σ F_i u(a_i),
 * whose point-force response decays as e^{-|x - a|/λ}, λ = sqrt(E_h/kappa).
 * layer_stiffness gives the continuum's exact stiffness at the anchors
 * (every other point relaxed), layer_displacement the relaxed field between
 * and beyond them. An optional gradient E_h(x) = max(E_h_min, E_h + slope x)
 * acts through the layer only: every cell keeps the model's k and F_d. */
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

/* The ranges of E_h and E_h_min (nN) and of kappa (nN/µm^2), and the
 * longest decay length sqrt(E_h/kappa) (µm): a layer that long is as good
 * as unanchored, and its stiffness on points a merge distance apart
 * (1e-6 µm) would be singular to rounding. Within them K stays finite and
 * positive definite to rounding for any spacing the host hands over. */
#define LAYER_E_H_MIN    1e-6
#define LAYER_E_H_MAX    1e9
#define LAYER_KAPPA_MIN  1e-9
#define LAYER_KAPPA_MAX  1e9
#define LAYER_LAMBDA_MAX 1e6
/* The smallest spacing t = (a_{i+1} - a_i)/λ the stiffness uses; only
 * points far closer than the host's merge distance come near it. */
#define LAYER_T_MIN 1e-150

typedef struct elastic_layer_config {
    double E_h;     /* nN */
    double kappa;   /* nN/um^2 */
    double slope;   /* nN/um */
    double E_h_min; /* nN; NAN: 1e-3 E_h */
} elastic_layer_config;

static const cc_param_spec elastic_layer_params[] = {
    {
        .name = "E_h",
        .type = CC_PARAM_REAL,
        .offset = offsetof(elastic_layer_config, E_h),
        .default_value = 100,
        .min = LAYER_E_H_MIN,
        .max = LAYER_E_H_MAX,
        .flags = 0,
        .unit = "nN",
        .help = "Membrane stiffness of the layer (Young's modulus times thickness) at x = 0; "
                "with kappa = 1 the default 100 gives a decay length sqrt(E_h/kappa) = 10 um "
                "and a point stiffness 2 sqrt(kappa E_h) = 20 nN/um, 20 times the adhesion "
                "stiffness k = 1 nN/um [choice].",
    },
    {
        .name = "kappa",
        .type = CC_PARAM_REAL,
        .offset = offsetof(elastic_layer_config, kappa),
        .default_value = 1,
        .min = LAYER_KAPPA_MIN,
        .max = LAYER_KAPPA_MAX,
        .flags = 0,
        .unit = "nN/um^2",
        .help = "Stiffness per length of the layer's anchoring to its rigid base [choice]; "
                "E_h and kappa large together approach a rigid substrate.",
    },
    {
        .name = "slope",
        .type = CC_PARAM_REAL,
        .offset = offsetof(elastic_layer_config, slope),
        .default_value = 0,
        .min = -HUGE_VAL,
        .max = HUGE_VAL,
        .flags = CC_PARAM_MIN_EXCLUSIVE | CC_PARAM_MAX_EXCLUSIVE,
        .unit = "nN/um",
        .help = "Gradient of the membrane stiffness, E_h(x) = max(E_h_min, E_h + slope x); "
                "0 (default): a uniform layer.",
    },
    {
        .name = "E_h_min",
        .type = CC_PARAM_REAL,
        .offset = offsetof(elastic_layer_config, E_h_min),
        .min = LAYER_E_H_MIN,
        .max = LAYER_E_H_MAX,
        .flags = CC_PARAM_OPTIONAL,
        .unit = "nN",
        .help = "Floor of the membrane stiffness far down a gradient; default 1e-3 E_h, a "
                "decay length sqrt(1e-3) of the one at x = 0 [choice].",
    },
};

typedef struct elastic_layer_instance {
    double E_h, slope, E_h_min;
    double E_h_cap;    /* the largest E_h(x), nN: decay length LAYER_LAMBDA_MAX at most */
    double sqrt_kappa; /* sqrt(nN)/um */
    double k, F_d;     /* the model's adhesion stiffness (nN/um) and detachment force (nN) */
    double scale0, inv_lambda0; /* a uniform layer's stiffness scale and 1/λ */
} elastic_layer_instance;

static int positive_finite(double v)
{
    return isfinite(v) && v > 0;
}

static double layer_E_h(const elastic_layer_instance *self, double x);
static double layer_lambda(const elastic_layer_instance *self, double E_h);
static double layer_scale(const elastic_layer_instance *self, double E_h);

static int elastic_layer_create(const void *config, const cc_params *model, const cc_host *host,
                                void **instance, cc_error *err)
{
    const elastic_layer_config *cfg = config;
    (void)host;
    if (!model) return cc_error_set(err, "no model parameters given");
    if (!positive_finite(model->k))
        return cc_error_set(err, "params.k must be finite and > 0 (got %g)", model->k);
    if (!positive_finite(model->F_d))
        return cc_error_set(err, "params.F_d must be finite and > 0 (got %g)", model->F_d);
    if (!(cfg->E_h >= LAYER_E_H_MIN && cfg->E_h <= LAYER_E_H_MAX))
        return cc_error_set(err, "`E_h` must be in [%g, %g] nN (got %g)", LAYER_E_H_MIN,
                            LAYER_E_H_MAX, cfg->E_h);
    if (!(cfg->kappa >= LAYER_KAPPA_MIN && cfg->kappa <= LAYER_KAPPA_MAX))
        return cc_error_set(err, "`kappa` must be in [%g, %g] nN/um^2 (got %g)", LAYER_KAPPA_MIN,
                            LAYER_KAPPA_MAX, cfg->kappa);
    if (!isfinite(cfg->slope))
        return cc_error_set(err, "`slope` must be finite (got %g)", cfg->slope);
    /* the default, 1e-3 E_h, kept in range for the smallest E_h */
    double E_h_min = isnan(cfg->E_h_min) ? fmax(1e-3 * cfg->E_h, LAYER_E_H_MIN) : cfg->E_h_min;
    if (!(E_h_min >= LAYER_E_H_MIN && E_h_min <= LAYER_E_H_MAX))
        return cc_error_set(err, "`E_h_min` must be in [%g, %g] nN (got %g)", LAYER_E_H_MIN,
                            LAYER_E_H_MAX, E_h_min);
    /* The stiffest the layer gets: E_h(x) saturates where its decay length
     * would pass LAYER_LAMBDA_MAX [choice]; E_h and E_h_min must be below. */
    double E_h_cap = fmin(LAYER_E_H_MAX, cfg->kappa * LAYER_LAMBDA_MAX * LAYER_LAMBDA_MAX);
    if (!(fmax(cfg->E_h, E_h_min) <= E_h_cap))
        return cc_error_set(err,
                            "`kappa` = %g nN/um^2 leaves the layer unanchored: its decay length "
                            "sqrt(E_h/kappa) is %g um, more than %g um; raise `kappa` (or lower "
                            "`E_h`, `E_h_min`)",
                            cfg->kappa, sqrt(fmax(cfg->E_h, E_h_min) / cfg->kappa),
                            LAYER_LAMBDA_MAX);
    elastic_layer_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->E_h = cfg->E_h;
    self->slope = cfg->slope;
    self->E_h_min = E_h_min;
    self->E_h_cap = E_h_cap;
    self->sqrt_kappa = sqrt(cfg->kappa);
    self->k = model->k;
    self->F_d = model->F_d;
    self->scale0 = layer_scale(self, layer_E_h(self, 0));
    self->inv_lambda0 = 1 / layer_lambda(self, layer_E_h(self, 0));
    *instance = self;
    return 0;
}

static void elastic_layer_destroy(void *instance)
{
    free(instance);
}

/* k and F_d are the model's everywhere: a gradient of E_h acts through the
 * layer's displacement, never through the adhesions. */
static void elastic_layer_evaluate(void *instance, size_t n, const double *x, double *k,
                                   double *F_d)
{
    const elastic_layer_instance *self = instance;
    (void)x;
    for (size_t j = 0; j < n; ++j) {
        k[j] = self->k;
        F_d[j] = self->F_d;
    }
}

/* E_h(x) = max(E_h_min, E_h + slope x), at most E_h_cap, for any x. */
static double layer_E_h(const elastic_layer_instance *self, double x)
{
    double v = self->slope == 0 ? self->E_h : self->E_h + self->slope * x;
    return v > self->E_h_min ? fmin(v, self->E_h_cap) : self->E_h_min;
}

/* The decay length λ = sqrt(E_h/kappa) (µm) of a stretch of membrane
 * stiffness E_h, and its stiffness scale s = sqrt(kappa E_h) = E_h/λ
 * (nN/µm), each through square roots so that neither under- nor overflows. */
static double layer_lambda(const elastic_layer_instance *self, double E_h)
{
    return sqrt(E_h) / self->sqrt_kappa;
}

static double layer_scale(const elastic_layer_instance *self, double E_h)
{
    return sqrt(E_h) * self->sqrt_kappa;
}

/* The midpoint of [lo, hi], without overflow. */
static double layer_midpoint(double lo, double hi)
{
    return 0.5 * lo + 0.5 * hi;
}

/* e^{-t} and expm1(-2t) for t >= 0 from one call of the library: through
 * expm1(-t) for small t (no cancellation in expm1(-2t) = g (2 + g)), else
 * through e^{-t} (1 - e^{-2t} >= 1 - e^{-1}: no cancellation either). */
static void layer_decay(double t, double *e, double *em2)
{
    if (t < 0.5) {
        double g = expm1(-t);
        *e = 1 + g;
        *em2 = g * (2 + g);
    } else {
        double x = exp(-t);
        *e = x;
        *em2 = (x - 1) * (x + 1);
    }
}

/* The stiffness scale s and 1/λ of the stretch [lo, hi] (E_h at its
 * midpoint); a uniform layer's from the instance. */
static void layer_stretch(const elastic_layer_instance *self, double lo, double hi, double *s,
                          double *inv_lambda)
{
    if (self->slope == 0) {
        *s = self->scale0;
        *inv_lambda = self->inv_lambda0;
        return;
    }
    double E_h = layer_E_h(self, layer_midpoint(lo, hi));
    *s = layer_scale(self, E_h);
    *inv_lambda = 1 / layer_lambda(self, E_h);
}

/* The stiffness scale s at an end point x (E_h there). */
static double layer_end_scale(const elastic_layer_instance *self, double x)
{
    return self->slope == 0 ? self->scale0 : layer_scale(self, layer_E_h(self, x));
}

/* K at the points: each interval [a_i, a_{i+1}] of its own λ_i, s_i (E_h at
 * its midpoint) adds s_i coth(t_i) to both its points and -s_i / sinh(t_i)
 * between them, t_i = (a_{i+1} - a_i)/λ_i; each outer half-line adds s at
 * its end point (E_h there). coth and 1/sinh through e^{-t} and
 * expm1(-2t): accurate for small t, no overflow for large t. diag[i]
 * depends only on a[i-1], a[i], a[i+1] and off[i] only on a[i], a[i+1]
 * (the locality kinds.h asks for). */
static void elastic_layer_stiffness(void *instance, size_t m, const double *a, double *diag,
                                    double *off)
{
    const elastic_layer_instance *self = instance;
    if (m == 0) return; /* nothing to write (the host always gives m >= 1) */
    diag[0] = layer_end_scale(self, a[0]);
    for (size_t i = 1; i < m; ++i)
        diag[i] = 0;
    diag[m - 1] += layer_end_scale(self, a[m - 1]);
    for (size_t i = 0; i + 1 < m; ++i) {
        double s, inv_lambda, e, em2;
        layer_stretch(self, a[i], a[i + 1], &s, &inv_lambda);
        double t = (a[i + 1] - a[i]) * inv_lambda;
        if (!(t > LAYER_T_MIN)) t = LAYER_T_MIN;
        layer_decay(t, &e, &em2); /* em2 in [-1, 0) */
        double per = -s / em2;
        double coth = (2 + em2) * per; /* s coth(t) */
        diag[i] += coth;
        diag[i + 1] += coth;
        off[i] = -(2 * e * per); /* -s / sinh(t) */
    }
}

/* The first index i with a[i] > x (m when none): a[i-1] <= x < a[i].
 * Halving a window [base, base + len) that holds it, without branches. */
static size_t layer_upper_bound(size_t m, const double *a, double x)
{
    if (m == 0) return 0;
    const double *base = a;
    size_t len = m;
    while (len > 1) {
        size_t half = len / 2;
        base = base[half - 1] <= x ? base + half : base;
        len -= half;
    }
    return (size_t)(base - a) + (base[0] <= x);
}

/* u at x in (a_i, a_{i+1}) on a stretch of decay length λ:
 * [u_i sinh(q) + u_{i+1} sinh(p)] / sinh(p + q), p = (x - a_i)/λ,
 * q = (a_{i+1} - x)/λ, with sinh(q)/sinh(p + q) = e^{-p} expm1(-2q) /
 * expm1(-2(p + q)): no overflow for any p, q; and expm1(-2(p + q)) =
 * E_p + E_q + E_p E_q of E = expm1(-2p), expm1(-2q), each in [-1, 0]. */
static double layer_between(double lo, double hi, double u_lo, double u_hi, double inv_lambda,
                            double x)
{
    double p = (x - lo) * inv_lambda, q = (hi - x) * inv_lambda;
    double ep, e2p, eq, e2q;
    layer_decay(p, &ep, &e2p);
    layer_decay(q, &eq, &e2q);
    double em2 = e2p + e2q + e2p * e2q;
    if (!(em2 < 0)) { /* p + q underflowed: the stretch is straight */
        double w = (x - lo) / (hi - lo);
        return (1 - w) * u_lo + w * u_hi;
    }
    return (ep * e2q * u_lo + eq * e2p * u_hi) / em2;
}

static void elastic_layer_displacement(void *instance, size_t m, const double *a, const double *u,
                                       size_t n, const double *x, double *out)
{
    const elastic_layer_instance *self = instance;
    for (size_t q = 0; q < n; ++q) {
        double xq = x[q];
        if (m == 0 || isnan(xq)) { /* no force anywhere, or nowhere */
            out[q] = 0;
            continue;
        }
        size_t i = layer_upper_bound(m, a, xq);
        if (i == 0) { /* left of a_0: decays with a_0's λ */
            double lambda = layer_lambda(self, layer_E_h(self, a[0]));
            out[q] = u[0] * exp(-(a[0] - xq) / lambda);
        } else if (a[i - 1] == xq) {
            out[q] = u[i - 1];
        } else if (i == m) { /* right of a_{m-1}: decays with its λ */
            double lambda = layer_lambda(self, layer_E_h(self, a[m - 1]));
            out[q] = u[m - 1] * exp(-(xq - a[m - 1]) / lambda);
        } else {
            double s, inv_lambda;
            layer_stretch(self, a[i - 1], a[i], &s, &inv_lambda);
            out[q] = layer_between(a[i - 1], a[i], u[i - 1], u[i], inv_lambda, xq);
        }
    }
}

static const cc_substrate_ops elastic_layer_ops = {
    .size = sizeof(cc_substrate_ops),
    .flags = CC_SUBSTRATE_UNIFORM, /* k and F_d never depend on x, even with a gradient */
    .evaluate = elastic_layer_evaluate,
    .layer_stiffness = elastic_layer_stiffness,
    .layer_displacement = elastic_layer_displacement,
};

static const cc_plugin_descriptor elastic_layer_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SUBSTRATE,
    .name = "elastic_layer",
    .summary = "Thin elastic layer on a rigid base, displaced by the adhesions; k and F_d uniform",
    .params = elastic_layer_params,
    .n_params = sizeof elastic_layer_params / sizeof elastic_layer_params[0],
    .config_size = sizeof(elastic_layer_config),
    .create = elastic_layer_create,
    .destroy = elastic_layer_destroy,
    .ops = &elastic_layer_ops,
};

CC_PLUGIN_EXPORT(&elastic_layer_descriptor)
