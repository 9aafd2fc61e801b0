/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Wall time for run reports and progress bars: seconds on the monotonic
 * clock (only differences mean anything). */
#ifndef CC_WALL_CLOCK_H
#define CC_WALL_CLOCK_H

#include <time.h>

static inline double cc_wall_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

#endif
