/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The paper solved mechanical equilibrium with a general-purpose optimiser;
 * we solve the tridiagonal system exactly (models/MODEL.md §3). This benchmark puts
 * GSL's gradient minimisers (gsl_multimin_fdfminimizer: Fletcher-Reeves and
 * Polak-Ribiere conjugate gradients, vector_bfgs2) on the same quadratic
 * energy, built from real states of the 50-cell cluster mid-run:
 *
 *   E(x) = sum_j sum_{attached i} k_j/2 (s_i - x_j - p_j L_j r_i)^2
 *        + sum_springs k_cc/2 (x_{j+1} - L_{j+1} - x_j - L_j - l0)^2,
 *
 * gradient = -(net force). Each start is a state just after a detach
 * stage, before its equilibration (where the engine solves). For tolerances
 * 1e-4 ... 1e-10 nN on the gradient (gsl_multimin_test_gradient) it reports
 * the time per solve and the largest force residual |net force| of any cell,
 * against cc_equilibrate timed the same way.
 *
 * Usage: multimin [SNAPSHOTS] (default 8). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_multimin.h>

#include "model_load.h"
#include "plugin_registry.h"
#include "sim.h"
#include "stages.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The energy's data, relative to each cell's start place x_ref: adhesion
 * terms k/2 sum (d_i - u)^2 with d_i = s_i - p L r_i - x_ref, u = x - x_ref,
 * which is k/2 n (u - m)^2 plus a constant (m = mean d_i). The constant is
 * dropped, which keeps the energy's rounding small for the line search, and
 * an evaluation is O(N) as the exact solve is. */
typedef struct energy {
    size_t n;
    double k_cc, l0;
    double *x_ref, *L, *k, *n_att, *mean_d;
} energy;

static void energy_build(energy *e, const cc_state *st, const cc_params *P)
{
    size_t n = st->n, A = st->A;
    e->n = n;
    e->k_cc = P->k_cc;
    e->l0 = P->l0;
    double **arr[] = {&e->x_ref, &e->L, &e->k, &e->n_att, &e->mean_d};
    for (size_t i = 0; i < 5; i++)
        *arr[i] = calloc(n, sizeof(double));
    for (size_t j = 0; j < n; j++) {
        e->x_ref[j] = st->x[j];
        e->L[j] = st->L[j];
        e->k[j] = st->k[j];
        for (size_t i = 0; i < A; i++) {
            size_t a = j * A + i;
            if (!st->att[a]) continue;
            double d = st->s[a] - st->p[j] * st->L[j] * st->r[a] - st->x[j];
            e->n_att[j] += 1;
            e->mean_d[j] += d;
        }
        if (e->n_att[j] > 0) e->mean_d[j] /= e->n_att[j];
    }
}

static void energy_free(energy *e)
{
    free(e->x_ref);
    free(e->L);
    free(e->k);
    free(e->n_att);
    free(e->mean_d);
}

static void energy_fdf(const gsl_vector *u, void *params, double *E, gsl_vector *g)
{
    const energy *e = params;
    size_t n = e->n;
    double sum = 0;
    for (size_t j = 0; j < n; j++) {
        double uj = gsl_vector_get(u, j);
        double kn = e->k[j] * e->n_att[j], dev = uj - e->mean_d[j];
        sum += 0.5 * kn * dev * dev;
        if (g) gsl_vector_set(g, j, kn * dev);
    }
    for (size_t j = 0; j + 1 < n; j++) {
        double ext = (e->x_ref[j + 1] + gsl_vector_get(u, j + 1) - e->L[j + 1]) -
                     (e->x_ref[j] + gsl_vector_get(u, j) + e->L[j]) - e->l0;
        sum += 0.5 * e->k_cc * ext * ext;
        if (g) {
            gsl_vector_set(g, j, gsl_vector_get(g, j) - e->k_cc * ext);
            gsl_vector_set(g, j + 1, gsl_vector_get(g, j + 1) + e->k_cc * ext);
        }
    }
    if (E) *E = sum;
}

