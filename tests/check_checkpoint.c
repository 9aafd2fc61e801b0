/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of checkpoints (core/run/checkpoint.h) through the command line: a run
 * killed with SIGKILL after a checkpoint, or stopped by SIGINT, and resumed
 * writes the HDF5 file (every dataset and attribute) and the summary (but
 * for wall_seconds) of an uninterrupted run; damaged checkpoints and
 * options that do not go together are refused with exit 2. The runs use
 * run.integrator: midstep, whose state (contraction carried into the next
 * step, recent attachments) is a superset of held's. */
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <hdf5.h>

#include "h5_compare.h"
#include "scratch_folder.h"
#include "test_util.h"

/* Run a shell command in dir; its exit status. */
static int sh(const char *fmt, const char *arg)
{
    char cmd[4096], inner[3072];
    snprintf(inner, sizeof inner, fmt, arg);
    snprintf(cmd, sizeof cmd, "cd %s && %s >>log 2>&1", dir, inner);
    int rc = system(cmd);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128 + WTERMSIG(rc);
}

#define RUN_ARGS                                                                                   \
    CC_EXE, "run", CC_SOURCE_DIR "/models/cluster50_random.yaml", "--set", "run.steps=60000",      \
        "--set", "output.every=40", "--set", "run.integrator=midstep", "--samples", "2", "-q"

/* The same on an elastic substrate (models/MODEL.md §8.1): a resumed run
 * must rebuild the substrate's field from the saved state bit for bit. */
#define ELASTIC_ARGS                                                                               \
    CC_EXE, "run", CC_SOURCE_DIR "/models/cluster50_random.yaml", "--set", "cells.count=20",       \
        "--set", "run.steps=8000", "--set", "output.every=40", "--set",                            \
        "mechanisms.substrate.plugin=elastic_layer", "--set", "mechanisms.substrate.E_h=20",       \
        "--set", "mechanisms.substrate.kappa=0.05", "--samples", "2", "-q"

/* Start `cellclutch run` with the common arguments (or the elastic ones)
 * and these, in dir. */
static pid_t start_run(int elastic, const char *out, const char *summary, const char *every)
{
    pid_t pid = fork();
    ck_assert(pid >= 0);
    if (pid == 0) {
        if (chdir(dir) != 0) _exit(99);
        int fd = open("log", O_WRONLY | O_CREAT | O_APPEND, 0644);
        if (fd >= 0) {
            dup2(fd, 1);
            dup2(fd, 2);
        }
        if (elastic)
            execl(CC_EXE, ELASTIC_ARGS, "-o", out, "--summary", summary, "--checkpoint-every",
                  every, (char *)NULL);
        else
            execl(CC_EXE, RUN_ARGS, "-o", out, "--summary", summary, "--checkpoint-every", every,
                  (char *)NULL);
        _exit(98);
    }
    return pid;
}

static pid_t start(const char *out, const char *summary, const char *every)
{
    return start_run(0, out, summary, every);
}

/* Wait until path exists (the run's first checkpoint), at most a minute. */
static void wait_for(const char *path, pid_t pid)
{
    for (int i = 0; i < 6000 && !exists(path); i++) {
        int status;
        ck_assert_msg(waitpid(pid, &status, WNOHANG) == 0, "the run ended before %s appeared",
                      path);
        sleep_ms(10);
    }
    ck_assert_msg(exists(path), "no %s after a minute", path);
}

