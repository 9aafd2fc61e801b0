/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Known answers of the elastic_layer substrate (models/MODEL.md §8.1): its
 * stiffness at the points and its displacement field against the continuum's
 * point-force response G(x) = F e^{-|x|/λ} / (2 sqrt(kappa E_h)) and its
 * superpositions; K's structure (symmetric, tridiagonal, positive definite,
 * off-diagonals <= 0) over spacings from 1e-7 λ to 1e6 λ; the E_h gradient
 * (its uniform limit bit for bit, its direction, its convergence under
 * refinement); the checks of create; the numbers the help and
 * models/MODEL.md §8.1 quote. */
#include <math.h>
#include <string.h>

#include <gsl/gsl_linalg.h>
#include <gsl/gsl_rng.h>

#include "cellclutch/cellclutch.h"
#include "model_schema.h"
#include "paper_params.h"
#include "plugin_registry.h"
#include "test_util.h"

#define COUNT(a)   (sizeof(a) / sizeof((a)[0]))
#define MAX_POINTS 1100

typedef union layer_config {
    max_align_t align;
    unsigned char bytes[256];
} layer_config;

static const cc_plugin_descriptor *layer_descriptor(void)
{
    for (size_t i = 0; cc_static_plugins[i].entry; ++i)
        if (strcmp(cc_static_plugins[i].kind, "substrate") == 0 &&
            strcmp(cc_static_plugins[i].name, "elastic_layer") == 0)
            return cc_static_plugins[i].entry(0);
    ck_abort_msg("substrate/elastic_layer is not in the static table");
    return NULL;
}

static const cc_substrate_ops *layer_ops(void)
{
    return layer_descriptor()->ops;
}

static void set_key(layer_config *cfg, const char *key, double value)
{
    const cc_plugin_descriptor *d = layer_descriptor();
    for (size_t i = 0; i < d->n_params; ++i)
        if (strcmp(d->params[i].name, key) == 0) {
            ck_assert_int_eq(d->params[i].type, CC_PARAM_REAL);
            memcpy(cfg->bytes + d->params[i].offset, &value, sizeof value);
            return;
        }
    ck_abort_msg("elastic_layer has no parameter `%s`", key);
}

/* The config the host fills from a YAML block that sets these four keys
 * (E_h_min NAN: left to its default). */
static layer_config layer_config_of(double E_h, double kappa, double slope, double E_h_min)
{
    const cc_plugin_descriptor *d = layer_descriptor();
    layer_config cfg;
    ck_assert_uint_le(d->config_size, sizeof cfg.bytes);
    memset(&cfg, 0, sizeof cfg);
    set_key(&cfg, "E_h", E_h);
    set_key(&cfg, "kappa", kappa);
    set_key(&cfg, "slope", slope);
    set_key(&cfg, "E_h_min", E_h_min);
    return cfg;
}

static const cc_host test_host = {.size = sizeof(cc_host)};

static int layer_try(const layer_config *cfg, void **inst, cc_error *err)
{
    err->message[0] = '\0';
    cc_params table1 = cc_test_paper_params();
    return layer_descriptor()->create(cfg, &table1, &test_host, inst, err);
}

static void *layer_new(double E_h, double kappa, double slope, double E_h_min)
{
    layer_config cfg = layer_config_of(E_h, kappa, slope, E_h_min);
    void *inst = NULL;
    cc_error err;
    ck_assert_msg(layer_try(&cfg, &inst, &err) == 0, "create failed: %s", err.message);
    return inst;
}

static void layer_free(void *inst)
{
    layer_descriptor()->destroy(inst);
}

/* The point-force response of a uniform layer at distance x from the force. */
static double green(double F, double x, double E_h, double kappa)
{
    return F * exp(-fabs(x) / sqrt(E_h / kappa)) / (2 * sqrt(kappa * E_h));
}

/* Solve K u = F for the layer's K at the points a (GSL's symmetric
 * tridiagonal solver; m >= 2). */
static void layer_solve(void *inst, size_t m, const double *a, const double *F, double *u)
{
    static double diag[MAX_POINTS], off[MAX_POINTS], rhs[MAX_POINTS];
    ck_assert_uint_ge(m, 2);
    ck_assert_uint_le(m, MAX_POINTS);
    layer_ops()->layer_stiffness(inst, m, a, diag, off);
    memcpy(rhs, F, m * sizeof F[0]);
    gsl_vector_view d = gsl_vector_view_array(diag, m), o = gsl_vector_view_array(off, m - 1),
                    b = gsl_vector_view_array(rhs, m), x = gsl_vector_view_array(u, m);
    ck_assert_int_eq(gsl_linalg_solve_symm_tridiag(&d.vector, &o.vector, &b.vector, &x.vector), 0);
}

