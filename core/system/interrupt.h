/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Stopping a run cleanly on SIGINT or SIGTERM. The handler only records the
 * signal; the step loops (serial and parallel) look at it at every step
 * boundary, stop there, and the run writes what it computed as an output
 * marked incomplete. A second signal while stopping ends the process at
 * once, with the signal's default action. */
#ifndef CC_INTERRUPT_H
#define CC_INTERRUPT_H

#include <signal.h>

/* 0, or the signal (SIGINT, SIGTERM) that asked the run to stop. */
extern volatile sig_atomic_t cc_interrupt_signal;

/* Install the handlers for SIGINT and SIGTERM (and clear the flag);
 * cc_interrupt_restore puts the previous handlers back. */
void cc_interrupt_install(void);
void cc_interrupt_restore(void);

/* The exit status of a run stopped by `signal`: 128 + signal (130 for
 * SIGINT, 143 for SIGTERM), as a shell reports it. */
static inline int cc_interrupt_exit_code(int signal)
{
    return 128 + signal;
}

#endif