static int finish(pid_t pid)
{
    int status;
    ck_assert(waitpid(pid, &status, 0) == pid);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

static int h5_int_attr(const char *path, const char *name)
{
    hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    ck_assert_msg(f >= 0, "cannot open %s", path);
    int v = -1;
    hid_t a = H5Aopen(f, name, H5P_DEFAULT);
    ck_assert_msg(a >= 0, "%s has no attribute %s", path, name);
    ck_assert(H5Aread(a, H5T_NATIVE_INT, &v) >= 0);
    H5Aclose(a);
    H5Fclose(f);
    return v;
}

static void copy_prefix(const char *from, const char *to, long drop)
{
    char *s = NULL;
    FILE *f = fopen(from, "rb");
    ck_assert_ptr_nonnull(f);
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    s = malloc((size_t)n);
    ck_assert_int_eq(fread(s, 1, (size_t)n, f), (size_t)n);
    fclose(f);
    FILE *g = fopen(to, "wb");
    ck_assert_ptr_nonnull(g);
    fwrite(s, 1, (size_t)(n - drop), g);
    fclose(g);
    free(s);
}

START_TEST(test_kill_interrupt_resume)
{
    make_dir("cc_checkpoint");
    const char *ref = CC_EXE " run " CC_SOURCE_DIR "/models/cluster50_random.yaml --set "
                             "run.steps=60000 --set output.every=40 --set "
                             "run.integrator=midstep --samples 2 -q";
    ck_assert_int_eq(sh("%s -o ref.h5 --summary ref.json", ref), 0);

    /* SIGKILL after a checkpoint, then resume */
    pid_t pid = start("k.h5", "k.json", "4000");
    wait_for(at("k.h5.ckpt"), pid);
    sleep_ms(700);
    kill(pid, SIGKILL);
    ck_assert_int_eq(finish(pid), 128 + SIGKILL);
    ck_assert_msg(!exists(at("k.h5")), "the run finished before it was killed: make it longer");
    ck_assert_int_eq(sh(CC_EXE " resume %s -q", "k.h5.ckpt"), 2); /* the summary is not derived */
    ck_assert_int_eq(
        sh("grep -q 'pass --summary PATH to write it (e.g. --summary k.json)' log%s", ""), 0);
    ck_assert(!exists(at("k.h5")));
    ck_assert_int_eq(sh(CC_EXE " resume %s --summary k.json -q", "k.h5.ckpt"), 0);
    ck_assert_msg(same_h5(at("ref.h5"), at("k.h5")), "killed and resumed: %s", difference);
    assert_same_summary(at("ref.json"), at("k.json"));
    ck_assert_msg(!exists(at("k.h5.ckpt")), "the checkpoint outlived the finished run");
    ck_assert_int_eq(sh("! ls | grep -q '\\.tmp\\.'%s", ""), 0); /* the dead run's file too */

    /* SIGINT: an incomplete file now, the checkpoint of that step, resume */
    pid = start("i.h5", "i.json", "3000");
    wait_for(at("i.h5.ckpt"), pid);
    sleep_ms(300);
    kill(pid, SIGINT);
    ck_assert_int_eq(finish(pid), 130);
    ck_assert_int_eq(h5_int_attr(at("i.h5"), "complete"), 0);
    ck_assert_int_eq(h5_int_attr(at("i.h5"), "interrupted"), 1);
    ck_assert(exists(at("i.h5.ckpt")));
    copy_prefix(at("i.h5.ckpt"), at("whole.ckpt"), 0); /* for the damage tests */
    ck_assert_int_eq(sh(CC_EXE " resume %s --summary i.json -q", "i.h5.ckpt"), 0);
    ck_assert_int_eq(h5_int_attr(at("i.h5"), "complete"), 1);
    ck_assert_msg(same_h5(at("ref.h5"), at("i.h5")), "interrupted and resumed: %s", difference);
    assert_same_summary(at("ref.json"), at("i.json"));

    /* damaged checkpoints are refused, naming the file */
    copy_prefix(at("whole.ckpt"), at("short.ckpt"), 100);
    ck_assert_int_eq(sh(CC_EXE " resume %s", "short.ckpt"), 2);
    ck_assert_int_eq(sh("grep -q \"checkpoint 'short.ckpt' is damaged or truncated\" log%s", ""),
                     0);
    ck_assert_int_eq(
        sh("printf 'not a checkpoint at all' >junk.ckpt; " CC_EXE " resume %s", "junk.ckpt"), 2);
    ck_assert_int_eq(sh("grep -q \"'junk.ckpt' is not a cellclutch checkpoint\" log%s", ""), 0);
    ck_assert_int_eq(sh(CC_EXE " resume %s", "no-such.ckpt"), 2);
    ck_assert_int_eq(sh("grep -q \"cannot open checkpoint 'no-such.ckpt'\" log%s", ""), 0);
    /* a flipped byte in the middle */
    ck_assert_int_eq(
        sh("cp whole.ckpt flip.ckpt && printf 'X' | dd of=flip.ckpt bs=1 seek=%s conv=notrunc "
           "2>/dev/null",
           "200"),
        0);
    ck_assert_int_eq(sh(CC_EXE " resume %s", "flip.ckpt"), 2);
    ck_assert_int_eq(sh("grep -q \"checkpoint 'flip.ckpt' is damaged or truncated (its SHA-256\" "
                        "log%s",
                        ""),
                     0);
    remove_dir();
}
END_TEST

/* Interrupted and resumed on an elastic substrate: the same file as one
 * uninterrupted run (its anchors and grid too), though the new adhesions
 * of the resumed steps are anchored on a field rebuilt from the
 * checkpoint. */
START_TEST(test_elastic_interrupt_resume)
{
    make_dir("cc_checkpoint_elastic");
    const char *ref = CC_EXE
        " run " CC_SOURCE_DIR "/models/cluster50_random.yaml --set cells.count=20 --set "
        "run.steps=8000 --set output.every=40 --set mechanisms.substrate.plugin=elastic_layer "
        "--set mechanisms.substrate.E_h=20 --set "
        "mechanisms.substrate.kappa=0.05 --samples 2 -q";
    ck_assert_int_eq(sh("%s -o ref.h5 --summary ref.json", ref), 0);
    /* the comparison below covers the layer's anchors and grid too */
    ck_assert_int_eq(sh("h5ls ref.h5/samples/000001/grid/u%s", ""), 0);
    ck_assert_int_eq(sh("h5ls ref.h5/samples/000001/anchors/force%s", ""), 0);
    pid_t pid = start_run(1, "e.h5", "e.json", "700");
    wait_for(at("e.h5.ckpt"), pid);
    kill(pid, SIGINT);
    ck_assert_int_eq(finish(pid), 130);
    ck_assert_msg(exists(at("e.h5.ckpt")), "the run finished before it was interrupted");
    ck_assert_int_eq(sh(CC_EXE " resume %s --summary e.json -q", "e.h5.ckpt"), 0);
    ck_assert_msg(same_h5(at("ref.h5"), at("e.h5")), "interrupted and resumed: %s", difference);
    assert_same_summary(at("ref.json"), at("e.json"));
    remove_dir();
}
END_TEST

START_TEST(test_refused_options)
{
    make_dir("cc_checkpoint");
    const char *model = CC_EXE " run " CC_SOURCE_DIR "/models/single_cell.yaml";
    ck_assert_int_eq(sh("%s --samples 2 --threads 2 --checkpoint-every 10 -o a.h5", model), 2);
    ck_assert_int_eq(sh("grep -q 'checkpoint-every runs one sample at a time' log%s", ""), 0);
    ck_assert_int_eq(sh("%s --checkpoint c.ckpt -o a.h5", model), 2);
    ck_assert_int_eq(sh("grep -q 'checkpoint c.ckpt needs --checkpoint-every N' log%s", ""), 0);
    ck_assert_int_eq(sh("%s --checkpoint-every 10 --checkpoint no-such-folder/c.ckpt", model), 2);
    ck_assert_int_eq(
        sh("grep -q \"cannot write the checkpoint 'no-such-folder/c.ckpt'\" log%s", ""), 0);
    ck_assert_int_eq(sh(CC_EXE " sweep " CC_SOURCE_DIR "/models/durotaxis_small.yaml "
                               "--checkpoint-every 10%s",
                        ""),
                     2);
    ck_assert_int_eq(sh("grep -q 'sweep does not support checkpoints' log%s", ""), 0);
    ck_assert(!exists(at("a.h5")));
    /* one sample at a time is fine, and the finished run leaves no checkpoint */
    ck_assert_int_eq(sh("%s --set run.steps=500 --checkpoint-every 100 -o a.h5 -q", model), 0);
    ck_assert(exists(at("a.h5")));
    ck_assert(!exists(at("a.h5.ckpt")));
    remove_dir();
}
END_TEST

static Suite *checkpoint_suite(void)
{
    Suite *s = suite_create("checkpoint");
    TCase *tc = tcase_create("resume");
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, test_kill_interrupt_resume);
    tcase_add_test(tc, test_elastic_interrupt_resume);
    tcase_add_test(tc, test_refused_options);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(checkpoint_suite)