/* The superposition Σ_j G(x - a_j; F_j) of the point forces. */
static double superposed(size_t m, const double *a, const double *F, double x, double E_h,
                         double kappa)
{
    double u = 0;
    for (size_t j = 0; j < m; ++j)
        u += green(F[j], x - a[j], E_h, kappa);
    return u;
}

static double max_abs(size_t n, const double *v)
{
    double r = 0;
    for (size_t i = 0; i < n; ++i)
        r = fmax(r, fabs(v[i]));
    return r;
}

/* ---- the descriptor and evaluate ----------------------------------------- */

START_TEST(test_descriptor)
{
    const cc_plugin_descriptor *d = layer_descriptor();
    const cc_substrate_ops *ops = layer_ops();
    ck_assert_uint_eq(ops->size, sizeof(cc_substrate_ops));
    ck_assert_ptr_nonnull(ops->layer_stiffness);
    ck_assert_ptr_nonnull(ops->layer_displacement);
    ck_assert(ops->flags & CC_SUBSTRATE_UNIFORM);
    ck_assert_ptr_nonnull(d->destroy);

    /* evaluate: the model's k and F_d everywhere, with or without a gradient */
    cc_params p = cc_test_paper_params();
    p.k = 2.5;
    p.F_d = 0.6;
    layer_config cfg = layer_config_of(100, 1, 3, NAN);
    void *inst = NULL;
    cc_error err;
    ck_assert_msg(layer_descriptor()->create(&cfg, &p, &test_host, &inst, &err) == 0, "%s",
                  err.message);
    const double x[] = {-1e4, -3, 0, 7, 1e4};
    double k[COUNT(x) + 1], Fd[COUNT(x) + 1];
    k[COUNT(x)] = Fd[COUNT(x)] = -1;
    ops->evaluate(inst, COUNT(x), x, k, Fd);
    for (size_t j = 0; j < COUNT(x); ++j) {
        ck_assert_double_eq(k[j], 2.5);
        ck_assert_double_eq(Fd[j], 0.6);
    }
    ck_assert_double_eq(k[COUNT(x)], -1);
    ck_assert_double_eq(Fd[COUNT(x)], -1);
    layer_free(inst);
}
END_TEST

/* ---- 1: one point, the Green's function ---------------------------------- */

START_TEST(test_green_function)
{
    static const double layers[][2] = {{100, 1}, {3, 0.2}, {1e4, 50}};
    for (size_t c = 0; c < COUNT(layers); ++c) {
        double E_h = layers[c][0], kappa = layers[c][1], lambda = sqrt(E_h / kappa);
        void *inst = layer_new(E_h, kappa, 0, NAN);
        const double a = 7.3, F = 0.8;
        double diag, off = -12345;
        layer_ops()->layer_stiffness(inst, 1, &a, &diag, &off);
        ck_assert_double_eq(off, -12345); /* m = 1: no off-diagonal written */
        double u = F / diag, expect = F / (2 * sqrt(kappa * E_h));
        ck_assert_msg(fabs(u - expect) <= 1e-12 * expect, "E_h %g kappa %g: u %.17g, G(0) %.17g",
                      E_h, kappa, u, expect);

        enum { NX = 401 };
        double x[NX], out[NX + 1];
        for (int q = 0; q < NX; ++q) /* a - 20 λ ... a + 20 λ, a itself included */
            x[(q * 7) % NX] = a + (q - NX / 2) * (20 * lambda / (NX / 2));
        out[NX] = 777;
        layer_ops()->layer_displacement(inst, 1, &a, &u, NX, x, out);
        ck_assert_double_eq(out[NX], 777);
        for (int q = 0; q < NX; ++q) {
            double g = green(F, x[q] - a, E_h, kappa);
            ck_assert_msg(fabs(out[q] - g) <= 1e-12 * g, "x %g: u %.17g, G %.17g", x[q], out[q], g);
        }
        layer_free(inst);
    }
}
END_TEST

/* ---- 2: two forces, superposition ---------------------------------------- */

