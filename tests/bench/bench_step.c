/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Speed of the time step against cluster size, and against a floor.
 *
 * For N = 10 ... 1e5 cells (the default model's mechanics, no division,
 * --set cells.count=N), time enough steps for about BUDGET adhesion-steps
 * and report ns per adhesion-step and steps/s on one thread. The floor does
 * only the unavoidable work of a step (floor_ns), with the attached fraction
 * of the real run. Each is timed REPEATS times (the environment's
 * BENCH_REPEATS, default 3), alternating, and the fastest kept: on a shared
 * machine the fastest run is the one least disturbed. Usage: bench_step
 * [BUDGET [N ...]] (default 2e7, and the sizes below). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "detach_law.h"
#include "model_load.h"
#include "plugin_registry.h"
#include "rng.h"
#include "sim.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The unavoidable work of `steps` steps over n_adh adhesions of which a
 * fraction `attached` is attached: per step, one uniform variate per
 * attached adhesion and its detachment decided from its force (Eq 4) as
 * the engine decides it (detach_law.h: bounds on e^y, exp for the rare
 * open case), and one variate per detached one compared with the
 * attachment probability as one integer compare (cc_rng_threshold), in
 * straight loops over contiguous arrays. The forces are spread over the
 * range of a contraction. Returns ns per adhesion-step. */
static volatile long floor_events;

static double floor_ns(size_t n_adh, double attached, long steps)
{
    size_t n_att = (size_t)(attached * (double)n_adh + 0.5), n_det = n_adh - n_att;
    double *y = malloc((n_att ? n_att : 1) * sizeof *y);
    cc_rng rng;
    cc_rng_seed(&rng, 7, 0);
    const double K_dt = 0.1, inv_Fd = 1.0 / 0.75, w_per_bit = 0x1.0p-53 / K_dt;
    for (size_t i = 0; i < n_att; i++)
        y[i] = 0.5 * cc_rng_uniform(&rng) * inv_Fd; /* |f| / F_d for |f| up to 0.5 nN */
    uint64_t T = cc_rng_threshold(K_dt);
    long events = 0;
    double t0 = now();
    for (long s = 0; s < steps; s++) {
        for (size_t i = 0; i < n_att; i++) {
            uint64_t bits = cc_rng_next(&rng);
            double w = (double)(bits >> 11) * w_per_bit;
            events += cc_detaches(bits, w, y[i], y[i], K_dt, 1, 0);
        }
        for (size_t i = 0; i < n_det; i++)
            events += cc_rng_next(&rng) <= T;
    }
    double t = now() - t0;
    free(y);
    /* The count must be used: otherwise the compiler drops the decisions
     * and times only the generator's state updates. */
    floor_events = events;
    return 1e9 * t / ((double)steps * (double)n_adh);
}

int main(int argc, char **argv)
{
    double budget = argc > 1 ? atof(argv[1]) : 2e7;
    const char *rep = getenv("BENCH_REPEATS");
    int repeats = rep && atoi(rep) > 0 ? atoi(rep) : 3;
    long sizes[] = {10, 30, 50, 100, 300, 1000, 3000, 10000, 30000, 100000};
    size_t n_sizes = sizeof sizes / sizeof sizes[0];
    if (argc > 2) {
        n_sizes = 0;
        for (int a = 2; a < argc && n_sizes < sizeof sizes / sizeof sizes[0]; a++)
            sizes[n_sizes++] = atol(argv[a]);
    }
    cc_plugin_registry *reg = cc_registry_new(cc_static_plugins);
    printf("# cells  adhesions  attached  steps  steps/s  ns/adhesion-step  floor_ns  ratio\n");
    for (size_t k = 0; k < n_sizes; k++) {
        char count[64];
        snprintf(count, sizeof count, "cells.count=%ld", sizes[k]);
        const char *sets[] = {count, "mechanisms.division.plugin=none"};
        cc_model m;
        cc_diag d = {0};
        if (cc_model_load_text(&m, "<embedded>", cc_model_default_text(), sets, 2, reg, &d) != 0) {
            fprintf(stderr, "%s", cc_diag_text(&d));
            return 1;
        }
        cc_error err = {{0}};
        cc_sim *sim = cc_sim_create(&m, 1, 0, 0, &err);
        if (!sim) {
            fprintf(stderr, "%s\n", err.message);
            return 1;
        }
        size_t n_adh = (size_t)sizes[k] * sim->st.A;
        long steps = (long)(budget / (double)n_adh);
        if (steps < 20) steps = 20;
        for (long s = 0; s < steps / 10; s++) /* past the first cycles */
            cc_sim_step(sim, &err);
        double t = HUGE_VAL, ns, fl = HUGE_VAL;
        long attached = 0;
        for (int r = 0; r < repeats; r++) {
            double t0 = now();
            for (long s = 0; s < steps; s++) {
                if (cc_sim_step(sim, &err) != 0) {
                    fprintf(stderr, "%s\n", err.message);
                    return 1;
                }
            }
            t = fmin(t, now() - t0);
            attached = 0;
            for (size_t j = 0; j < sim->st.n; j++)
                attached += sim->st.attached[j];
            fl = fmin(fl, floor_ns(n_adh, (double)attached / (double)n_adh, steps));
        }
        ns = 1e9 * t / ((double)steps * (double)n_adh);
        printf("%7ld  %9zu  %8.2f  %6ld  %8.0f  %16.2f  %8.2f  %5.2f\n", sizes[k], n_adh,
               (double)attached / (double)n_adh, steps, (double)steps / t, ns, fl, ns / fl);
        fflush(stdout);
        cc_sim_free(sim);
        cc_model_free(&m);
        cc_diag_free(&d);
    }
    cc_registry_free(reg);
    return 0;
}
