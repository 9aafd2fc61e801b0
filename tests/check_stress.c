/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Numerical stress: settings at the edges of what the model allows must end
 * with a clear error or a valid result, never a NaN, a crash or a hang.
 * Forces that overflow exp (tiny F_d, huge k), k dt > 1, one and two cells,
 * rings of one to three cells, every adhesion detached, cells touching, and
 * random valid parameter sets, all under the invariant checker.
 *
 * The long cases (tests/bench/stress.sh) use the same file: CC_STRESS_SETS
 * sets the number of random parameter sets (default 200), CC_STRESS_STEPS
 * their steps (default 300), CC_STRESS_DECADES their spread (default 1:
 * a decade either side of the paper's values), and CC_STRESS_LONG=1 adds 10^6 steps of one
 * cell. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model_warnings.h"
#include "sim.h"
#include "sim_util.h"
#include "test_util.h"

/* Load models/NAME.yaml with overrides; 0, or -1 with the loader's message
 * (which must then say something). */
static int load(cc_test_model *tm, const char *name, const char *const *sets, size_t n_sets,
                char *why, size_t why_size)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/models/%s.yaml", CC_SOURCE_DIR, name);
    char *text = cc_test_read_file(path);
    tm->reg = cc_registry_new(cc_static_plugins);
    ck_assert_ptr_nonnull(tm->reg);
    cc_diag diag = {0};
    int rc = cc_model_load_text(&tm->model, path, text, sets, n_sets, tm->reg, &diag);
    snprintf(why, why_size, "%s", cc_diag_text(&diag));
    cc_diag_free(&diag);
    free(text);
    if (rc != 0) {
        cc_registry_free(tm->reg);
        ck_assert_msg(strstr(why, "error:") != NULL, "refused without an error message");
    }
    return rc;
}

/* Every per-cell value finite, cells ordered: a valid end state. */
static void assert_valid(const cc_sim *sim, const char *what)
{
    const cc_state *st = &sim->st;
    for (size_t j = 0; j < st->n; j++) {
        ck_assert_msg(isfinite(st->x[j]) && isfinite(st->L[j]) && isfinite(st->tension[j]) &&
                          isfinite(st->head_force[j]) && isfinite(st->traction[j]),
                      "%s: cell %zu not finite", what, j);
        if (j + 1 < st->n) ck_assert_msg(st->x[j] < st->x[j + 1], "%s: order", what);
    }
    for (size_t s = 0; s < cc_spring_count(st); s++)
        ck_assert_msg(isfinite(st->spring[s]), "%s: spring %zu not finite", what, s);
}

/* Run a case under the invariant checker; the model must load, every step
 * must pass. Returns the sim for more checks (caller frees with the model). */
static cc_sim *run_case(cc_test_model *tm, const char *name, const char *const *sets, size_t n_sets,
                        long steps)
{
    char why[4096];
    ck_assert_msg(load(tm, name, sets, n_sets, why, sizeof why) == 0, "%s", why);
    cc_error err = {{0}};
    cc_sim *sim = cc_sim_create(&tm->model, tm->model.seed, 0, 1, &err);
    ck_assert_msg(sim != NULL, "create: %s", err.message);
    for (long s = 0; s < steps; s++)
        ck_assert_msg(cc_sim_step(sim, &err) == 0, "%s step %ld: %s", sets[0], s, err.message);
    assert_valid(sim, sets[0]);
    return sim;
}

#define RUN(name, steps, ...)                                                                      \
    do {                                                                                           \
        const char *sets_[] = {__VA_ARGS__};                                                       \
        cc_test_model tm_;                                                                         \
        cc_sim *sim_ = run_case(&tm_, name, sets_, sizeof sets_ / sizeof sets_[0], steps);         \
        cc_sim_free(sim_);                                                                         \
        cc_test_model_free(&tm_);                                                                  \
    } while (0)

static const char *const forms[2] = {"run.detach_probability=linear",
                                     "run.detach_probability=exact"};

/* exp(|f| / F_d) overflows to inf: P must still be 1, never NaN. */
START_TEST(test_exp_overflow)
{
    for (int f = 0; f < 2; f++) {
        RUN("cluster50_random", 400, forms[f], "cells.count=6", "params.F_d=1e-3");
        RUN("cluster50_random", 400, forms[f], "cells.count=6", "params.k=1e6");
        RUN("cluster50_random", 400, forms[f], "cells.count=6", "params.k=1e6", "params.k_cc=1e6",
            "params.F_d=1e-3", "mechanisms.cil.F_CIL=1e-3");
        RUN("single_cell", 400, forms[f], "params.k=1e6", "params.F_d=1e-3");
    }
}
END_TEST

