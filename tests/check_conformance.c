/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of the plugin conformance checks (core/cli/plugin_conformance.c), the
 * ones `cellclutch plugin-check` runs: every shipped plugin passes them,
 * from the static table and from its .so; each deliberately broken test
 * plugin (tests/plugins/) fails the check meant to catch it, and only
 * after the checks before it passed; bad overrides are refused. */
#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

#include "cellclutch/cellclutch.h"
#include "plugin_conformance.h"
#include "plugin_registry.h"
#include "test_util.h"

#define MAX_CHECKS 16

typedef struct outcome {
    const char *check[MAX_CHECKS];
    int passed[MAX_CHECKS];
    char detail[MAX_CHECKS][CC_ERROR_MESSAGE_MAX];
    int n;
} outcome;

static void record(void *context, const char *check, int passed, const char *detail)
{
    outcome *o = context;
    ck_assert_int_lt(o->n, MAX_CHECKS);
    o->check[o->n] = check;
    o->passed[o->n] = passed;
    snprintf(o->detail[o->n], sizeof o->detail[o->n], "%s", detail);
    o->n++;
}

/* Options a plugin needs beyond its defaults to be created at all (the ring
 * must be told how it closes), as a user gives them to plugin-check. */
static const char *const ring_sets[] = {"close_step=10"};

static int run(const cc_plugin_descriptor *d, const char *const *sets, size_t n_sets, outcome *o)
{
    memset(o, 0, sizeof *o);
    cc_conformance_options opt = {.sets = sets, .n_sets = n_sets, .report = record, .context = o};
    cc_error err = {{0}};
    int failed = cc_conformance_run(d, &opt, &err);
    ck_assert_msg(failed >= 0, "%s: options refused: %s", d->name, err.message);
    return failed;
}

static void expect_all_pass(const cc_plugin_descriptor *d, const char *where)
{
    int is_ring = d->kind == CC_KIND_BOUNDARY && strcmp(d->name, "ring") == 0;
    outcome o;
    int failed = run(d, is_ring ? ring_sets : NULL, is_ring ? 1 : 0, &o);
    for (int i = 0; i < o.n; ++i)
        ck_assert_msg(o.passed[i], "%s/%s (%s): %s: %s", cc_kind_name(d->kind), d->name, where,
                      o.check[i], o.detail[i]);
    ck_assert_int_eq(failed, 0);
    ck_assert_int_eq(o.n, 8); /* every check ran */
}

START_TEST(test_static_plugins_conform)
{
    const cc_static_plugin *row = &cc_static_plugins[_i];
    for (unsigned i = 0; row->entry(i); ++i)
        expect_all_pass(row->entry(i), "built in");
}
END_TEST

START_TEST(test_shared_objects_conform)
{
    const cc_static_plugin *row = &cc_static_plugins[_i];
    char path[4096];
    snprintf(path, sizeof path, "%s/%s/%s.so", CC_BUILD_PLUGIN_DIR, row->kind, row->name);
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    ck_assert_msg(h != NULL, "dlopen %s: %s", path, dlerror());
    void *sym = dlsym(h, CC_PLUGIN_ENTRY_SYMBOL);
    ck_assert_ptr_nonnull(sym);
    cc_plugin_entry_fn entry;
    memcpy(&entry, &sym, sizeof entry);
    for (unsigned i = 0; entry(i); ++i)
        expect_all_pass(entry(i), path);
    dlclose(h);
}
END_TEST

/* Each broken plugin and the check that must catch it; `words` must appear
 * in the failure's detail. */
static const struct {
    const char *file, *check, *words;
} broken[] = {
    {"nan_speed", "operations", "not finite"},
    {"leaky_state", "instances", "different results"},
    {"overrun", "operations", "wrote element"},
    {"batch_dependent", "batch", "called alone"},
    {"hidden_state", "repeatable", "different results"},
    {"bad_head_factor", "operations", "outside [0, 1]"},
    {"range_end_inf", "range ends", "softness = 0"},
    {"abi_mismatch", "descriptor", "ABI 99"},
    {"bad_schema", "descriptor", "outside its range"},
    {"small_descriptor", "descriptor", "smaller than"},
    {"layer_half", "operations", "an elastic layer needs both"},
    {"layer_indefinite", "operations", "non-positive off-diagonal"},
    {"layer_nonlocal", "operations", "is not local"},
};

