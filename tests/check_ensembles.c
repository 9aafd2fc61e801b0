/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of ensembles and sweeps (core/run/ensemble.h, core/model/sweep.h, merge):
 * results do not depend on the thread count (summaries byte-identical but
 * for wall_seconds, every HDF5 dataset and attribute identical), a sweep's
 * shards merged equal a single run, and the sweep block expands as product
 * and zip with FILE:LINE:COL errors for what is wrong in it. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <hdf5.h>

#include "h5_compare.h"
#include "model_load.h"
#include "plugin_registry.h"
#include "run.h"
#include "sweep.h"
#include "test_util.h"

/* ---- files and commands ----------------------------------------------------- */

static char dir[256];

static void make_dir(void)
{
    snprintf(dir, sizeof dir, "/tmp/cc_ensembles_XXXXXX");
    ck_assert_ptr_nonnull(mkdtemp(dir));
}

static void sh(const char *fmt, const char *arg1, const char *arg2)
{
    char cmd[4096], inner[3072];
    snprintf(inner, sizeof inner, fmt, arg1, arg2);
    snprintf(cmd, sizeof cmd, "cd %s && %s", dir, inner);
    int rc = system(cmd);
    ck_assert_msg(rc == 0, "command failed (%d): %s", rc, cmd);
}

static const char sweep_model[] = "name: ens\n"
                                  "cells: {count: 8, polarity: random}\n"
                                  "mechanisms:\n"
                                  "  division: {plugin: tension_threshold, T_div: 5}\n"
                                  "  substrate: {plugin: gradient_k, slope: 0.02}\n"
                                  "run: {steps: 400, samples: 3, seed: 7}\n"
                                  "output: {every: 25}\n"
                                  "sweep:\n"
                                  "  product:\n"
                                  "    mechanisms.division.k_div: [0.5, 2]\n"
                                  "  zip:\n"
                                  "    params.F_d: [0.5, 0.75, 1.0]\n"
                                  "    run.seed: [1, 2, 3]\n";

static void write_model(const char *name, const char *text)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    ck_assert_ptr_nonnull(f);
    fputs(text, f);
    fclose(f);
}

static char *at(const char *name)
{
    static char buf[4][512];
    static int k;
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", dir, name);
    return buf[k];
}

/* ---- thread-count invariance ------------------------------------------------ */

START_TEST(test_run_threads_identical)
{
    make_dir();
    const char *common = CC_EXE " run " CC_SOURCE_DIR "/models/cluster50_random.yaml "
                                "--set run.steps=300 --set output.every=7 --samples 5 -q";
    sh("%s --threads 1 -o t1.h5 --summary t1.json", common, "");
    sh("%s --threads 2 -o t2.h5 --summary t2.json", common, "");
    sh("%s --threads 3 -o t3.h5 --summary t3.json", common, "");
    assert_same_summary(at("t1.json"), at("t2.json"));
    assert_same_summary(at("t1.json"), at("t3.json"));
    ck_assert_msg(same_h5(at("t1.h5"), at("t2.h5")), "1 vs 2 threads: %s", difference);
    ck_assert_msg(same_h5(at("t1.h5"), at("t3.h5")), "1 vs 3 threads: %s", difference);
    /* the comparison does see a different run */
    sh("%s --threads 2 --seed 99 -o t4.h5", common, "");
    ck_assert(!same_h5(at("t1.h5"), at("t4.h5")));
}
END_TEST

/* In-process: summaries bit for bit, many more samples than the window. */
START_TEST(test_run_api_threads_identical)
{
    cc_plugin_registry *reg = cc_registry_new(cc_static_plugins);
    cc_diag d = {0};
    cc_model m;
    const char *sets[] = {"run.steps=200", "cells.count=5"};
    ck_assert_int_eq(cc_model_load_text(&m, "<test>", cc_model_default_text(), sets, 2, reg, &d),
                     0);
    cc_run_result r1, r4;
    cc_error err = {{0}};
    cc_run_options o = {.seed = 3, .samples = 23, .threads = 1};
    ck_assert_int_eq(cc_run(&m, &o, &r1, &err), 0);
    o.threads = 4;
    ck_assert_int_eq(cc_run(&m, &o, &r4, &err), 0);
    ck_assert_int_eq(r1.n_samples, r4.n_samples);
    ck_assert(memcmp(r1.samples, r4.samples, (size_t)r1.n_samples * sizeof *r1.samples) == 0);
    free(r1.samples);
    free(r4.samples);
    cc_model_free(&m);
    cc_diag_free(&d);
    cc_registry_free(reg);
}
END_TEST

START_TEST(test_sweep_threads_identical)
{
    make_dir();
    write_model("ens.yaml", sweep_model);
    sh("%s sweep ens.yaml -q --threads 1 -o a.h5 --summary a.json", CC_EXE, "");
    sh("%s sweep ens.yaml -q --threads 2 -o b.h5 --summary b.json", CC_EXE, "");
    assert_same_summary(at("a.json"), at("b.json"));
    ck_assert_msg(same_h5(at("a.h5"), at("b.h5")), "1 vs 2 threads: %s", difference);
}
END_TEST

