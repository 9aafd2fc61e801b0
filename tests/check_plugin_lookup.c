/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Looking a plugin up by name opens only the files of that name: a
 * misspelt name opens no library on the search path (their constructors
 * would run), and the suggestion comes from the folders' file names. Only
 * listing the plugins of a kind opens the files it lists. */
#include <dlfcn.h>
#include <stddef.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "plugin_registry.h"
#include "test_util.h"

static char dir[256], marker[300], in_kind[400], flat[400];

static void copy_file(const char *from, const char *to)
{
    int in = open(from, O_RDONLY), out = open(to, O_WRONLY | O_CREAT | O_TRUNC, 0755);
    ck_assert_msg(in >= 0 && out >= 0, "copy %s -> %s", from, to);
    char buf[65536];
    ssize_t n;
    while ((n = read(in, buf, sizeof buf)) > 0)
        ck_assert_int_eq(write(out, buf, (size_t)n), n);
    close(in);
    close(out);
}

/* A search-path folder holding libraries whose constructors create the
 * marker: DIR/speed_load/linear_clutch_fast.so and DIR/stray.so. */
static void make_search_folder(void)
{
    snprintf(dir, sizeof dir, "%s/cc-lookup.XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    ck_assert_ptr_nonnull(mkdtemp(dir));
    char sub[300];
    snprintf(sub, sizeof sub, "%s/speed_load", dir);
    ck_assert_int_eq(mkdir(sub, 0755), 0);
    snprintf(in_kind, sizeof in_kind, "%s/linear_clutch_fast.so", sub);
    snprintf(flat, sizeof flat, "%s/stray.so", dir);
    snprintf(marker, sizeof marker, "%s/marker", dir);
    copy_file(CC_TEST_PLUGIN_DIR "/constructor_marker.so", in_kind);
    copy_file(CC_TEST_PLUGIN_DIR "/constructor_marker.so", flat);
    setenv("CELLCLUTCH_PLUGIN_PATH", dir, 1);
    setenv("CC_TEST_MARKER", marker, 1);
}

static void remove_search_folder(void)
{
    char sub[300];
    snprintf(sub, sizeof sub, "%s/speed_load", dir);
    unlink(in_kind);
    unlink(flat);
    unlink(marker);
    rmdir(sub);
    rmdir(dir);
}

/* Whether the library at path is loaded in this process. */
static int loaded(const char *path)
{
    void *h = dlopen(path, RTLD_NOW | RTLD_NOLOAD);
    if (h) dlclose(h);
    return h != NULL;
}

static void expect_nothing_opened(const char *when)
{
    ck_assert_msg(access(marker, F_OK) != 0, "%s ran a constructor on the search path", when);
    ck_assert_msg(!loaded(in_kind), "%s loaded %s", when, in_kind);
    ck_assert_msg(!loaded(flat), "%s loaded %s", when, flat);
}

START_TEST(test_typo_opens_nothing)
{
    make_search_folder();
    cc_plugin_registry *reg = cc_registry_new(NULL);
    cc_error err = {{0}};
    const char *from = NULL;
    ck_assert_ptr_null(cc_registry_find(reg, CC_KIND_SPEED_LOAD, "linear_clutc", &from, &err));
    expect_nothing_opened("a misspelt name");
    const char *m = err.message;
    ck_assert_msg(strstr(m, "unknown speed_load plugin 'linear_clutc' (did you mean "
                            "'linear_clutch'?)"),
                  "%s", m);
    ck_assert_msg(strstr(m, dir) && strstr(m, CC_BUILD_PLUGIN_DIR), "no search path in: %s", m);
    ck_assert_msg(strstr(m, "linear_clutch_fast"), "the files found are not listed: %s", m);

    /* Near the library's own file name: suggested, not opened. */
    ck_assert_ptr_null(cc_registry_find(reg, CC_KIND_SPEED_LOAD, "linear_clutch_fas", &from, &err));
    expect_nothing_opened("a name near a library's");
    ck_assert_msg(strstr(err.message, "did you mean 'linear_clutch_fast'?"), "%s", err.message);

    /* A real name is found by its file, the rest left alone. */
    const cc_plugin_descriptor *d =
        cc_registry_find(reg, CC_KIND_SPEED_LOAD, "linear_clutch", &from, &err);
    ck_assert_msg(d != NULL, "%s", err.message);
    ck_assert_str_eq(from, CC_BUILD_PLUGIN_DIR "/speed_load/linear_clutch.so");
    expect_nothing_opened("finding linear_clutch");
    cc_registry_free(reg);
    remove_search_folder();
}
END_TEST

START_TEST(test_listing_opens_the_files_it_lists)
{
    make_search_folder();
    cc_plugin_registry *reg = cc_registry_new(NULL);
    const cc_plugin_descriptor *list[64];
    size_t n = cc_registry_list(reg, CC_KIND_SPEED_LOAD, list, NULL, 64);
    ck_assert_uint_ge(n, 3); /* the shipped ones; the marker libraries hold none */
    ck_assert_msg(access(marker, F_OK) == 0, "listing did not open the files of the search path");
    ck_assert(loaded(in_kind));
    ck_assert(loaded(flat));
    cc_registry_free(reg);
    remove_search_folder();
}
END_TEST

/* A plugin without the operation its kind requires (the kinds table's
 * required_op) is refused with the plugin's and the operation's names; the
 * same table without that operation missing passes. */
START_TEST(test_required_operation)
{
    int checked = 0;
    for (int k = 0; k < CC_KIND_COUNT; k++) {
        const cc_kind_info *info = cc_kind_info_of((cc_kind)k);
        if (!info->required_op) continue;
        _Alignas(max_align_t) unsigned char ops[512] = {0};
        ck_assert_uint_le(info->ops_size, sizeof ops);
        memcpy(ops, &info->ops_size, sizeof info->ops_size);
        cc_plugin_descriptor d = {.size = sizeof d,
                                  .abi_major = CC_ABI_MAJOR,
                                  .kind = (cc_kind)k,
                                  .name = "lacking",
                                  .summary = "no required operation",
                                  .ops = ops};
        cc_error err = {{0}};
        ck_assert_int_ne(cc_descriptor_validate(&d, &err), 0);
        char want[128];
        snprintf(want, sizeof want, "%s plugin 'lacking' has no %s operation", info->name,
                 info->required_op_name);
        ck_assert_msg(strstr(err.message, want), "%s: got '%s'", info->name, err.message);
        void (*op)(void) = (void (*)(void))test_required_operation;
        memcpy(ops + info->required_op, &op, sizeof op);
        ck_assert_msg(cc_descriptor_validate(&d, &err) == 0, "%s: %s", info->name, err.message);
        checked++;
    }
    ck_assert_int_ge(checked, 2); /* speed_load's speed, substrate's evaluate */
}
END_TEST

static Suite *lookup_suite(void)
{
    Suite *s = suite_create("plugin_lookup");
    TCase *tc = tcase_create("lookup");
    tcase_add_test(tc, test_typo_opens_nothing);
    tcase_add_test(tc, test_listing_opens_the_files_it_lists);
    tcase_add_test(tc, test_required_operation);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(lookup_suite)