static double energy_f(const gsl_vector *u, void *params)
{
    double E;
    energy_fdf(u, params, &E, NULL);
    return E;
}

static void energy_df(const gsl_vector *u, void *params, gsl_vector *g)
{
    energy_fdf(u, params, NULL, g);
}

/* Largest |net force| of any cell with the midpoints x (the state's own
 * force code, after its derived spring tensions are refreshed). */
static double residual(cc_state *st, const cc_params *P, const double *x)
{
    for (size_t j = 0; j < st->n; j++)
        st->x[j] = x[j];
    cc_update_derived(st, P);
    double worst = 0;
    for (size_t j = 0; j < st->n; j++) {
        double f = fabs(cc_net_force(st, P, j, NULL));
        if (f > worst) worst = f;
    }
    return worst;
}

typedef struct result {
    double seconds, residual, iterations;
    long failures; /* did not reach the tolerance within the iteration cap */
} result;

#define MAX_ITER       100000
#define REPEAT_SECONDS 0.05 /* repeat each solve for at least this long */

static void minimise(const gsl_multimin_fdfminimizer_type *T, double tol, cc_state *st,
                     const cc_params *P, const double *x0, result *out)
{
    energy e;
    energy_build(&e, st, P);
    size_t n = st->n;
    gsl_multimin_function_fdf fn = {energy_f, energy_df, energy_fdf, n, &e};
    gsl_vector *u = gsl_vector_alloc(n);
    gsl_multimin_fdfminimizer *m = gsl_multimin_fdfminimizer_alloc(T, n);
    double *x = malloc(n * sizeof *x);
    long reps = 0, iter = 0;
    int converged = 0;
    double t0 = now(), t;
    do {
        gsl_vector_set_zero(u); /* u = x - x_ref: the start state */
        gsl_multimin_fdfminimizer_set(m, &fn, u, 0.1, 0.1);
        iter = 0;
        converged = 0;
        while (iter < MAX_ITER) {
            iter++;
            if (gsl_multimin_fdfminimizer_iterate(m) != GSL_SUCCESS) break;
            if (gsl_multimin_test_gradient(gsl_multimin_fdfminimizer_gradient(m), tol) ==
                GSL_SUCCESS) {
                converged = 1;
                break;
            }
        }
        if (!converged) /* a stalled line search can still have got there */
            converged = gsl_multimin_test_gradient(gsl_multimin_fdfminimizer_gradient(m), tol) ==
                        GSL_SUCCESS;
        reps++;
        t = now() - t0;
    } while (t < REPEAT_SECONDS);
    const gsl_vector *sol = gsl_multimin_fdfminimizer_x(m);
    for (size_t j = 0; j < n; j++)
        x[j] = e.x_ref[j] + gsl_vector_get(sol, j);
    out->seconds += t / (double)reps;
    out->iterations += (double)iter;
    double r = residual(st, P, x);
    if (r > out->residual) out->residual = r;
    out->failures += !converged;
    for (size_t j = 0; j < n; j++)
        st->x[j] = x0[j];
    free(x);
    gsl_multimin_fdfminimizer_free(m);
    gsl_vector_free(u);
    energy_free(&e);
}

static void exact(cc_state *st, const cc_params *P, const double *x0, result *out)
{
    cc_eq_work w = {0};
    cc_error err = {{0}};
    size_t n = st->n;
    long reps = 0;
    double t0 = now(), t;
    do {
        for (size_t j = 0; j < n; j++)
            st->x[j] = x0[j];
        if (cc_equilibrate(st, P, &w, &err) != 0) {
            fprintf(stderr, "multimin: %s\n", err.message);
            exit(1);
        }
        reps++;
        t = now() - t0;
    } while (t < REPEAT_SECONDS);
    out->seconds += t / (double)reps;
    out->iterations += 1;
    double *x = malloc(n * sizeof *x);
    for (size_t j = 0; j < n; j++)
        x[j] = st->x[j];
    double r = residual(st, P, x);
    if (r > out->residual) out->residual = r;
    for (size_t j = 0; j < n; j++)
        st->x[j] = x0[j];
    free(x);
    cc_eq_work_free(&w);
}