START_TEST(test_two_forces)
{
    const double E_h = 40, kappa = 2.5, lambda = sqrt(E_h / kappa);
    static const double spacing[] = {1e-3, 1e-2, 0.1, 0.5, 1, 3, 10, 50}; /* d / λ */
    void *inst = layer_new(E_h, kappa, 0, NAN);
    for (size_t c = 0; c < COUNT(spacing); ++c) {
        const double a[2] = {-3.1, -3.1 + spacing[c] * lambda}, F[2] = {1.3, -0.7};
        double diag[2], off[1];
        layer_ops()->layer_stiffness(inst, 2, a, diag, off);
        double det = diag[0] * diag[1] - off[0] * off[0];
        double u[2] = {(diag[1] * F[0] - off[0] * F[1]) / det,
                       (diag[0] * F[1] - off[0] * F[0]) / det};
        double scale = max_abs(2, u);
        for (int i = 0; i < 2; ++i) {
            double s = superposed(2, a, F, a[i], E_h, kappa);
            ck_assert_msg(fabs(u[i] - s) <= 1e-11 * scale, "d/λ %g, point %d: u %.17g, sum %.17g",
                          spacing[c], i, u[i], s);
        }
        enum { NX = 301 };
        double x[NX], out[NX];
        double lo = a[0] - 5 * lambda, hi = a[1] + 5 * lambda;
        for (int q = 0; q < NX; ++q)
            x[q] = lo + (hi - lo) * q / (NX - 1);
        x[7] = 0.5 * (a[0] + a[1]); /* at least one x between the points */
        layer_ops()->layer_displacement(inst, 2, a, u, NX, x, out);
        for (int q = 0; q < NX; ++q) {
            double s = superposed(2, a, F, x[q], E_h, kappa);
            ck_assert_msg(fabs(out[q] - s) <= 1e-11 * scale, "d/λ %g, x %g: u %.17g, sum %.17g",
                          spacing[c], x[q], out[q], s);
        }
    }
    layer_free(inst);
}
END_TEST

/* ---- 3: many points, against the dense superposition --------------------- */

static int compare_doubles(const void *p, const void *q)
{
    double a = *(const double *)p, b = *(const double *)q;
    return (a > b) - (a < b);
}

/* m random, distinct, sorted points in [lo, hi]. */
static void random_points(gsl_rng *rng, size_t m, double lo, double hi, double *a)
{
    for (;;) {
        for (size_t i = 0; i < m; ++i)
            a[i] = lo + (hi - lo) * gsl_rng_uniform(rng);
        qsort(a, m, sizeof a[0], compare_doubles);
        size_t i = 1;
        while (i < m && a[i] > a[i - 1])
            ++i;
        if (i >= m) return;
    }
}

START_TEST(test_many_points)
{
    static const size_t sizes[] = {2, 3, 5, 20, 50, 200, 200};
    static const double layers[][2] = {{100, 1}, {2, 0.5}};
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 20261217);
    static double a[MAX_POINTS], F[MAX_POINTS], u[MAX_POINTS];
    enum { NX = 500 };
    double x[NX], out[NX];
    for (size_t c = 0; c < COUNT(layers); ++c) {
        double E_h = layers[c][0], kappa = layers[c][1], lambda = sqrt(E_h / kappa);
        void *inst = layer_new(E_h, kappa, 0, NAN);
        for (size_t r = 0; r < COUNT(sizes); ++r) {
            size_t m = sizes[r];
            double width = (r % 2 ? 2 : 20) * lambda; /* crowded, then spread */
            random_points(rng, m, -width / 2, width / 2, a);
            for (size_t i = 0; i < m; ++i)
                F[i] = 2 * gsl_rng_uniform(rng) - 1;
            layer_solve(inst, m, a, F, u);
            double scale = max_abs(m, u);
            for (size_t i = 0; i < m; ++i) {
                double s = superposed(m, a, F, a[i], E_h, kappa);
                ck_assert_msg(fabs(u[i] - s) <= 2e-11 * scale,
                              "m %zu, point %zu: u %.17g, sum %.17g (scale %g)", m, i, u[i], s,
                              scale);
            }
            for (int q = 0; q < NX; ++q) /* any order, beyond the ends too */
                x[q] = (gsl_rng_uniform(rng) - 0.5) * 1.5 * width;
            layer_ops()->layer_displacement(inst, m, a, u, NX, x, out);
            for (int q = 0; q < NX; ++q) {
                double s = superposed(m, a, F, x[q], E_h, kappa);
                ck_assert_msg(fabs(out[q] - s) <= 2e-11 * scale,
                              "m %zu, x %g: u %.17g, sum %.17g (scale %g)", m, x[q], out[q], s,
                              scale);
            }
        }
        layer_free(inst);
    }
    gsl_rng_free(rng);
}
END_TEST

/* ---- 4: K's structure over every scale of spacing ------------------------ */

/* Assert K (diag, off of m points) is finite, has off <= 0, and is positive
 * definite: every pivot of its LDLᵀ (the ratios of leading minors) > 0, and
 * GSL's Cholesky of the dense symmetric matrix succeeds. */
