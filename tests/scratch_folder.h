/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One scratch folder for the tests of a file that run cellclutch in a shell
 * (`dir`), with names in it, made and removed around each test. */
#ifndef CC_SCRATCH_FOLDER_H
#define CC_SCRATCH_FOLDER_H

#include <check.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <time.h>

static char dir[256];

/* Make dir as a new folder /tmp/PREFIX_XXXXXX. */
static inline void make_dir(const char *prefix)
{
    snprintf(dir, sizeof dir, "/tmp/%s_XXXXXX", prefix);
    ck_assert_ptr_nonnull(mkdtemp(dir));
}

/* Remove dir and everything in it. */
static inline void remove_dir(void)
{
    char cmd[512];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    ck_assert_int_eq(system(cmd), 0);
}

/* dir/name; the last four results stay valid. */
static inline char *at(const char *name)
{
    static char buf[4][512];
    static int k;
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", dir, name);
    return buf[k];
}

static inline int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

static inline void sleep_ms(long ms)
{
    struct timespec ts = {ms / 1000, (ms % 1000) * 1000000L};
    nanosleep(&ts, NULL);
}

#endif
