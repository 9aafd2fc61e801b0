/* SPDX-License-Identifier: GPL-3.0-or-later */
/* SIGINT and SIGTERM handlers that ask the run to stop (interrupt.h). */
#include "interrupt.h"

#include <string.h>

volatile sig_atomic_t cc_interrupt_signal;

static struct sigaction previous_int, previous_term;
static int installed;

static void on_signal(int sig)
{
    if (cc_interrupt_signal) {
        /* asked twice: stop now */
        signal(sig, SIG_DFL);
        raise(sig);
        return;
    }
    cc_interrupt_signal = sig;
}

void cc_interrupt_install(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART; /* file writes in progress are not cut short */
    cc_interrupt_signal = 0;
    sigaction(SIGINT, &sa, &previous_int);
    sigaction(SIGTERM, &sa, &previous_term);
    installed = 1;
}

void cc_interrupt_restore(void)
{
    if (!installed) return;
    sigaction(SIGINT, &previous_int, NULL);
    sigaction(SIGTERM, &previous_term, NULL);
    installed = 0;
}