static void assert_spd(size_t m, const double *diag, const double *off, const char *what)
{
    double pivot = 0;
    for (size_t i = 0; i < m; ++i) {
        ck_assert_msg(isfinite(diag[i]) && diag[i] > 0, "%s: diag[%zu] = %g", what, i, diag[i]);
        if (i + 1 < m)
            ck_assert_msg(isfinite(off[i]) && off[i] <= 0, "%s: off[%zu] = %g", what, i, off[i]);
        pivot = i ? diag[i] - off[i - 1] * off[i - 1] / pivot : diag[0];
        ck_assert_msg(pivot > 0, "%s: leading minor %zu not positive (pivot %g)", what, i + 1,
                      pivot);
    }
    gsl_matrix *K = gsl_matrix_calloc(m, m);
    for (size_t i = 0; i < m; ++i) {
        gsl_matrix_set(K, i, i, diag[i]);
        if (i + 1 < m) {
            gsl_matrix_set(K, i, i + 1, off[i]);
            gsl_matrix_set(K, i + 1, i, off[i]);
        }
    }
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    int rc = gsl_linalg_cholesky_decomp1(K);
    gsl_set_error_handler(old);
    ck_assert_msg(rc == 0, "%s: Cholesky of the dense K failed (%d)", what, rc);
    gsl_matrix_free(K);
}

START_TEST(test_stiffness_structure)
{
    static const double spacing[] = {1e-7, 1e-5, 1e-3, 0.1, 1, 10, 700, 1e3, 1e6}; /* d / λ */
    const double E_h = 100, kappa = 1, lambda = 10, s = 10;
    void *inst = layer_new(E_h, kappa, 0, NAN);
    enum { M = 12 };
    double a[M], diag[M], off[M];
    char what[64];
    for (size_t c = 0; c < COUNT(spacing); ++c) { /* evenly spaced */
        double d = spacing[c] * lambda;
        for (int i = 0; i < M; ++i)
            a[i] = 50 + i * d;
        layer_ops()->layer_stiffness(inst, M, a, diag, off);
        snprintf(what, sizeof what, "spacing %g λ", spacing[c]);
        assert_spd(M, diag, off, what);
        /* the exact entries: s coth t, s / sinh t, plus s at each end */
        double t = (a[1] - a[0]) / lambda;
        double coth = 1 / tanh(t), csch = 1 / sinh(t);
        ck_assert_double_eq_tol(diag[0], s * (1 + coth), 1e-12 * s * (1 + coth));
        double coth1 = 1 / tanh((a[2] - a[1]) / lambda);
        ck_assert_double_eq_tol(diag[1], s * (coth + coth1), 1e-12 * s * (coth + coth1));
        ck_assert_msg(fabs(off[0] + s * csch) <= 1e-12 * s * csch,
                      "%s: off[0] %.17g, -s csch %.17g", what, off[0], -s * csch);
        /* a uniform displacement: each stretch holds it with s tanh(t/2) at
         * each of its points, each outer half-line with s at its end */
        for (int i = 0; i < M; ++i) {
            double row = diag[i] + (i > 0 ? off[i - 1] : 0) + (i + 1 < M ? off[i] : 0);
            double expect = s * tanh(t / 2) * ((i > 0) + (i + 1 < M)) + s * (i == 0 || i == M - 1);
            double rounding = 1e-15 * (diag[i] + 2 * s * csch);
            ck_assert_msg(fabs(row - expect) <= 1e-12 * expect + rounding,
                          "%s, row %d: sum %.17g, expected %.17g", what, i, row, expect);
        }
    }
    for (int i = 0; i < M; ++i) /* every scale in one set of points */
        a[i] = i == 0 ? -1e6 : a[i - 1] + spacing[(size_t)i % COUNT(spacing)] * lambda;
    layer_ops()->layer_stiffness(inst, M, a, diag, off);
    assert_spd(M, diag, off, "mixed spacings");

    /* displacement stays finite between points 1e6 λ apart and matches the
     * two point responses (their tails vanish) */
    const double far[2] = {0, 1e6 * lambda}, Ff[2] = {1, -2};
    double uf[2];
    layer_solve(inst, 2, far, Ff, uf);
    double xf[] = {1, 10 * lambda, 5e5 * lambda, 1e6 * lambda - 3, 1e6 * lambda + 7, -40},
           of[COUNT(xf)];
    layer_ops()->layer_displacement(inst, 2, far, uf, COUNT(xf), xf, of);
    for (size_t q = 0; q < COUNT(xf); ++q) {
        double sum = superposed(2, far, Ff, xf[q], E_h, kappa);
        ck_assert_msg(isfinite(of[q]) && fabs(of[q] - sum) <= 1e-12 * max_abs(2, uf),
                      "x %g: u %g, sum %g", xf[q], of[q], sum);
    }
    layer_free(inst);
}
END_TEST

/* Every corner of the parameter ranges, with spacings from the smallest
 * double to 1e300 µm and a steep gradient: K stays finite with its signs
 * (diagonal > 0, off-diagonal <= 0), the displacement finite and within the
 * largest |u| at the points. */
