/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Error records: how a plugin (or any part of the host) reports what went
 * wrong. A function that can fail returns a status (0 = success) and writes a
 * human-readable message into a caller-owned cc_error; the host prefixes it
 * with the plugin's kind, name and path before showing it. */
#ifndef CELLCLUTCH_ERROR_H
#define CELLCLUTCH_ERROR_H

#include <stdarg.h>
#include <stdio.h>

#define CC_ERROR_MESSAGE_MAX 1024

typedef struct cc_error {
    char message[CC_ERROR_MESSAGE_MAX];
} cc_error;

/* Write a printf-style message into err (truncated to fit); returns -1 so that
 * `return cc_error_set(err, ...);` reads as a failure. err may be NULL. */
static inline int cc_error_set(cc_error *err, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static inline int cc_error_set(cc_error *err, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->message, sizeof err->message, fmt, ap);
        va_end(ap);
    }
    return -1;
}

#endif
