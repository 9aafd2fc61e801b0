/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The fatal-signal and exit handlers that name the plugin a process died in
 * (plugin_guard.h). Everything the signal handler does is async-signal-safe:
 * it reads the thread's phase, copies strings formatted beforehand into a
 * buffer on its own stack, calls write(2), sigaction(2) and raise(3). */
#define _DEFAULT_SOURCE /* on_exit, MAP_ANONYMOUS, sigaltstack */
#include "plugin_guard.h"

#include <pthread.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

_Thread_local const cc_plugin_phase *cc_plugin_current;

static const int fatal_signals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
#define N_FATAL (sizeof fatal_signals / sizeof fatal_signals[0])
static struct sigaction previous[N_FATAL];

static char search_path[4096] = "(not set)";

/* The alternate signal stack of a thread: enough for the handler (and a
 * sanitizer's handler after it), below it a page that faults. */
#define ALT_STACK_BYTES (256 * 1024)

/* ---- the message, built without stdio or malloc ----------------------------- */

typedef struct message {
    char buf[1024];
    size_t len;
} message;

static void flush(message *m)
{
    size_t done = 0;
    while (done < m->len) {
        ssize_t w = write(STDERR_FILENO, m->buf + done, m->len - done);
        if (w <= 0) break;
        done += (size_t)w;
    }
    m->len = 0;
}

static void put(message *m, const char *s)
{
    for (; s && *s; s++) {
        if (m->len == sizeof m->buf) flush(m);
        m->buf[m->len++] = *s;
    }
}

static void put_long(message *m, long v)
{
    char digits[24];
    size_t n = 0;
    unsigned long u = v < 0 ? 0UL - (unsigned long)v : (unsigned long)v;
    do {
        digits[n++] = (char)('0' + u % 10);
        u /= 10;
    } while (u);
    if (v < 0) put(m, "-");
    char one[2] = {0, 0};
    while (n) {
        one[0] = digits[--n];
        put(m, one);
    }
}

/* "cellclutch: WHO WHAT during OP at step S of sample N; the run was
 * abandoned", then the search path. */
static void say(const cc_plugin_phase *p, const char *what, const long *code)
{
    message m;
    m.len = 0;
    put(&m, "cellclutch: ");
    put(&m, p->who);
    put(&m, " ");
    put(&m, what);
    if (code) {
        put_long(&m, *code);
        put(&m, ")");
    }
    put(&m, " during ");
    put(&m, p->op);
    if (p->step) {
        put(&m, " at step ");
        put_long(&m, *p->step);
    }
    if (p->sample >= 0) {
        put(&m, " of sample ");
        put_long(&m, p->sample);
        put(&m, "; the run was abandoned\n");
    } else {
        put(&m, "; cellclutch was stopped\n");
    }
    put(&m, "cellclutch: plugin search path: ");
    put(&m, search_path);
    put(&m, "\n");
    flush(&m);
}

static const char *crash_words(int sig)
{
    switch (sig) {
    case SIGSEGV:
        return "crashed with SIGSEGV (invalid memory access or stack overflow)";
    case SIGBUS:
        return "crashed with SIGBUS (bus error)";
    case SIGFPE:
        return "crashed with SIGFPE (arithmetic fault)";
    case SIGILL:
        return "crashed with SIGILL (illegal instruction)";
    case SIGABRT:
        return "crashed with SIGABRT (abort)";
    default:
        return "crashed with a fatal signal";
    }
}

/* ---- handlers ------------------------------------------------------------------ */

static void on_fatal_signal(int sig, siginfo_t *info, void *context)
{
    (void)context;
    const cc_plugin_phase *p = cc_plugin_current;
    if (p) {
        cc_plugin_current = NULL;
        say(p, crash_words(sig), NULL);
    }
    /* Hand the signal to the action in place before (the default one but
     * under a sanitizer), never to an ignored one: a fault would repeat. */
    for (size_t i = 0; i < N_FATAL; i++) {
        if (fatal_signals[i] != sig) continue;
        struct sigaction next = previous[i];
        if (!(next.sa_flags & SA_SIGINFO) && next.sa_handler == SIG_IGN) next.sa_handler = SIG_DFL;
        sigaction(sig, &next, NULL);
    }
    /* A fault the kernel raised (si_code > 0) happens again when the
     * instruction is retried on return and meets that action; a sent one
     * (raise, abort, kill) is sent again. */
    if (!info || info->si_code <= 0) raise(sig);
}

#if defined(__GLIBC__)
static void on_process_exit(int status, void *arg)
{
    (void)arg;
    const cc_plugin_phase *p = cc_plugin_current;
    if (!p) return;
    cc_plugin_current = NULL;
    long code = status;
    say(p, "called exit(", &code);
    _exit(1);
}
#else
static void on_process_exit(void)
{
    const cc_plugin_phase *p = cc_plugin_current;
    if (!p) return;
    cc_plugin_current = NULL;
    say(p, "called exit()", NULL);
    _exit(1);
}
#endif

static void register_exit_handler(void)
{
#if defined(__GLIBC__)
    on_exit(on_process_exit, NULL);
#else
    atexit(on_process_exit);
#endif
}

static void install(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_sigaction = on_fatal_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_SIGINFO | SA_ONSTACK;
    for (size_t i = 0; i < N_FATAL; i++)
        sigaction(fatal_signals[i], &sa, &previous[i]);
    register_exit_handler();
}

/* A stack overflow leaves no stack for the handler: each thread that runs
 * plugins gets an alternate one (mapped, so it is never reported as leaked
 * when the thread ends), unless it has one already (a sanitizer's). */
static void give_thread_alt_stack(void)
{
    stack_t old;
    if (sigaltstack(NULL, &old) != 0 || !(old.ss_flags & SS_DISABLE)) return;
    size_t page = (size_t)sysconf(_SC_PAGESIZE);
    char *base = mmap(NULL, ALT_STACK_BYTES + page, PROT_READ | PROT_WRITE,
                      MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (base == MAP_FAILED) return;
    mprotect(base, page, PROT_NONE); /* the stack grows down onto this page */
    stack_t ss = {.ss_sp = base + page, .ss_size = ALT_STACK_BYTES, .ss_flags = 0};
    if (sigaltstack(&ss, NULL) != 0) munmap(base, ALT_STACK_BYTES + page);
}

static pthread_once_t installed = PTHREAD_ONCE_INIT;
static _Thread_local int thread_prepared;

void cc_plugin_guard_prepare(void)
{
    if (thread_prepared) return;
    thread_prepared = 1;
    pthread_once(&installed, install);
    give_thread_alt_stack();
}

const char *cc_plugin_guard_search_path(void)
{
    return search_path;
}

static pthread_once_t registered_again = PTHREAD_ONCE_INIT;

void cc_plugin_guard_exit_first(void)
{
    cc_plugin_guard_prepare();
    pthread_once(&registered_again, register_exit_handler);
}

void cc_plugin_guard_set_search_path(const char *s)
{
    if (!s) s = "";
    size_t n = strlen(s);
    if (n >= sizeof search_path) n = sizeof search_path - 1;
    memcpy(search_path, s, n);
    search_path[n] = '\0';
}
