/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Last words for a plugin that ends the process from inside a call.
 *
 * A plugin runs in the host's process: when it crashes (SIGSEGV, SIGBUS,
 * SIGFPE, SIGILL, SIGABRT, a stack overflow among them) or calls exit(),
 * nothing of the host's own error handling runs. The guard says which
 * plugin it was. Around each call into plugin code the caller stores a
 * pointer to a phase prepared beforehand (the plugin's kind, name and path,
 * the operation, the step when in the step loop, the sample) in a
 * thread-local slot (samples run on OpenMP threads); the slot is cleared on
 * return. The hot path pays one store before and one after a stage's call,
 * never a system call or a lock.
 *
 * - A fatal signal while a phase is set writes, with write(2) only from an
 *   async-signal-safe handler running on an alternate signal stack,
 *     cellclutch: the KIND plugin 'NAME' (PATH) crashed with SIGSEGV during
 *     OP at step S of sample N; the run was abandoned
 *   and the search path, then hands the signal to the action that was in
 *   place before (the default action normally, a sanitizer's handler under
 *   one), so the exit status is still the signal's (128 + its number in a
 *   shell). Outside a plugin call the handler writes nothing.
 * - exit() while a phase is set (an exit handler registered with on_exit)
 *   writes "... called exit(CODE) during OP ...; the run was abandoned" and
 *   ends the process with _exit(1): a plugin's exit(0) is not taken for a
 *   success. Exit handlers run last registered first: the guard's is
 *   registered again when the first sample is prepared, after the output
 *   file opened HDF5 (which registers its own), so it runs before them and
 *   the others do not run at all. Outputs are never published (their
 *   temporary files, NAME.XXXXXX.tmp beside each target, are left).
 *
 * Out of reach: _exit() and _Exit() (no handler runs; the status is the
 * plugin's), SIGKILL, a plugin that replaces the signal handlers, blocks
 * the signals or corrupts the host's memory without faulting, and
 * infinite loops. */
#ifndef CC_PLUGIN_GUARD_H
#define CC_PLUGIN_GUARD_H

#include <stddef.h>

/* What the handlers say about the call in progress. Every string is
 * formatted before the call and must outlive it. */
typedef struct cc_plugin_phase {
    const char *who;  /* "the speed_load plugin 'hill' (/path/hill.so)" */
    const char *op;   /* "create", "speed", "loading (dlopen: its constructors)" */
    const long *step; /* the step under way, read when the handler runs; NULL when none */
    long sample;      /* -1 outside a sample */
} cc_plugin_phase;

/* The phase of the plugin call in progress on this thread; NULL when the
 * thread is in host code. The default TLS model: the core is also the shared
 * library libcellclutch, which a program may dlopen (Python does), where
 * initial-exec would need the static TLS block to have room left. Linked
 * into an executable, the linker still turns each access into a plain one. */
extern _Thread_local const cc_plugin_phase *cc_plugin_current;

/* Install the handlers (once per process) and an alternate signal stack for
 * the calling thread (once per thread, unless it has one already). Call on
 * each thread before it first runs plugin code; cheap after the first call. */
void cc_plugin_guard_prepare(void);

/* Register the exit handler once more (once per process) so that it runs
 * before the exit handlers registered since the first prepare. */
void cc_plugin_guard_exit_first(void);

/* The plugin search path the messages name (copied; truncated when long),
 * set by the registry; the host's other plugin messages name it too. */
void cc_plugin_guard_set_search_path(const char *search_path);
const char *cc_plugin_guard_search_path(void);

static inline void cc_plugin_enter(const cc_plugin_phase *phase)
{
    cc_plugin_current = phase;
}

static inline void cc_plugin_leave(void)
{
    cc_plugin_current = NULL;
}

#endif
