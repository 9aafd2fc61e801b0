/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Helpers for the engine tests: load a model of models/ with --set style
 * overrides through the static plugin table, and make a sample from it. */
#ifndef CC_SIM_UTIL_H
#define CC_SIM_UTIL_H

#include <check.h>
#include <stdio.h>
#include <stdlib.h>

#include "model_load.h"
#include "plugin_registry.h"
#include "sim.h"

typedef struct cc_test_model {
    cc_plugin_registry *reg;
    cc_model model;
} cc_test_model;

static inline char *cc_test_read_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    ck_assert_msg(f != NULL, "cannot open %s", path);
    fseek(f, 0, SEEK_END);
    long size = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *text = malloc((size_t)size + 1);
    ck_assert_ptr_nonnull(text);
    ck_assert_int_eq(fread(text, 1, (size_t)size, f), (size_t)size);
    text[size] = '\0';
    fclose(f);
    return text;
}

/* Load models/NAME.yaml with the given overrides; the test fails on any
 * diagnostic. */
static inline void cc_test_model_load(cc_test_model *tm, const char *name, const char *const *sets,
                                      size_t n_sets)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/models/%s.yaml", CC_SOURCE_DIR, name);
    char *text = cc_test_read_file(path);
    tm->reg = cc_registry_new(cc_static_plugins);
    ck_assert_ptr_nonnull(tm->reg);
    cc_diag diag = {0};
    int rc = cc_model_load_text(&tm->model, path, text, sets, n_sets, tm->reg, &diag);
    ck_assert_msg(rc == 0, "model %s: %s", name, cc_diag_text(&diag));
    cc_diag_free(&diag);
    free(text);
}

static inline void cc_test_model_free(cc_test_model *tm)
{
    cc_model_free(&tm->model);
    cc_registry_free(tm->reg);
}

static inline cc_sim *cc_test_sim(const cc_test_model *tm, unsigned long long seed, long sample,
                                  int check_invariants)
{
    cc_error err = {{0}};
    cc_sim *sim = cc_sim_create(&tm->model, seed, sample, check_invariants, &err);
    ck_assert_msg(sim != NULL, "cc_sim_create: %s", err.message);
    return sim;
}

static inline void cc_test_run(cc_sim *sim, long steps)
{
    cc_error err = {{0}};
    for (long s = 0; s < steps; s++)
        ck_assert_msg(cc_sim_step(sim, &err) == 0, "step %ld: %s", sim->step, err.message);
}

#endif
