/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Warnings every division rule shares, raised from its create through the
 * host's warn service (a header of this folder's plugins, like
 * boundary/wall_pair.h: each plugin still builds into one shared object). */
#ifndef CC_DIVISION_WARNINGS_H
#define CC_DIVISION_WARNINGS_H

#include <stdio.h>

#include "cellclutch/cellclutch.h"

/* Pass a warning about `param` to the host, when it takes warnings. */
static inline void division_warn(const cc_host *host, const char *param, const char *text)
{
    if (CC_HOST_HAS(host, exact_probability) && host->warn) host->warn(host->context, param, text);
}

/* With the linear form, the division probability min(1, k_div dt) of a
 * step should stay small (models/MODEL.md §9.5): warn above 0.1. */
static inline void division_warn_rate(const cc_host *host, double k_div)
{
    if (!CC_HOST_HAS(host, exact_probability) || host->exact_probability) return;
    if (!(k_div * host->dt > 0.1 * (1 + 1e-9))) return;
    char text[256];
    snprintf(text, sizeof text,
             "division probability min(1, k_div dt) is not small: k_div dt = %.3g",
             k_div * host->dt);
    division_warn(host, "k_div", text);
}

#endif