START_TEST(test_extremes_stay_finite)
{
    static const double E_h_ends[] = {1e-6, 1e-3, 1, 1e9}, kappa_ends[] = {1e-9, 1e-3, 1, 1e9};
    static const double slopes[] = {0, 1e300, -1e-300};
    enum { M = 10, NX = 40 };
    const double a[M] = {-1e300, -1, -1 + 1e-15, 0, 5e-324, 1e-300, 1e-6, 1, 1e6, 1e300};
    const double u[M] = {1, -1, 0.5, 2, -2, 1, 0, -0.5, 3, 1e-3};
    double diag[M], off[M], x[NX], out[NX];
    for (int q = 0; q < NX; ++q)
        x[q] = q < M       ? a[q]
               : q < 2 * M ? (q == M ? -2e300 : 0.5 * a[q - M - 1] + 0.5 * a[q - M])
                           : (q - 30) * 0.37;
    char what[96];
    for (size_t i = 0; i < COUNT(E_h_ends); ++i)
        for (size_t j = 0; j < COUNT(kappa_ends); ++j)
            for (size_t g = 0; g < COUNT(slopes); ++g) {
                if (sqrt(E_h_ends[i] / kappa_ends[j]) > 1e6) continue; /* refused: unanchored */
                void *inst = layer_new(E_h_ends[i], kappa_ends[j], slopes[g], NAN);
                snprintf(what, sizeof what, "E_h %g kappa %g slope %g", E_h_ends[i], kappa_ends[j],
                         slopes[g]);
                layer_ops()->layer_stiffness(inst, M, a, diag, off);
                for (size_t k = 0; k + 1 < M; ++k)
                    ck_assert_msg(isfinite(off[k]) && off[k] <= 0, "%s: off[%zu] = %g", what, k,
                                  off[k]);
                for (size_t k = 0; k < M; ++k)
                    ck_assert_msg(isfinite(diag[k]) && diag[k] > 0, "%s: diag[%zu] = %g", what, k,
                                  diag[k]);
                layer_ops()->layer_displacement(inst, M, a, u, NX, x, out);
                for (int q = 0; q < NX; ++q)
                    ck_assert_msg(isfinite(out[q]) && fabs(out[q]) <= 3, "%s: u(%g) = %g", what,
                                  x[q], out[q]);
                layer_free(inst);
            }
}
END_TEST

/* ---- 5: the E_h gradient ------------------------------------------------- */

static int same_bits(size_t n, const double *p, const double *q)
{
    return memcmp(p, q, n * sizeof p[0]) == 0;
}

START_TEST(test_gradient_uniform_limit)
{
    enum { M = 9, NX = 40 };
    double a[M], u[M], x[NX];
    for (int i = 0; i < M; ++i) {
        a[i] = 100 + i * i * 0.875; /* exact in binary, so is a + 1024 */
        u[i] = 0.1 * (i % 3) - 0.05;
    }
    for (int q = 0; q < NX; ++q)
        x[q] = 90 + q * 2.5;
    double dA[M], oA[M], dB[M], oB[M], outA[NX], outB[NX];

    /* slope 0: the floor never matters and changes nothing */
    void *A = layer_new(100, 1, 0, NAN), *B = layer_new(100, 1, 0, 99);
    layer_ops()->layer_stiffness(A, M, a, dA, oA);
    layer_ops()->layer_stiffness(B, M, a, dB, oB);
    ck_assert(same_bits(M, dA, dB) && same_bits(M - 1, oA, oB));
    layer_ops()->layer_displacement(A, M, a, u, NX, x, outA);
    layer_ops()->layer_displacement(B, M, a, u, NX, x, outB);
    ck_assert(same_bits(NX, outA, outB));

    /* slope 0: translation changes nothing, bit for bit */
    double a2[M], x2[NX];
    for (int i = 0; i < M; ++i)
        a2[i] = a[i] + 1024;
    for (int q = 0; q < NX; ++q)
        x2[q] = x[q] + 1024;
    layer_ops()->layer_stiffness(A, M, a2, dB, oB);
    ck_assert(same_bits(M, dA, dB) && same_bits(M - 1, oA, oB));
    layer_ops()->layer_displacement(A, M, a2, u, NX, x2, outB);
    ck_assert(same_bits(NX, outA, outB));
    layer_free(B);

    /* a gradient that the floor overrides at every point: the uniform layer
     * of E_h = E_h_min, bit for bit (x >= 90: 100 - 2 x < 50) */
    void *C = layer_new(50, 1, 0, NAN);
    B = layer_new(100, 1, -2, 50);
    layer_ops()->layer_stiffness(C, M, a, dA, oA);
    layer_ops()->layer_stiffness(B, M, a, dB, oB);
    ck_assert(same_bits(M, dA, dB) && same_bits(M - 1, oA, oB));
    layer_ops()->layer_displacement(C, M, a, u, NX, x, outA);
    layer_ops()->layer_displacement(B, M, a, u, NX, x, outB);
    ck_assert(same_bits(NX, outA, outB));
    layer_free(B);
    layer_free(C);

    /* and a gradient does change K: translation is no longer a symmetry */
    B = layer_new(100, 1, 0.5, NAN);
    layer_ops()->layer_stiffness(B, M, a, dA, oA);
    layer_ops()->layer_stiffness(B, M, a2, dB, oB);
    ck_assert(dB[0] > dA[0] && dB[M - 1] > dA[M - 1]); /* stiffer up the gradient */
    layer_free(B);
    layer_free(A);
}
END_TEST