/* k dt > 1: dt = 1 min, so K dt = 10 and every probability saturates. */
START_TEST(test_huge_dt)
{
    for (int f = 0; f < 2; f++) {
        RUN("cluster50_random", 300, forms[f], "cells.count=10", "run.dt=1");
        RUN("cluster50_random", 300, forms[f], "cells.count=10", "run.dt=1",
            "mechanisms.division.plugin=tension_threshold");
        RUN("single_cell", 300, forms[f], "run.dt=1");
    }
}
END_TEST

START_TEST(test_few_cells)
{
    for (int f = 0; f < 2; f++) {
        RUN("single_cell", 2000, forms[f]);
        RUN("two_cells_head_on", 2000, forms[f]);
        RUN("two_cells_head_on", 2000, forms[f], "cells.polarity=[-1, 1]");
        RUN("two_cells_head_on", 2000, forms[f], "mechanisms.division.plugin=tension_threshold",
            "mechanisms.division.T_div=0.5");
    }
}
END_TEST

/* A ring of one, two and three cells closed by close_step, and by a given
 * circumference. */
START_TEST(test_small_rings)
{
    for (int f = 0; f < 2; f++)
        for (int n = 1; n <= 3; n++) {
            char count[32];
            snprintf(count, sizeof count, "cells.count=%d", n);
            RUN("cluster50_random", 2000, forms[f], count, "mechanisms.boundary.plugin=ring",
                "mechanisms.boundary.close_step=0");
            RUN("cluster50_random", 2000, forms[f], count, "mechanisms.boundary.plugin=ring",
                "mechanisms.boundary.close_step=50", "cells.polarity=all_right");
            RUN("cluster50_random", 2000, forms[f], count, "mechanisms.boundary.plugin=ring",
                "mechanisms.boundary.close_step=10", "mechanisms.division.plugin=tension_threshold",
                "mechanisms.division.T_div=0.5");
            char circ[64];
            snprintf(circ, sizeof circ, "mechanisms.boundary.circumference=%d", 15 * n + 3);
            RUN("cluster50_random", 2000, forms[f], count, "mechanisms.boundary.plugin=ring", circ);
        }
}
END_TEST

/* Every adhesion detached and K tiny, so none comes back: the cells wait and
 * the cluster floats (its mean position kept), open, between walls and on a
 * closed ring. */
static void run_detached(const char *const *sets, size_t n_sets, long steps)
{
    cc_test_model tm;
    char why[4096];
    ck_assert_msg(load(&tm, "cluster50_random", sets, n_sets, why, sizeof why) == 0, "%s", why);
    cc_error err = {{0}};
    cc_sim *sim = cc_sim_create(&tm.model, 1, 0, 1, &err);
    ck_assert_msg(sim != NULL, "create: %s", err.message);
    cc_test_run(sim, 20);
    cc_state *st = &sim->st;
    memset(st->att, 0, st->n * st->A);
    cc_sums_refresh_all(st);
    ck_assert_msg(cc_equilibrate(st, sim->P, &sim->eq, &err) == 0, "%s", err.message);
    double mean = 0;
    for (size_t j = 0; j < st->n; j++)
        mean += st->x[j];
    for (long s = 0; s < steps; s++)
        ck_assert_msg(cc_sim_step(sim, &err) == 0, "%s step %ld: %s", sets[n_sets - 1], s,
                      err.message);
    assert_valid(sim, sets[n_sets - 1]);
    double after = 0;
    long attached = 0;
    for (size_t j = 0; j < st->n; j++) {
        after += st->x[j];
        attached += st->attached[j];
    }
    ck_assert_int_eq(attached, 0);
    if (!isfinite(st->boundary.shape.left)) /* no wall: the mean position is kept */
        ck_assert_msg(fabs(after - mean) <= 1e-9 * (fabs(mean) + (double)st->n),
                      "mean moved from %g to %g", mean / (double)st->n, after / (double)st->n);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}