int main(int argc, char **argv)
{
    int snapshots = argc > 1 ? atoi(argv[1]) : 8;
    gsl_set_error_handler_off();
    cc_plugin_registry *reg = cc_registry_new(cc_static_plugins);
    cc_model m;
    cc_diag d = {0};
    if (cc_model_load_text(&m, "<embedded>", cc_model_default_text(), NULL, 0, reg, &d) != 0) {
        fprintf(stderr, "%s", cc_diag_text(&d));
        return 1;
    }
    cc_error err = {{0}};
    cc_sim *sim = cc_sim_create(&m, 1, 0, 0, &err);
    if (!sim) {
        fprintf(stderr, "%s\n", err.message);
        return 1;
    }
    static const double tols[] = {1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10};
#define N_TOL (sizeof tols / sizeof tols[0])
    static const char *const names[] = {"conjugate_fr", "conjugate_pr", "vector_bfgs2"};
    const gsl_multimin_fdfminimizer_type *types[3];
    types[0] = gsl_multimin_fdfminimizer_conjugate_fr;
    types[1] = gsl_multimin_fdfminimizer_conjugate_pr;
    types[2] = gsl_multimin_fdfminimizer_vector_bfgs2;
    result res[3][N_TOL];
    result ex = {0};
    memset(res, 0, sizeof res);
    cc_state *st = &sim->st;
    double *x0 = malloc(st->n * sizeof *x0);
    double t_start = now();
    for (int snap = 0; snap < snapshots; snap++) {
        /* Mid-run: 10000 steps in (100 min, past the sorting transient), then
         * 250 steps apart; a start is the state after the next detach stage. */
        long target = 10000 + 250L * snap;
        while (sim->step < target)
            if (cc_sim_step(sim, &err) != 0) {
                fprintf(stderr, "%s\n", err.message);
                return 1;
            }
        cc_stage_contract(sim, &err);
        cc_stage_detach(sim);
        for (size_t j = 0; j < st->n; j++)
            x0[j] = st->x[j];
        exact(st, sim->P, x0, &ex);
        for (int t = 0; t < 3; t++)
            for (size_t k = 0; k < N_TOL; k++)
                minimise(types[t], tols[k], st, sim->P, x0, &res[t][k]);
        /* Back to a consistent state: equilibrate and go on. */
        if (cc_equilibrate(st, sim->P, &sim->eq, &err) != 0) return 1;
    }
    printf("# Equilibrium of the 50-cell cluster (cluster50_random, 100 min in), %d starts\n"
           "# (each just after a detach stage). Time per solve on one thread; residual: the\n"
           "# largest |net force| of any cell over the starts, nN (force scale ~ T_s = 10 nN).\n",
           snapshots);
    printf("%-14s  %8s  %12s  %10s  %12s  %s\n", "method", "tol nN", "us/solve", "iterations",
           "residual nN", "not converged");
    printf("%-14s  %8s  %12.2f  %10s  %12.2e  %ld\n", "exact (ours)", "-",
           1e6 * ex.seconds / snapshots, "-", ex.residual, 0L);
    for (int t = 0; t < 3; t++)
        for (size_t k = 0; k < N_TOL; k++) {
            const result *r = &res[t][k];
            printf("%-14s  %8.0e  %12.2f  %10.1f  %12.2e  %ld\n", names[t], tols[k],
                   1e6 * r->seconds / snapshots, r->iterations / snapshots, r->residual,
                   r->failures);
        }
    printf("# total %.0f s\n", now() - t_start);
    free(x0);
    cc_sim_free(sim);
    cc_model_free(&m);
    cc_registry_free(reg);
    return 0;
}