START_TEST(test_gradient_direction)
{
    /* one point: both half-lines at E_h(a), u = F / (2 sqrt(kappa E_h(a))) */
    const double E_h = 100, kappa = 2, slope = 1, F = 0.9;
    void *inst = layer_new(E_h, kappa, slope, NAN);
    const double at[] = {-50, 0, 50};
    double u[COUNT(at)];
    for (size_t c = 0; c < COUNT(at); ++c) {
        double diag, off;
        layer_ops()->layer_stiffness(inst, 1, &at[c], &diag, &off);
        u[c] = F / diag;
        double expect = F / (2 * sqrt(kappa * (E_h + slope * at[c])));
        ck_assert_msg(fabs(u[c] - expect) <= 1e-12 * expect, "a %g: u %.17g, expected %.17g", at[c],
                      u[c], expect);
        /* the tails decay with the end point's λ */
        double lambda = sqrt((E_h + slope * at[c]) / kappa);
        double x[2] = {at[c] - 3 * lambda, at[c] + 2 * lambda}, out[2];
        layer_ops()->layer_displacement(inst, 1, &at[c], &u[c], 2, x, out);
        ck_assert_double_eq_tol(out[0], u[c] * exp(-3), 1e-14 * u[c]);
        ck_assert_double_eq_tol(out[1], u[c] * exp(-2), 1e-14 * u[c]);
    }
    ck_assert(u[2] < u[1] && u[1] < u[0]); /* smaller where the layer is stiffer */
    layer_free(inst);

    /* between and beyond several points: each interval its midpoint's λ,
     * each tail its end point's */
    inst = layer_new(E_h, kappa, slope, NAN);
    const double a[] = {-60, -20, 5, 45};
    const double ua[] = {0.3, -0.2, 0.05, 0.4};
    const double x[] = {-75, -61, -59, -40, -21, -19.5, 0, 4.9, 5, 30, 44, 46, 70};
    double out[COUNT(x)];
    layer_ops()->layer_displacement(inst, COUNT(a), a, ua, COUNT(x), x, out);
    for (size_t q = 0; q < COUNT(x); ++q) {
        double expect;
        if (x[q] < a[0]) {
            expect = ua[0] * exp(-(a[0] - x[q]) / sqrt((E_h + slope * a[0]) / kappa));
        } else if (x[q] > a[3]) {
            expect = ua[3] * exp(-(x[q] - a[3]) / sqrt((E_h + slope * a[3]) / kappa));
        } else {
            size_t i = 0;
            while (x[q] > a[i + 1])
                ++i;
            double lambda = sqrt((E_h + slope * (a[i] + a[i + 1]) / 2) / kappa);
            expect = (ua[i] * sinh((a[i + 1] - x[q]) / lambda) +
                      ua[i + 1] * sinh((x[q] - a[i]) / lambda)) /
                     sinh((a[i + 1] - a[i]) / lambda);
        }
        ck_assert_msg(fabs(out[q] - expect) <= 1e-13, "x %g: u %.17g, expected %.17g", x[q], out[q],
                      expect);
    }
    layer_free(inst);

    /* far down a gradient the floor holds: E_h_min's own response */
    inst = layer_new(E_h, kappa, slope, 7);
    const double deep = -1e3;
    double diag, off;
    layer_ops()->layer_stiffness(inst, 1, &deep, &diag, &off);
    ck_assert_double_eq_tol(diag, 2 * sqrt(kappa * 7), 1e-14 * diag);
    layer_free(inst);
}
END_TEST

/* Two loaded points with n - 1 force-free points inserted evenly between
 * them: the displacement at the loaded points. */
static void refined_response(void *inst, size_t n, double lo, double hi, const double F[2],
                             double out[2])
{
    static double a[MAX_POINTS], f[MAX_POINTS], u[MAX_POINTS];
    ck_assert_uint_le(n + 1, MAX_POINTS);
    for (size_t i = 0; i <= n; ++i) {
        a[i] = lo + (hi - lo) * (double)i / (double)n;
        f[i] = 0;
    }
    f[0] = F[0];
    f[n] = F[1];
    layer_solve(inst, n + 1, a, f, u);
    out[0] = u[0];
    out[1] = u[n];
}

