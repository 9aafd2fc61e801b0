/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Diagnostics for bad input: "FILE:LINE:COL: error: MESSAGE" lines collected
 * in one growable buffer, counted by severity (core/model/diag.h). */
#include "diag.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Make room for `extra` more bytes plus the terminating NUL; 0 on success. */
static int diag_reserve(cc_diag *d, size_t extra)
{
    if (d->len + extra + 1 <= d->cap) return 0;
    size_t cap = d->cap ? d->cap : 256;
    while (cap < d->len + extra + 1)
        cap *= 2;
    char *text = realloc(d->text, cap);
    if (!text) return -1;
    d->text = text;
    d->cap = cap;
    return 0;
}

static void diag_append(cc_diag *d, const char *severity, const char *file, long line, long col,
                        const char *fmt, va_list ap)
{
    char where[64];
    if (line > 0 && col > 0)
        snprintf(where, sizeof where, ":%ld:%ld", line, col);
    else if (line > 0)
        snprintf(where, sizeof where, ":%ld", line);
    else
        where[0] = '\0';

    va_list copy;
    va_copy(copy, ap);
    int body = vsnprintf(NULL, 0, fmt, copy);
    va_end(copy);
    if (body < 0) body = 0;
    const char *name = file ? file : "cellclutch";
    size_t need = strlen(name) + strlen(where) + strlen(severity) + 4 + (size_t)body + 1;
    if (diag_reserve(d, need) != 0) return;
    char *p = d->text + d->len;
    int head = snprintf(p, need + 1, "%s%s: %s: ", name, where, severity);
    vsnprintf(p + head, need + 1 - (size_t)head, fmt, ap);
    d->len += strlen(p);
    d->text[d->len++] = '\n';
    d->text[d->len] = '\0';
}

void cc_diag_error(cc_diag *d, const char *file, long line, long col, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    diag_append(d, "error", file, line, col, fmt, ap);
    va_end(ap);
    d->errors++;
}

void cc_diag_warning(cc_diag *d, const char *file, long line, long col, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    diag_append(d, "warning", file, line, col, fmt, ap);
    va_end(ap);
    d->warnings++;
}

const char *cc_diag_text(const cc_diag *d)
{
    return d && d->text ? d->text : "";
}

void cc_diag_free(cc_diag *d)
{
    free(d->text);
    memset(d, 0, sizeof *d);
}