static void *open_test_plugin(const char *file, cc_plugin_entry_fn *entry)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s.so", CC_TEST_PLUGIN_DIR, file);
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    ck_assert_msg(h != NULL, "dlopen %s: %s", path, dlerror());
    void *sym = dlsym(h, CC_PLUGIN_ENTRY_SYMBOL);
    ck_assert_ptr_nonnull(sym);
    memcpy(entry, &sym, sizeof *entry);
    return h;
}

START_TEST(test_broken_plugins_are_caught)
{
    cc_plugin_entry_fn entry;
    void *h = open_test_plugin(broken[_i].file, &entry);
    outcome o;
    int failed = run(entry(0), NULL, 0, &o);
    ck_assert_msg(failed > 0, "%s passed every check", broken[_i].file);
    int found = 0;
    for (int i = 0; i < o.n && !found; ++i) {
        if (strcmp(o.check[i], broken[_i].check) == 0) {
            found = 1;
            ck_assert_msg(!o.passed[i], "%s: check '%s' passed", broken[_i].file, o.check[i]);
            ck_assert_msg(strstr(o.detail[i], broken[_i].words) != NULL,
                          "%s: '%s' does not say '%s'", broken[_i].file, o.detail[i],
                          broken[_i].words);
        } else {
            ck_assert_msg(o.passed[i], "%s: '%s' failed before '%s': %s", broken[_i].file,
                          o.check[i], broken[_i].check, o.detail[i]);
        }
    }
    ck_assert_msg(found, "%s: check '%s' never ran", broken[_i].file, broken[_i].check);
    dlclose(h);
}
END_TEST

/* The ring cannot be made from its defaults: the create check says how to
 * give the missing option. */
START_TEST(test_create_failure_names_the_cause)
{
    const cc_plugin_descriptor *d = NULL;
    for (size_t i = 0; cc_static_plugins[i].entry; ++i)
        if (!strcmp(cc_static_plugins[i].kind, "boundary") &&
            !strcmp(cc_static_plugins[i].name, "ring"))
            d = cc_static_plugins[i].entry(0);
    ck_assert_ptr_nonnull(d);
    outcome o;
    ck_assert_int_eq(run(d, NULL, 0, &o), 1);
    ck_assert_str_eq(o.check[o.n - 1], "create");
    ck_assert_ptr_nonnull(strstr(o.detail[o.n - 1], "close_step"));
    ck_assert_ptr_nonnull(strstr(o.detail[o.n - 1], "--set"));
}
END_TEST

START_TEST(test_bad_overrides_are_refused)
{
    const cc_plugin_descriptor *d = NULL;
    for (size_t i = 0; cc_static_plugins[i].entry; ++i)
        if (!strcmp(cc_static_plugins[i].name, "hill")) d = cc_static_plugins[i].entry(0);
    ck_assert_ptr_nonnull(d);
    static const struct {
        const char *set, *words;
    } bad[] = {
        {"cc=1", "has no parameter 'cc' (it has: c)"},
        {"c=-1", "outside the range"},
        {"c=abc", "finite number"},
        {"c=nan", "finite number"},
        {"=1", "KEY=VALUE"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        const char *sets[] = {bad[i].set};
        cc_conformance_options opt = {.sets = sets, .n_sets = 1};
        cc_error err = {{0}};
        ck_assert_int_eq(cc_conformance_run(d, &opt, &err), -1);
        ck_assert_msg(strstr(err.message, bad[i].words) != NULL, "'%s': '%s' does not say '%s'",
                      bad[i].set, err.message, bad[i].words);
    }
    const char *good[] = {"c=0"};
    cc_conformance_options opt = {.sets = good, .n_sets = 1};
    cc_error err = {{0}};
    ck_assert_int_eq(cc_conformance_run(d, &opt, &err), 0);
}
END_TEST

static Suite *conformance_suite(void)
{
    Suite *s = suite_create("conformance");
    int n = 0;
    while (cc_static_plugins[n].entry)
        ++n;
    TCase *tc = tcase_create("shipped");
    tcase_add_loop_test(tc, test_static_plugins_conform, 0, n);
    tcase_add_loop_test(tc, test_shared_objects_conform, 0, n);
    suite_add_tcase(s, tc);
    tc = tcase_create("broken");
    tcase_add_loop_test(tc, test_broken_plugins_are_caught, 0,
                        (int)(sizeof broken / sizeof broken[0]));
    tcase_add_test(tc, test_create_failure_names_the_cause);
    tcase_add_test(tc, test_bad_overrides_are_refused);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(conformance_suite)