START_TEST(test_gradient_converges)
{
    /* E_h from 100 to 180 between the points (4 λ at x = 0 apart) */
    void *inst = layer_new(100, 1, 2, NAN);
    const double lo = 0, hi = 40, F[2] = {1, -0.5};
    enum { LEVELS = 11 }; /* 1 ... 1024 intervals */
    double u[LEVELS][2], diff[LEVELS - 1];
    for (int l = 0; l < LEVELS; ++l)
        refined_response(inst, (size_t)1 << l, lo, hi, F, u[l]);
    for (int l = 0; l + 1 < LEVELS; ++l)
        diff[l] = fmax(fabs(u[l + 1][0] - u[l][0]), fabs(u[l + 1][1] - u[l][1]));
    /* the gradient matters at the coarsest level ... */
    ck_assert_msg(diff[0] > 1e-4 * fabs(u[0][0]), "refinement changes nothing: %g", diff[0]);
    /* ... and once the spacing is at most λ (level 2, 10 µm), every halving
     * of it shrinks the change at least 3x (the midpoint rule: 4x) */
    for (int l = 3; l + 1 < LEVELS; ++l)
        ck_assert_msg(diff[l - 1] >= 3 * diff[l], "level %d: change %g, then %g (ratio %g)", l,
                      diff[l - 1], diff[l], diff[l - 1] / diff[l]);

    /* a uniform layer is exact at every level: inserted points change nothing */
    void *flat = layer_new(100, 1, 0, NAN);
    double v0[2], v[2];
    refined_response(flat, 1, lo, hi, F, v0);
    for (int l = 1; l < LEVELS; ++l) {
        refined_response(flat, (size_t)1 << l, lo, hi, F, v);
        ck_assert_double_eq_tol(v[0], v0[0], 1e-12 * fabs(v0[0]));
        ck_assert_double_eq_tol(v[1], v0[1], 1e-12 * fabs(v0[0]));
    }
    layer_free(flat);
    layer_free(inst);
}
END_TEST

/* ---- 6: create ----------------------------------------------------------- */

static void expect_refused(double E_h, double kappa, double slope, double E_h_min, const char *key)
{
    layer_config cfg = layer_config_of(E_h, kappa, slope, E_h_min);
    void *sentinel = &cfg, *inst = sentinel;
    cc_error err;
    ck_assert_msg(layer_try(&cfg, &inst, &err) != 0,
                  "E_h %g kappa %g slope %g E_h_min %g was accepted", E_h, kappa, slope, E_h_min);
    ck_assert_ptr_eq(inst, sentinel);
    ck_assert_msg(strstr(err.message, key) != NULL, "message '%s' does not name %s", err.message,
                  key);
}

START_TEST(test_create_checks)
{
    static const double bad[] = {0, -1, -HUGE_VAL, HUGE_VAL, NAN, 1e-10, 2e9};
    for (size_t c = 0; c < COUNT(bad); ++c) {
        expect_refused(bad[c], 1, 0, 1, "`E_h`");
        expect_refused(100, bad[c], 0, 1, "`kappa`");
        if (!isnan(bad[c])) expect_refused(100, 1, 0, bad[c], "`E_h_min`");
    }
    expect_refused(100, 1, NAN, NAN, "`slope`");
    expect_refused(100, 1, HUGE_VAL, NAN, "`slope`");

    /* the smallest E_h: its default floor is still in range */
    layer_free(layer_new(1e-6, 1, 0, NAN));
    /* unanchored: a decay length past 1e6 um */
    expect_refused(1e9, 1e-9, 0, NAN, "`kappa`");
    expect_refused(100, 1e-9, 0, 1e9, "`kappa`");

    /* E_h_min left out: 1e-3 E_h (here the floor of a steep gradient) */
    void *inst = layer_new(100, 1, -1, NAN);
    const double at = 1e3;
    double diag, off;
    layer_ops()->layer_stiffness(inst, 1, &at, &diag, &off);
    ck_assert_double_eq_tol(diag, 2 * sqrt(0.1), 1e-14);
    layer_free(inst);
}
END_TEST

/* ---- the numbers the docs quote ------------------------------------------ */

static const cc_param_spec *spec_of(const char *key)
{
    const cc_plugin_descriptor *d = layer_descriptor();
    for (size_t i = 0; i < d->n_params; ++i)
        if (strcmp(d->params[i].name, key) == 0) return &d->params[i];
    ck_abort_msg("elastic_layer has no parameter `%s`", key);
    return NULL;
}