START_TEST(test_all_detached)
{
    for (int f = 0; f < 2; f++) {
        const char *open[] = {forms[f], "cells.count=8", "params.K=1e-12", "cells.count=8"};
        run_detached(open, 4, 500);
        const char *one[] = {forms[f], "params.K=1e-12", "cells.count=1"};
        run_detached(one, 3, 500);
        const char *walls[] = {forms[f], "params.K=1e-12", "cells.spacing=14",
                               "mechanisms.boundary.plugin=walls",
                               "mechanisms.boundary.release_step=200"};
        run_detached(walls, 5, 500);
        const char *ring[] = {forms[f], "params.K=1e-12", "cells.count=3",
                              "mechanisms.boundary.plugin=ring",
                              "mechanisms.boundary.close_step=0"};
        run_detached(ring, 5, 500);
        const char *ring2[] = {forms[f], "params.K=1e-12", "cells.count=2",
                               "mechanisms.boundary.plugin=ring",
                               "mechanisms.boundary.close_step=0"};
        run_detached(ring2, 5, 500);
    }
}
END_TEST

/* Cells that touch: spacing 2 L0 + 1e-9 um, l0 tiny. The springs are
 * harmonic, so once a compression exceeds k_cc l0 (here ~1e-9 nN) neighbours
 * overlap: that is the model, not a failure of the solve. Without the
 * checker the run must stay finite and ordered; with it, it must pass or
 * stop on exactly that overlap. */
START_TEST(test_zero_gaps)
{
    for (int f = 0; f < 2; f++)
        for (int variant = 0; variant < 4; variant++) {
            const char *extra[4][3] = {
                {"cells.count=10", NULL, NULL},
                {"cells.count=10", "mechanisms.division.plugin=tension_threshold",
                 "mechanisms.division.T_div=1"},
                {"cells.count=10", "mechanisms.boundary.plugin=walls",
                 "mechanisms.boundary.release_step=700"},
                {"cells.count=3", "mechanisms.boundary.plugin=ring",
                 "mechanisms.boundary.close_step=0"},
            };
            const char *sets[8] = {forms[f], "cells.spacing=10.000000001", "params.l0=1e-9"};
            size_t n = 3;
            for (int i = 0; i < 3 && extra[variant][i]; i++)
                sets[n++] = extra[variant][i];
            for (int check = 0; check < 2; check++) {
                cc_test_model tm;
                char why[4096];
                ck_assert_msg(load(&tm, "cluster50_random", sets, n, why, sizeof why) == 0, "%s",
                              why);
                cc_error err = {{0}};
                cc_sim *sim = cc_sim_create(&tm.model, 1, 0, check, &err);
                ck_assert_msg(sim != NULL, "create: %s", err.message);
                long s = 0;
                for (; s < 1500; s++)
                    if (cc_sim_step(sim, &err) != 0) break;
                if (s < 1500)
                    ck_assert_msg(check && strstr(err.message, "overlaps"), "variant %d: %s",
                                  variant, err.message);
                else
                    assert_valid(sim, sets[3]);
                cc_sim_free(sim);
                cc_test_model_free(&tm);
            }
        }
}
END_TEST

/* k_cc / k ~ 1e16 and beyond: the tridiagonal pivots cancel and the solve
 * gives inf or NaN midpoints. The run must stop with that said, never carry
 * NaN on (regression: it did, silently without --check-invariants). */
START_TEST(test_ill_conditioned)
{
    static const char *const k_cc[] = {"params.k_cc=1e16", "params.k_cc=1e20", "params.k_cc=1e300"};
    for (size_t i = 0; i < 3; i++)
        for (int check = 0; check < 2; check++) {
            const char *sets[] = {k_cc[i], "cells.count=5"};
            cc_test_model tm;
            char why[4096];
            ck_assert_msg(load(&tm, "cluster50_random", sets, 2, why, sizeof why) == 0, "%s", why);
            cc_error err = {{0}};
            cc_sim *sim = cc_sim_create(&tm.model, 1, 0, check, &err);
            long s = 0;
            for (; sim && s < 2000; s++)
                if (cc_sim_step(sim, &err) != 0) break;
            if (!sim || s < 2000)
                ck_assert_msg(strstr(err.message, "non-finite") || strstr(err.message, "singular"),
                              "%s: %s", k_cc[i], err.message);
            else
                assert_valid(sim, k_cc[i]);
            cc_sim_free(sim);
            cc_test_model_free(&tm);
        }
}
END_TEST