/* ---- shards and merge ------------------------------------------------------- */

START_TEST(test_shards_merge_to_single_run)
{
    make_dir();
    write_model("ens.yaml", sweep_model);
    sh("%s sweep ens.yaml -q --threads 2 -o all.h5 --summary all.json", CC_EXE, "");
    for (int i = 0; i < 3; i++) {
        char opt[64];
        snprintf(opt, sizeof opt, "--shard %d/3 -o s%d.h5", i, i);
        sh("%s sweep ens.yaml -q --threads 1 %s", CC_EXE, opt);
    }
    /* shards in any order */
    sh("%s merge merged.h5 s2.h5 s0.h5 s1.h5 -q --summary merged.json", CC_EXE, "");
    ck_assert_msg(same_h5(at("all.h5"), at("merged.h5")), "merged vs single: %s", difference);
    assert_same_summary(at("all.json"), at("merged.json"));
    /* a shard missing or given twice is refused, and leaves no output */
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "cd %s && %s merge bad.h5 s0.h5 s1.h5 -q 2>/dev/null", dir, CC_EXE);
    ck_assert_int_ne(system(cmd), 0);
    snprintf(cmd, sizeof cmd, "cd %s && %s merge bad.h5 s0.h5 s1.h5 s1.h5 s2.h5 -q 2>/dev/null",
             dir, CC_EXE);
    ck_assert_int_ne(system(cmd), 0);
    ck_assert_int_ne(access(at("bad.h5"), F_OK), 0);
}
END_TEST

#ifdef CC_HAVE_MPI
/* mpirun -n 3 (rank 0 writes, two ranks simulate) writes the serial file.
 * Leak checking is off for the MPI processes: OpenMPI keeps allocations
 * past MPI_Finalize, which a sanitizer build would report. */
START_TEST(test_mpi_sweep_identical)
{
    make_dir();
    write_model("ens.yaml", sweep_model);
    sh("%s sweep ens.yaml -q --threads 1 -o serial.h5 --summary serial.json", CC_EXE, "");
    sh("ASAN_OPTIONS=detect_leaks=0 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
       "mpirun --oversubscribe -n 3 "
       "%s sweep ens.yaml -q -o mpi.h5 --summary mpi.json",
       CC_EXE, "");
    ck_assert_msg(same_h5(at("serial.h5"), at("mpi.h5")), "serial vs MPI: %s", difference);
    assert_same_summary(at("serial.json"), at("mpi.json"));
    /* a shard under MPI is the same shard */
    sh("%s sweep ens.yaml -q --shard 1/2 -o s1.h5", CC_EXE, "");
    sh("ASAN_OPTIONS=detect_leaks=0 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
       "mpirun --oversubscribe -n 2 "
       "%s sweep ens.yaml -q --shard 1/2 -o m1.h5",
       CC_EXE, "");
    ck_assert_msg(same_h5(at("s1.h5"), at("m1.h5")), "shard serial vs MPI: %s", difference);
}
END_TEST
#endif

/* ---- expansion ---------------------------------------------------------------- */

static void expect_value(const cc_model_override *o, const char *key, const char *value)
{
    ck_assert_str_eq(o->key, key);
    ck_assert_str_eq(o->value->value, value);
}

START_TEST(test_sweep_expansion)
{
    cc_sweep s;
    cc_diag d = {0};
    const char *text = "sweep:\n"
                       "  product:\n"
                       "    params.k: [0.5, 1, 2]\n"
                       "    run.seed: [1, 2]\n"
                       "  zip:\n"
                       "    - {params.F_d: [0.5, 0.75], params.k_cc: [1, 3]}\n";
    ck_assert_int_eq(cc_sweep_read(&s, "m.yaml", text, NULL, 0, &d), 0);
    ck_assert(s.present);
    ck_assert_uint_eq(s.n_points, 12);
    ck_assert_uint_eq(s.n_keys, 4);
    cc_model_override o[4];
    cc_sweep_point(&s, 0, o);
    expect_value(&o[0], "params.k", "0.5");
    expect_value(&o[1], "run.seed", "1");
    expect_value(&o[2], "params.F_d", "0.5");
    expect_value(&o[3], "params.k_cc", "1");
    cc_sweep_point(&s, 1, o); /* the last factor varies fastest */
    expect_value(&o[2], "params.F_d", "0.75");
    expect_value(&o[3], "params.k_cc", "3");
    cc_sweep_point(&s, 11, o);
    expect_value(&o[0], "params.k", "2");
    expect_value(&o[1], "run.seed", "2");
    expect_value(&o[2], "params.F_d", "0.75");
    cc_sweep_free(&s);

    /* --set can give or change the sweep block (a dotted sweep key is one
     * key, so it is given inside a flow mapping) */
    const char *sets[] = {"sweep.product={params.k: [1, 2, 4, 8], run.seed: [1, 2]}"};
    ck_assert_int_eq(cc_sweep_read(&s, "m.yaml", text, sets, 1, &d), 0);
    ck_assert_uint_eq(s.n_points, 16);
    cc_sweep_free(&s);

    /* no block: one point */
    ck_assert_int_eq(cc_sweep_read(&s, "m.yaml", "run: {steps: 3}\n", NULL, 0, &d), 0);
    ck_assert(!s.present);
    ck_assert_uint_eq(s.n_points, 1);
    cc_sweep_free(&s);
    ck_assert_int_eq(d.errors, 0);
    cc_diag_free(&d);
}
END_TEST

