/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The boundary plugin's state block survives a checkpoint: a run with
 * moving walls (their places, contact set and release all in the plugin's
 * state), stopped by SIGINT while the walls move and resumed, writes the
 * same file as the run left alone. */
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <hdf5.h>

#include "h5_compare.h"
#include "scratch_folder.h"
#include "test_util.h"

static int sh(const char *cmd)
{
    char full[4096];
    snprintf(full, sizeof full, "cd %s && %s >>log 2>&1", dir, cmd);
    int rc = system(full);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128 + WTERMSIG(rc);
}

#define MODEL_ARGS                                                                                 \
    CC_SOURCE_DIR "/models/moving_walls_compression.yaml", "--set", "cells.count=30", "--set",     \
        "run.steps=40000", "--set", "mechanisms.boundary.left_speed=0.02", "--set",                \
        "mechanisms.boundary.right_speed=-0.02", "--set",                                          \
        "mechanisms.boundary.release_step=30000", "--set", "output.every=100", "--samples", "2",   \
        "-q"

START_TEST(test_moving_walls_resume)
{
    make_dir("cc_boundary_resume");
    ck_assert_int_eq(sh(CC_EXE " run " CC_SOURCE_DIR "/models/moving_walls_compression.yaml "
                               "--set cells.count=30 --set run.steps=40000 --set "
                               "mechanisms.boundary.left_speed=0.02 --set "
                               "mechanisms.boundary.right_speed=-0.02 --set "
                               "mechanisms.boundary.release_step=30000 --set output.every=100 "
                               "--samples 2 -q -o ref.h5 --summary ref.json"),
                     0);
    pid_t pid = fork();
    ck_assert(pid >= 0);
    if (pid == 0) {
        if (chdir(dir) != 0) _exit(99);
        int fd = open("log", O_WRONLY | O_CREAT | O_APPEND, 0644);
        if (fd >= 0) {
            dup2(fd, 1);
            dup2(fd, 2);
        }
        execl(CC_EXE, CC_EXE, "run", MODEL_ARGS, "-o", "i.h5", "--summary", "i.json",
              "--checkpoint-every", "2000", (char *)NULL);
        _exit(98);
    }
    for (int i = 0; i < 6000 && !exists(at("i.h5.ckpt")); i++) {
        struct timespec ts = {0, 10000000L};
        nanosleep(&ts, NULL);
    }
    ck_assert_msg(exists(at("i.h5.ckpt")), "no checkpoint after a minute");
    kill(pid, SIGINT);
    int status;
    ck_assert(waitpid(pid, &status, 0) == pid);
    ck_assert_msg(WIFEXITED(status) && WEXITSTATUS(status) == 130,
                  "the run was not stopped by SIGINT: make it longer");
    ck_assert_int_eq(sh(CC_EXE " resume i.h5.ckpt --summary i.json -q"), 0);
    ck_assert_msg(same_h5(at("ref.h5"), at("i.h5")), "interrupted and resumed: %s", difference);
    assert_same_summary(at("ref.json"), at("i.json"));
    remove_dir();
}
END_TEST

int main(void)
{
    Suite *s = suite_create("boundary_resume");
    TCase *tc = tcase_create("resume");
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, test_moving_walls_resume);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? 0 : 1;
}