/* Cells far from the origin compared with their size: lengths are then
 * only good to ~eps |x| (regression: the checker's absolute 1e-9 um called
 * L = L0 + 3e-9 um on a ring of 10^7 um a broken bound). */
START_TEST(test_far_from_origin)
{
    /* Random set 593 of CC_STRESS_DECADES=6, seed 593. */
    const char *sets[] = {"params.L0=0.000354332",
                          "params.l0=2.71745e+06",
                          "params.T_s=0.00813214",
                          "params.v_f=542.257",
                          "params.r_contr=0.421944",
                          "params.F_hs=2.96944e-05",
                          "params.k_cc=3.98464e-05",
                          "params.k=146.584",
                          "params.K=2094.71",
                          "params.F_d=0.00501555",
                          "params.N_back=7",
                          "params.N_front=10",
                          "cells.count=9",
                          "cells.spacing=3630243.16",
                          "cells.polarity=all_left",
                          "run.dt=0.00115414",
                          "run.detach_probability=linear",
                          "mechanisms.speed_load.plugin=constant",
                          "mechanisms.cil.plugin=head_stop_only",
                          "mechanisms.division.plugin=constant_rate",
                          "mechanisms.division.k_div=8.66444",
                          "mechanisms.substrate.plugin=gradient_fd",
                          "mechanisms.boundary.plugin=ring",
                          "mechanisms.boundary.close_step=209"};
    cc_test_model tm;
    char why[4096];
    size_t n = sizeof sets / sizeof sets[0];
    ck_assert_msg(load(&tm, "cluster50_random", sets, n, why, sizeof why) == 0, "%s", why);
    cc_error err = {{0}};
    cc_sim *sim = cc_sim_create(&tm.model, 593, 0, 1, &err);
    ck_assert_msg(sim != NULL, "create: %s", err.message);
    for (long s = 0; s < 300; s++)
        ck_assert_msg(cc_sim_step(sim, &err) == 0, "step %ld: %s", s, err.message);
    assert_valid(sim, "far from the origin");
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* A fixed-seed generator for the random parameter sets (splitmix64). */
static unsigned long long mix_state = 20260101;
static double uniform01(void)
{
    unsigned long long z = (mix_state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return (double)(z >> 11) * 0x1.0p-53;
}
/* Log-uniform within `decades` either side of the paper's value. */
static double decades = 1;
static double around(double v)
{
    return v * pow(10.0, decades * (2 * uniform01() - 1));
}
static long pick(long n)
{
    return (long)(uniform01() * (double)n);
}

static long env_long(const char *name, long fallback)
{
    const char *v = getenv(name);
    return v && *v ? atol(v) : fallback;
}

/* Random valid parameter sets (every documented key, a decade around the
 * paper's values; every plugin), a few hundred steps under the invariant
 * checker: each loads and runs, or is refused with a message. */
START_TEST(test_random_sets)
{
    long n_sets = env_long("CC_STRESS_SETS", 200), steps = env_long("CC_STRESS_STEPS", 300);
    decades = (double)env_long("CC_STRESS_DECADES", 1);
    long refused = 0, ran = 0, overlapped = 0;
    for (long set = 0; set < n_sets; set++) {
        char b[32][96];
        int n = 0;
        double L0 = around(5), l0 = around(5), T_s = around(10);
        snprintf(b[n++], 96, "params.L0=%.6g", L0);
        snprintf(b[n++], 96, "params.l0=%.6g", l0);
        snprintf(b[n++], 96, "params.T_s=%.6g", T_s);
        snprintf(b[n++], 96, "params.v_f=%.6g", around(5));
        snprintf(b[n++], 96, "params.r_contr=%.6g", 0.02 + 0.9 * uniform01());
        snprintf(b[n++], 96, "params.F_hs=%.6g", around(1.5));
        snprintf(b[n++], 96, "params.k_cc=%.6g", around(1));
        snprintf(b[n++], 96, "params.k=%.6g", around(1));
        snprintf(b[n++], 96, "params.K=%.6g", around(10));
        snprintf(b[n++], 96, "params.F_d=%.6g", around(0.75));
        double T_div = T_s * (0.3 + uniform01()); /* given below if the rule takes it */
        snprintf(b[n++], 96, "params.N_back=%ld", 1 + pick(12));
        snprintf(b[n++], 96, "params.N_front=%ld", 1 + pick(12));
        double K_prime = around(1), F_CIL = around(1.5);
        long cells = 1 + pick(16);
        snprintf(b[n++], 96, "cells.count=%ld", cells);
        /* From just touching to twice the default gap. */
        snprintf(b[n++], 96, "cells.spacing=%.9g", 2 * L0 * (1 + 1e-6) + 2 * l0 * uniform01());
        static const char *const pol[] = {"random", "split", "all_left", "all_right"};
        snprintf(b[n++], 96, "cells.polarity=%s", pol[pick(4)]);
        double dt = 1e-3 * pow(10.0, 2.5 * uniform01());
        snprintf(b[n++], 96, "run.dt=%.6g", dt);
        snprintf(b[n++], 96, "%s", forms[pick(2)]);
        static const char *const sl[] = {"linear_clutch", "constant"};
        static const char *const cil[] = {"relocate", "head_stop_only", "none"};
        static const char *const div[] = {"none", "tension_threshold", "constant_rate"};
        static const char *const sub[] = {"uniform", "gradient_k", "gradient_fd"};
        snprintf(b[n++], 96, "mechanisms.speed_load.plugin=%s", sl[pick(2)]);
        long cil_rule = pick(3);
        snprintf(b[n++], 96, "mechanisms.cil.plugin=%s", cil[cil_rule]);
        if (cil_rule == 0) { /* each plugin takes only its own parameters */
            snprintf(b[n++], 96, "mechanisms.cil.K_prime=%.6g", K_prime);
            snprintf(b[n++], 96, "mechanisms.cil.F_CIL=%.6g", F_CIL);
        }
        long division = pick(3);
        snprintf(b[n++], 96, "mechanisms.division.plugin=%s", div[division]);
        if (division == 1) snprintf(b[n++], 96, "mechanisms.division.T_div=%.6g", T_div);
        /* A constant rate grows the cluster as exp(k_div t): at most ~20 fold. */
        double k_div = around(1);
        if (division == 2 && k_div * (double)steps * dt > 3) k_div = 3 / ((double)steps * dt);
        if (division != 0) snprintf(b[n++], 96, "mechanisms.division.k_div=%.6g", k_div);
        snprintf(b[n++], 96, "mechanisms.substrate.plugin=%s", sub[pick(3)]);
        long boundary = pick(3);
        if (boundary == 1) {
            snprintf(b[n++], 96, "mechanisms.boundary.plugin=walls");
            snprintf(b[n++], 96, "mechanisms.boundary.release_step=%ld", pick(steps));
            snprintf(b[n++], 96, "mechanisms.boundary.k_w=%.6g", around(10));
        } else if (boundary == 2) {
            snprintf(b[n++], 96, "mechanisms.boundary.plugin=ring");
            snprintf(b[n++], 96, "mechanisms.boundary.close_step=%ld", pick(steps));
        }
        const char *sets[32];
        for (int i = 0; i < n; i++)
            sets[i] = b[i];
        cc_test_model tm;
        char why[8192];
        if (load(&tm, "cluster50_random", sets, (size_t)n, why, sizeof why) != 0) {
            refused++;
            continue;
        }
        cc_error err = {{0}};
        cc_sim *sim = cc_sim_create(&tm.model, (unsigned long long)set, 0, 1, &err);
        if (!sim) {
            ck_assert_msg(err.message[0] != '\0', "set %ld: create failed silently", set);
            refused++;
            cc_test_model_free(&tm);
            continue;
        }
        long s = 0;
        for (; s < steps; s++) {
            if (cc_sim_step(sim, &err) != 0) {
                /* Harmonic springs let neighbours overlap under a compression
                 * above k_cc l0 (test_zero_gaps): a clear stop, not a fault. */
                if (strstr(err.message, "overlaps")) {
                    overlapped++;
                    break;
                }
                char all[4096] = "";
                for (int i = 0; i < n; i++) {
                    strncat(all, " --set ", sizeof all - strlen(all) - 1);
                    strncat(all, sets[i], sizeof all - strlen(all) - 1);
                }
                ck_abort_msg("set %ld step %ld: %s\n  with%s", set, s, err.message, all);
            }
        }
        if (s == steps) {
            assert_valid(sim, b[0]);
            ran++;
        }
        cc_sim_free(sim);
        cc_test_model_free(&tm);
    }
    fprintf(stderr,
            "stress: %ld random sets ran %ld steps each; %ld refused at load, %ld stopped by "
            "the checker on overlapping neighbours\n",
            ran, steps, refused, overlapped);
    ck_assert_int_ge(ran, n_sets / 2);
}
END_TEST

/* Long runs (tests/bench/stress.sh, CC_STRESS_LONG=1): 10^6 steps of one
 * cell, which travels ~80 mm. At the end the invariants must hold, and the
 * maintained adhesion sums must not have drifted: rebuilding them and
 * solving again moves the cell by no more than rounding. */
START_TEST(test_long_single)
{
    long steps = env_long("CC_STRESS_LONG", 0) ? 1000000 : 0;
    if (!steps) return;
    for (int f = 0; f < 2; f++) {
        const char *sets[] = {forms[f]};
        cc_test_model tm;
        cc_sim *sim = run_case(&tm, "single_cell", sets, 1, 0);
        sim->check_invariants = 0;
        cc_test_run(sim, steps);
        cc_error err = {{0}};
        ck_assert_msg(cc_check_invariants(sim, "end", &err) == 0, "%s", err.message);
        cc_state *st = &sim->st;
        double x = st->x[0], scale;
        double net = cc_net_force(st, sim->P, 0, &scale);
        cc_sums_refresh_all(st);
        ck_assert(cc_equilibrate(st, sim->P, &sim->eq, &err) == 0);
        double drift = fabs(st->x[0] - x);
        fprintf(stderr,
                "stress: %s, %ld steps: x = %.6g um, net force %.3g nN (largest force %.3g nN), "
                "re-solved from rebuilt sums moves x by %.3g um\n",
                forms[f], steps, x, net, scale, drift);
        ck_assert_msg(drift <= 1e-9 * (1 + fabs(x)), "drift %g um", drift);
        cc_sim_free(sim);
        cc_test_model_free(&tm);
    }
}
END_TEST

/* Warnings of `cellclutch check` (core/model/model_warnings.c): none for the
 * shipped models, and each unsound setting named with its number. */
static void expect_warnings(const char *model, const char *const *sets, size_t n_sets, int count,
                            const char *const *texts)
{
    cc_test_model tm;
    char why[4096];
    ck_assert_msg(load(&tm, model, sets, n_sets, why, sizeof why) == 0, "%s", why);
    cc_diag d = {0};
    int got = cc_model_warnings(&tm.model, &d);
    const char *text = cc_diag_text(&d);
    ck_assert_msg(got == count && d.warnings == count, "%s: %d warnings, expected %d:\n%s",
                  n_sets ? sets[0] : model, got, count, text);
    for (int i = 0; texts && texts[i]; i++)
        ck_assert_msg(strstr(text, texts[i]), "no '%s' in:\n%s", texts[i], text);
    cc_diag_free(&d);
    cc_test_model_free(&tm);
}

START_TEST(test_warnings)
{
    expect_warnings("cluster50_random", NULL, 0, 0, NULL);
    expect_warnings("single_cell", NULL, 0, 0, NULL);
    expect_warnings("two_cells_head_on", NULL, 0, 0, NULL);
    const char *dt5[] = {"run.dt=0.05"};
    const char *dt5_texts[] = {"K dt = 0.5, 27 % above", "k_off dt = K exp(f/F_d) dt = 1.9",
                               "takes only r_contr L0 / (v_f dt) = 4 steps", NULL};
    expect_warnings("single_cell", dt5, 1, 3, dt5_texts);
    const char *sat[] = {"run.dt=0.2"};
    const char *sat_texts[] = {"min(1, K dt) saturates: K dt = 2", NULL};
    expect_warnings("single_cell", sat, 1, 3, sat_texts);
    /* The exact form has no attachment warning, the detachment one stays. */
    const char *exact[] = {"run.dt=0.05", "run.detach_probability=exact"};
    const char *exact_texts[] = {"dt = 1.9 (> 1) per step", NULL};
    expect_warnings("single_cell", exact, 2, 2, exact_texts);
    const char *soft[] = {"params.l0=1", "cells.spacing=12"};
    const char *soft_texts[] = {"k_cc l0 = 1 nN", "the 1.5 nN a head pushes with (F_hs)", NULL};
    expect_warnings("cluster50_random", soft, 2, 1, soft_texts);
    const char *no_stop[] = {"params.l0=5", "mechanisms.cil.plugin=none"};
    const char *no_stop_texts[] = {"the 10 nN a head pushes with (T_s, no head stop)", NULL};
    expect_warnings("cluster50_random", no_stop, 2, 1, no_stop_texts);
    const char *cil[] = {"mechanisms.cil.K_prime=200"};
    const char *cil_texts[] = {"K' exp(F_hs/F_CIL) dt = 5.44", NULL};
    expect_warnings("cluster50_random", cil, 1, 1, cil_texts);
    const char *stiff[] = {"params.k_cc=1e12"};
    const char *stiff_texts[] = {"k_cc / k = 1e+12, so forces keep only ~4 of 16 digits", NULL};
    expect_warnings("cluster50_random", stiff, 1, 1, stiff_texts);
    const char *div[] = {"mechanisms.division.plugin=tension_threshold",
                         "mechanisms.division.k_div=20"};
    const char *div_texts[] = {"k_div dt = 0.2", NULL};
    expect_warnings("cluster50_random", div, 2, 1, div_texts);
}
END_TEST

/* Two random sets of the long stress run that broke the walls' contact set:
 * soft adhesions, stiff springs and soft walls made an iterated active set
 * alternate until it gave up (set 533; the engine's variates have since
 * been reordered, so this seed no longer reaches that state and the case
 * stays as a stress case), and an absolute slack let a very stiff wall pull
 * on a cluster ~10 nm long (set 168, which fails without the fix). */
START_TEST(test_wall_contact_sets)
{
    RUN("cluster50_random", 600, "run.seed=533", "params.L0=3.09947", "params.l0=19.2344",
        "params.T_s=8.42806", "params.v_f=16.0339", "params.r_contr=0.868229",
        "params.F_hs=0.00499409", "params.k_cc=102.279", "params.k=0.00901769",
        "params.K=0.0272786", "params.F_d=0.00394614", "params.N_back=10", "params.N_front=8",
        "cells.count=4", "cells.spacing=37.2308767", "cells.polarity=random", "run.dt=0.17258",
        "mechanisms.cil.plugin=none", "mechanisms.division.plugin=constant_rate",
        "mechanisms.division.k_div=0.00149287", "mechanisms.boundary.plugin=walls",
        "mechanisms.boundary.release_step=547", "mechanisms.boundary.k_w=0.0106409");
    RUN("cluster50_random", 5, "run.seed=168", "params.L0=0.000138173", "params.l0=0.000329593",
        "params.T_s=0.000257069", "params.v_f=474.141", "params.r_contr=0.644663",
        "params.F_hs=0.00905538", "params.k_cc=1.54849e-05", "params.k=8.97184e-06",
        "params.K=1.35504e+06", "params.F_d=2.9997", "params.N_back=7", "params.N_front=9",
        "mechanisms.cil.K_prime=176248", "mechanisms.cil.F_CIL=0.00316243", "cells.count=11",
        "cells.spacing=0.00083443028", "cells.polarity=split", "run.dt=0.116705",
        "run.detach_probability=exact", "mechanisms.cil.plugin=relocate",
        "mechanisms.division.plugin=none", "mechanisms.boundary.plugin=walls",
        "mechanisms.boundary.release_step=97", "mechanisms.boundary.k_w=945298");
}
END_TEST

static Suite *stress_suite(void)
{
    Suite *s = suite_create("stress");
    TCase *tc = tcase_create("edges");
    tcase_set_timeout(tc, env_long("CC_STRESS_LONG", 0) ? 3600 : 120);
    tcase_add_test(tc, test_exp_overflow);
    tcase_add_test(tc, test_huge_dt);
    tcase_add_test(tc, test_few_cells);
    tcase_add_test(tc, test_small_rings);
    tcase_add_test(tc, test_all_detached);
    tcase_add_test(tc, test_zero_gaps);
    tcase_add_test(tc, test_ill_conditioned);
    tcase_add_test(tc, test_far_from_origin);
    tcase_add_test(tc, test_random_sets);
    tcase_add_test(tc, test_warnings);
    tcase_add_test(tc, test_wall_contact_sets);
    tcase_add_test(tc, test_long_single);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(stress_suite)
