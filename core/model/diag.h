/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Diagnostics for bad input: every message says where (FILE:LINE:COL, or the
 * option at fault) and what was expected. Messages accumulate in a buffer so
 * the CLI can print them and tests can read them. */
#ifndef CC_DIAG_H
#define CC_DIAG_H

#include <stddef.h>

typedef struct cc_diag {
    int errors;
    int warnings;
    char *text; /* "FILE:LINE:COL: error: message\n" lines, NUL-terminated; NULL when empty */
    size_t len, cap;
} cc_diag;

/* line and col count from 1; pass 0 for both when there is no position
 * (then the message reads "FILE: error: ..."). */
void cc_diag_error(cc_diag *d, const char *file, long line, long col, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
void cc_diag_warning(cc_diag *d, const char *file, long line, long col, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
const char *cc_diag_text(const cc_diag *d); /* "" when empty */
void cc_diag_free(cc_diag *d);

#endif