/* %g without the exponent's leading zeros: 1e-06 -> 1e-6. */
static void format_number(char *out, size_t size, double v)
{
    char buf[64];
    snprintf(buf, sizeof buf, "%g", v);
    char *e = strchr(buf, 'e');
    if (e) {
        char *digits = e + 2; /* past the sign */
        while (digits[0] == '0' && digits[1] != '\0')
            memmove(digits, digits + 1, strlen(digits));
    }
    snprintf(out, size, "%s", buf);
}

/* Assert text holds `before` NUMBER `after`, whitespace runs in text counting
 * as one space. */
static void assert_quotes(const char *text, const char *where, const char *before, double v,
                          const char *after)
{
    char num[64], want[256];
    format_number(num, sizeof num, v);
    snprintf(want, sizeof want, "%s%s%s", before, num, after);
    char *flat = malloc(strlen(text) + 1), *w = flat;
    ck_assert_ptr_nonnull(flat);
    for (const char *r = text; *r; ++r) {
        int space = *r == ' ' || *r == '\n' || *r == '\t';
        if (space && w > flat && w[-1] == ' ') continue;
        *w++ = space ? ' ' : *r;
    }
    *w = '\0';
    ck_assert_msg(strstr(flat, want) != NULL, "%s does not say \"%s\"", where, want);
    free(flat);
}

START_TEST(test_docs_quote_the_defaults)
{
    double E_h = spec_of("E_h")->default_value, kappa = spec_of("kappa")->default_value;
    double k = cc_block_field(cc_model_block("params"), "k")->default_value;
    double lambda = sqrt(E_h / kappa), point = 2 * sqrt(kappa * E_h);
    const char *help = spec_of("E_h")->help;
    assert_quotes(help, "the help of E_h", "with kappa = ", kappa, " ");
    assert_quotes(help, "the help of E_h", "the default ", E_h, " ");
    assert_quotes(help, "the help of E_h", "sqrt(E_h/kappa) = ", lambda, " um");
    assert_quotes(help, "the help of E_h", "2 sqrt(kappa E_h) = ", point, " nN/um");
    assert_quotes(help, "the help of E_h", ", ", point / k, " times the adhesion stiffness");
    assert_quotes(help, "the help of E_h", "stiffness k = ", k, " nN/um");

    char *model = cc_test_slurp(CC_SOURCE_DIR "/models/MODEL.md");
    char *begin = strstr(model, "\n### 8.1 ");
    ck_assert_msg(begin != NULL, "models/MODEL.md has no §8.1");
    char *end = strstr(begin, "\n## 9 ");
    ck_assert_ptr_nonnull(end);
    *end = '\0';
    const char *where = "models/MODEL.md §8.1";
    assert_quotes(begin, where, "$E_h$ = ", E_h, " nN");
    assert_quotes(begin, where, "$\\kappa$ = ", kappa, " nN/µm²");
    assert_quotes(begin, where, "$\\lambda$ = ", lambda, " µm");
    assert_quotes(begin, where, "point stiffness of ", point, " nN/µm");
    assert_quotes(begin, where, "nN/µm, ", point / k, " times the adhesion stiffness");
    assert_quotes(begin, where, "$k$ = ", k, " nN/µm of Table 1");
    assert_quotes(begin, where, "`CC_SUBSTRATE_MERGE_DISTANCE` (", CC_SUBSTRATE_MERGE_DISTANCE,
                  " µm)");
    assert_quotes(begin, where, "$E_{h,\\min}$ lie in $[10^{", log10(spec_of("E_h")->min), "}, ");
    assert_quotes(begin, where, ", 10^{", log10(spec_of("E_h")->max), "}]$ nN");
    assert_quotes(begin, where, "$\\kappa$ in $[10^{", log10(spec_of("kappa")->min), "}, ");
    assert_quotes(begin, where, "may not pass $10^{", 6, "}$ µm");
    free(model);
}
END_TEST

static Suite *elastic_layer_suite(void)
{
    Suite *s = suite_create("elastic_layer");
    TCase *tc = tcase_create("layer");
    tcase_add_test(tc, test_descriptor);
    tcase_add_test(tc, test_green_function);
    tcase_add_test(tc, test_two_forces);
    tcase_add_test(tc, test_many_points);
    tcase_add_test(tc, test_stiffness_structure);
    tcase_add_test(tc, test_extremes_stay_finite);
    tcase_add_test(tc, test_gradient_uniform_limit);
    tcase_add_test(tc, test_gradient_direction);
    tcase_add_test(tc, test_gradient_converges);
    tcase_add_test(tc, test_create_checks);
    tcase_add_test(tc, test_docs_quote_the_defaults);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(elastic_layer_suite)
