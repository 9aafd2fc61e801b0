/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libcellclutch's JSON functions for bindings (include/cellclutch/engine.h):
 * cellclutch_plugins_json lists the plugins with their schemas;
 * cellclutch_analyze_json is `cellclutch analyze --json`, the same text but
 * for "file" and the added "interrupted"; bad kinds, options and files are
 * messages, never a crash. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cellclutch/engine.h"
#include "test_util.h"

#define MODEL CC_SOURCE_DIR "/models/two_cells_head_on.yaml"

START_TEST(plugins_with_their_schemas)
{
    char *json = NULL;
    cellclutch_messages *msg = NULL;
    ck_assert_int_eq(cellclutch_plugins_json("cil", CC_BUILD_PLUGIN_DIR, &json, &msg),
                     CELLCLUTCH_OK);
    ck_assert_uint_eq(cellclutch_messages_count(msg), 0);
    ck_assert_ptr_nonnull(strstr(json, "\"name\": \"relocate\""));
    ck_assert_ptr_nonnull(strstr(json, "\"name\": \"K_prime\""));
    ck_assert_ptr_nonnull(strstr(json, "\"unit\": \"1/min\""));
    ck_assert_ptr_null(strstr(json, "\"kind\": \"division\"")); /* only the kind asked for */
    cellclutch_text_free(json);
    cellclutch_messages_free(msg);

    ck_assert_int_eq(cellclutch_plugins_json(NULL, CC_BUILD_PLUGIN_DIR, &json, &msg),
                     CELLCLUTCH_OK);
    for (const char *const *k =
             (const char *const[]){"speed_load", "cil", "division", "boundary", "substrate", NULL};
         *k; k++) {
        char want[64];
        snprintf(want, sizeof want, "\"kind\": \"%s\"", *k);
        ck_assert_msg(strstr(json, want) != NULL, "no %s plugin listed", *k);
    }
    cellclutch_text_free(json);
    cellclutch_messages_free(msg);

    ck_assert_int_eq(cellclutch_plugins_json("colour", NULL, &json, &msg), CELLCLUTCH_BAD_INPUT);
    ck_assert_ptr_null(json);
    ck_assert_uint_eq(cellclutch_messages_count(msg), 1);
    ck_assert_ptr_nonnull(strstr(cellclutch_message(msg, 0), "unknown plugin kind 'colour'"));
    cellclutch_messages_free(msg);
    ck_assert_int_eq(cellclutch_plugins_json(NULL, NULL, NULL, NULL), CELLCLUTCH_BAD_INPUT);
}
END_TEST

START_TEST(analysis_is_the_command_lines)
{
    char h5[] = "/tmp/cc_embed_json_XXXXXX", out[] = "/tmp/cc_embed_json_XXXXXX";
    int fd = mkstemp(h5);
    ck_assert_int_ge(fd, 0);
    close(fd);
    unlink(h5); /* `run -o` makes it new */
    fd = mkstemp(out);
    ck_assert_int_ge(fd, 0);
    close(fd);
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "%s run %s --set run.steps=3000 --samples 3 -o %s -q", CC_EXE, MODEL,
             h5);
    ck_assert_int_eq(system(cmd), 0);
    static const char *const kinds[][3] = {{"speed", "--transient 2", "transient=2"},
                                           {"domains", "", NULL},
                                           {"tension-profile", "--cells 1", "cells=1"},
                                           {"com", "", NULL}};
    for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
        snprintf(cmd, sizeof cmd, "%s analyze %s --what %s --json %s > %s", CC_EXE, h5, kinds[k][0],
                 kinds[k][1], out);
        ck_assert_int_eq(system(cmd), 0);
        char *want = cc_test_slurp(out);
        ck_assert_ptr_nonnull(want);
        const char *opt[] = {kinds[k][2]};
        char *json = NULL;
        cellclutch_messages *msg = NULL;
        ck_assert_int_eq(
            cellclutch_analyze_json(h5, kinds[k][0], opt, kinds[k][2] ? 1 : 0, &json, &msg),
            CELLCLUTCH_OK);
        ck_assert_ptr_nonnull(strstr(json, "\"interrupted\": false"));
        /* the same document as the command line prints, byte for byte */
        ck_assert_msg(strcmp(want, json) == 0, "%s differs:\n%s\nvs\n%s", kinds[k][0], want, json);
        cellclutch_text_free(json);
        cellclutch_messages_free(msg);
        free(want);
    }

    /* errors: an unknown analysis, a bad option, a file that is no output */
    char *json = NULL;
    cellclutch_messages *msg = NULL;
    ck_assert_int_eq(cellclutch_analyze_json(h5, "colour", NULL, 0, &json, &msg),
                     CELLCLUTCH_BAD_INPUT);
    ck_assert_ptr_null(json);
    ck_assert_ptr_nonnull(strstr(cellclutch_message(msg, 0), "unknown analysis 'colour'"));
    cellclutch_messages_free(msg);
    const char *bad[][1] = {{"v1=-1"}, {"v1"}, {"cells=0.5"}, {"nope=1"}, {"times=abc"}};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        ck_assert_int_eq(cellclutch_analyze_json(h5, "release-wave", bad[i], 1, &json, &msg),
                         CELLCLUTCH_BAD_INPUT);
        ck_assert_ptr_null(json);
        ck_assert_uint_eq(cellclutch_messages_count(msg), 1);
        cellclutch_messages_free(msg);
    }
    ck_assert_int_eq(cellclutch_analyze_json(out, "speed", NULL, 0, &json, &msg),
                     CELLCLUTCH_BAD_INPUT); /* a JSON file, no HDF5 */
    ck_assert_uint_eq(cellclutch_messages_count(msg), 1);
    cellclutch_messages_free(msg);
    ck_assert_int_eq(cellclutch_analyze_json(NULL, "speed", NULL, 0, &json, &msg),
                     CELLCLUTCH_BAD_INPUT);
    cellclutch_messages_free(msg);
    unlink(h5);
    unlink(out);
}
END_TEST

static Suite *embed_json_suite(void)
{
    Suite *s = suite_create("embed_json");
    TCase *tc = tcase_create("json");
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, plugins_with_their_schemas);
    tcase_add_test(tc, analysis_is_the_command_lines);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(embed_json_suite)
