/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The last words of a process that dies inside a plugin call
 * (core/engine/plugin_guard.h): a fatal signal names the plugin, the operation,
 * the step as it is when the signal arrives and the sample, and still ends
 * the process with that signal; exit() inside a call is reported and turned
 * into status 1; outside a call the guard says nothing and changes
 * nothing. Each case runs in a child process whose standard error is read
 * back. */
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "plugin_guard.h"
#include "test_util.h"

/* AddressSanitizer's handlers take the signal after the guard's message
 * and exit with their own status. */
#if defined(__SANITIZE_ADDRESS__)
#define UNDER_ASAN 1
#else
#define UNDER_ASAN 0
#endif

typedef struct outcome {
    int status;
    char err[4096];
} outcome;

/* Run body() in a child with stderr into a pipe; its status and stderr. */
static outcome in_child(void (*body)(void))
{
    int fds[2];
    ck_assert_int_eq(pipe(fds), 0);
    fflush(NULL);
    pid_t pid = fork();
    ck_assert_int_ge(pid, 0);
    if (pid == 0) {
        dup2(fds[1], STDERR_FILENO);
        close(fds[0]);
        body();
        _exit(99); /* body must not return */
    }
    close(fds[1]);
    outcome o = {0};
    size_t len = 0;
    ssize_t n;
    while (len + 1 < sizeof o.err && (n = read(fds[0], o.err + len, sizeof o.err - 1 - len)) > 0)
        len += (size_t)n;
    o.err[len] = '\0';
    close(fds[0]);
    ck_assert_int_eq(waitpid(pid, &o.status, 0), pid);
    return o;
}

static void expect_signal(const outcome *o, int sig)
{
    if (UNDER_ASAN) return;
    ck_assert_msg(WIFSIGNALED(o->status) && WTERMSIG(o->status) == sig,
                  "status 0x%x, expected death by signal %d; stderr: %s", o->status, sig, o->err);
}

static void expect_said(const outcome *o, const char *text)
{
    ck_assert_msg(strstr(o->err, text), "stderr lacks \"%s\":\n%s", text, o->err);
}

static long step;
static const cc_plugin_phase speed_phase = {
    .who = "the speed_load plugin 'p' (/x/p.so)", .op = "speed", .step = &step, .sample = 7};
static const cc_plugin_phase create_phase = {
    .who = "the division plugin 'q' (/y/q.so)", .op = "create", .sample = 3};

static void crash_in_host(void)
{
    cc_plugin_guard_prepare();
    raise(SIGSEGV);
}

/* Undefined behaviour on purpose: the sanitizers would report it (and exit). */
__attribute__((no_sanitize("undefined"))) static void crash_in_plugin(void)
{
    cc_plugin_guard_prepare();
    cc_plugin_guard_set_search_path("/a, /b");
    step = 41;
    cc_plugin_enter(&speed_phase);
    step = 42; /* the step is read when the signal arrives */
    volatile int *volatile nowhere = NULL;
    *nowhere = 1;
}

static void exit_in_plugin(void)
{
    cc_plugin_guard_prepare();
    cc_plugin_enter(&create_phase);
    exit(0);
}

static void exit_after_plugin(void)
{
    cc_plugin_guard_prepare();
    cc_plugin_enter(&create_phase);
    cc_plugin_leave();
    exit(5);
}

static void abort_in_plugin(void)
{
    cc_plugin_guard_prepare();
    cc_plugin_enter(&create_phase);
    abort();
}

START_TEST(test_host_crash_says_nothing)
{
    outcome o = in_child(crash_in_host);
    expect_signal(&o, SIGSEGV);
    ck_assert_msg(!strstr(o.err, "cellclutch:"), "spoke outside a plugin call: %s", o.err);
}
END_TEST

START_TEST(test_plugin_crash_is_named)
{
    outcome o = in_child(crash_in_plugin);
    expect_signal(&o, SIGSEGV);
    expect_said(&o, "cellclutch: the speed_load plugin 'p' (/x/p.so) crashed with SIGSEGV "
                    "(invalid memory access or stack overflow) during speed at step 42 of sample "
                    "7; the run was abandoned\n");
    expect_said(&o, "cellclutch: plugin search path: /a, /b\n");
}
END_TEST