static void expect_error(const char *text, const char *message)
{
    cc_sweep s;
    cc_diag d = {0};
    ck_assert_int_ne(cc_sweep_read(&s, "m.yaml", text, NULL, 0, &d), 0);
    ck_assert_msg(strstr(cc_diag_text(&d), message), "expected '%s' in:\n%s", message,
                  cc_diag_text(&d));
    cc_sweep_free(&s);
    cc_diag_free(&d);
}

START_TEST(test_sweep_errors)
{
    expect_error("sweep:\n  zip:\n    params.F_d: [0.5, 0.75]\n    params.k: [1, 2, 3]\n",
                 "m.yaml:4:15: error: zipped lists must have equal lengths: 'params.k' has 3 "
                 "values but 'params.F_d' (line 3) has 2");
    expect_error("sweep:\n  prodcut: {params.k: [1]}\n",
                 "m.yaml:2:3: error: unknown key 'prodcut' in 'sweep'; did you mean 'product'?");
    expect_error("sweep:\n  product:\n    params.k: 2\n",
                 "m.yaml:3:15: error: sweep values of 'params.k' must be a list");
    expect_error("sweep:\n  product:\n    params.k: []\n", "m.yaml:3:15: error: sweep values of "
                                                           "'params.k' are an empty list");
    expect_error("sweep:\n  product:\n    seed: [1, 2]\n",
                 "m.yaml:3:5: error: sweep key 'seed' must be a dotted path");
    expect_error("sweep:\n  product: {params.k: [1]}\n  zip: {params.k: [2]}\n",
                 "m.yaml:3:9: error: sweep key 'params.k' is swept twice (first at line 2)");
    expect_error("sweep: [1, 2]\n", "m.yaml:1:8: error: 'sweep' must be a mapping");
}
END_TEST

/* Bad keys and values of a point are reported where the sweep gives them. */
START_TEST(test_sweep_point_validation)
{
    const char *text = "run: {steps: 10}\n"
                       "sweep:\n"
                       "  product:\n"
                       "    params.kk: [1]\n"
                       "    params.k: [-2]\n";
    cc_sweep s;
    cc_diag d = {0};
    ck_assert_int_eq(cc_sweep_read(&s, "m.yaml", text, NULL, 0, &d), 0);
    cc_model_override o[2];
    cc_sweep_point(&s, 0, o);
    cc_plugin_registry *reg = cc_registry_new(cc_static_plugins);
    cc_model m;
    ck_assert_int_ne(cc_model_load_text_with(&m, "m.yaml", text, NULL, 0, o, 2, reg, &d), 0);
    const char *msg = cc_diag_text(&d);
    ck_assert_msg(strstr(msg, "m.yaml:4:12: error: unknown key 'kk' in 'params'; did you mean "
                              "'k'?"),
                  "%s", msg);
    ck_assert_msg(strstr(msg, "m.yaml:5:16: error: 'k' = -2 is out of range"), "%s", msg);
    cc_diag_free(&d);
    cc_sweep_free(&s);
    cc_registry_free(reg);
}
END_TEST

static Suite *make_suite(void)
{
    Suite *s = suite_create("ensembles");
    TCase *t = tcase_create("threads");
    tcase_set_timeout(t, 300);
    tcase_add_test(t, test_run_threads_identical);
    tcase_add_test(t, test_run_api_threads_identical);
    tcase_add_test(t, test_sweep_threads_identical);
    suite_add_tcase(s, t);
    TCase *m = tcase_create("shards");
    tcase_set_timeout(m, 300);
    tcase_add_test(m, test_shards_merge_to_single_run);
#ifdef CC_HAVE_MPI
    tcase_add_test(m, test_mpi_sweep_identical);
#endif
    suite_add_tcase(s, m);
    TCase *e = tcase_create("sweep");
    tcase_add_test(e, test_sweep_expansion);
    tcase_add_test(e, test_sweep_errors);
    tcase_add_test(e, test_sweep_point_validation);
    suite_add_tcase(s, e);
    return s;
}

CC_TEST_MAIN(make_suite)