START_TEST(test_plugin_abort_is_named)
{
    outcome o = in_child(abort_in_plugin);
    expect_signal(&o, SIGABRT);
    expect_said(&o, "the division plugin 'q' (/y/q.so) crashed with SIGABRT (abort) during create "
                    "of sample 3; the run was abandoned");
}
END_TEST

START_TEST(test_plugin_exit_is_a_failure)
{
    outcome o = in_child(exit_in_plugin);
    ck_assert_msg(WIFEXITED(o.status) && WEXITSTATUS(o.status) == 1, "status 0x%x: %s", o.status,
                  o.err);
    expect_said(&o, "cellclutch: the division plugin 'q' (/y/q.so) called exit(0) during create "
                    "of sample 3; the run was abandoned\n");
}
END_TEST

START_TEST(test_exit_outside_plugin_is_untouched)
{
    outcome o = in_child(exit_after_plugin);
    ck_assert_msg(WIFEXITED(o.status) && WEXITSTATUS(o.status) == 5, "status 0x%x: %s", o.status,
                  o.err);
    ck_assert_msg(!strstr(o.err, "cellclutch:"), "spoke outside a plugin call: %s", o.err);
}
END_TEST

/* ---- threads: each has its own phase and its own signal stack ------------------ */

static const cc_plugin_phase idle_phase = {
    .who = "the cil plugin 'idle' (/z/idle.so)", .op = "relocation_rate", .sample = 1};
static const cc_plugin_phase deep_phase = {
    .who = "the substrate plugin 'deep' (/z/deep.so)", .op = "evaluate", .sample = 2};

static void *sit_in_plugin(void *arg)
{
    (void)arg;
    cc_plugin_guard_prepare();
    cc_plugin_enter(&idle_phase);
    for (;;)
        pause();
    return NULL;
}

static volatile long depth_limit = 1L << 40;

static __attribute__((noinline)) long dive(volatile char *above, long depth)
{
    volatile char frame[4096];
    frame[0] = (char)depth;
    frame[1] = above ? above[0] : 0;
    if (depth >= depth_limit) return frame[1];
    return dive(frame, depth + 1) + frame[0];
}

static void *overflow_in_plugin(void *arg)
{
    (void)arg;
    cc_plugin_guard_prepare();
    cc_plugin_enter(&deep_phase);
    return (void *)(size_t)dive(NULL, 0);
}

static void overflow_beside_an_idle_plugin(void)
{
    pthread_t idle, deep;
    pthread_create(&idle, NULL, sit_in_plugin, NULL);
    sleep(0); /* let it enter its phase (either order gives the same message) */
    pthread_create(&deep, NULL, overflow_in_plugin, NULL);
    pthread_join(deep, NULL);
}

START_TEST(test_thread_overflow_names_its_own_plugin)
{
    outcome o = in_child(overflow_beside_an_idle_plugin);
    expect_signal(&o, SIGSEGV);
    expect_said(&o, "cellclutch: the substrate plugin 'deep' (/z/deep.so) crashed with SIGSEGV "
                    "(invalid memory access or stack overflow) during evaluate of sample 2; the "
                    "run was abandoned\n");
    ck_assert_msg(!strstr(o.err, "idle"), "named another thread's plugin: %s", o.err);
}
END_TEST

static Suite *guard_suite(void)
{
    Suite *s = suite_create("plugin_guard");
    TCase *tc = tcase_create("guard");
    tcase_add_test(tc, test_host_crash_says_nothing);
    tcase_add_test(tc, test_plugin_crash_is_named);
    tcase_add_test(tc, test_plugin_abort_is_named);
    tcase_add_test(tc, test_plugin_exit_is_a_failure);
    tcase_add_test(tc, test_exit_outside_plugin_is_untouched);
    tcase_add_test(tc, test_thread_overflow_names_its_own_plugin);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(guard_suite)
