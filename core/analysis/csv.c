/* SPDX-License-Identifier: GPL-3.0-or-later */
/* RFC 4180 CSV records (csv.h). */
#include "csv.h"

#include <ctype.h>
#include <errno.h>
#include <string.h>

#include "plot.h"

/* Where a record's reading is: at the start of a field, in an unquoted
 * field, in a quoted one, just after a quote in a quoted one (the end of
 * the field, or the first of a doubled quote), in a '#' comment line. */
enum { AT_FIELD, UNQUOTED, QUOTED, QUOTE_IN_QUOTED, COMMENT };

int cc_csv_read_record(FILE *f, char *buf, size_t size, const char *name, long lineno, long *lines,
                       cc_error *err)
{
    size_t n = 0, column = 0;
    int c, any = 0, state = AT_FIELD, first = 1;
    *lines = 0;
    while ((c = getc(f)) != EOF) {
        any = 1;
        column++;
        if (c == 0)
            return cc_plot_bad(err, "%s:%ld: a NUL byte at column %zu (not a text file?)", name,
                               lineno + *lines, column);
        if (c == '\n') {
            (*lines)++;
            if (state != QUOTED) break;
            column = 0;
        }
        switch (state) {
        case AT_FIELD:
            if (c == '"')
                state = QUOTED;
            else if (first && c == '#')
                state = COMMENT;
            else if (c != ' ' && c != '\t' && c != ',')
                state = UNQUOTED;
            if (c != ' ' && c != '\t') first = 0;
            break;
        case UNQUOTED:
            if (c == ',') state = AT_FIELD;
            break;
        case QUOTED:
            if (c == '"') state = QUOTE_IN_QUOTED;
            break;
        case QUOTE_IN_QUOTED:
            state = c == '"' ? QUOTED : c == ',' ? AT_FIELD : UNQUOTED;
            break;
        default: /* COMMENT */
            break;
        }
        if (n + 1 >= size) {
            if (*lines == 0)
                return cc_plot_bad(err, "%s:%ld: line longer than %zu bytes", name, lineno,
                                   size - 1);
            return cc_plot_bad(err,
                               "%s:%ld: a quoted field from here runs over %zu bytes (a quote "
                               "not closed?)",
                               name, lineno, size - 1);
        }
        buf[n++] = (char)c;
    }
    if (n > 0 && buf[n - 1] == '\r') n--; /* CRLF */
    buf[n] = 0;
    if (ferror(f))
        return cc_error_set(err, "%s:%ld: read error: %s", name, lineno, strerror(errno));
    if (state == QUOTED)
        return cc_plot_bad(err, "%s:%ld: a quoted field is not closed by the end of the file", name,
                           lineno);
    return any;
}

int cc_csv_split(const char *s, char *out, char **field, int max, const char *name, long lineno,
                 cc_error *err)
{
    int n = 0;
    for (;;) {
        while (*s == ' ' || *s == '\t' || *s == '\r')
            s++;
        if (n == max) return cc_plot_bad(err, "%s:%ld: more than %d fields", name, lineno, max);
        field[n++] = out;
        if (*s == '"') {
            for (s++; *s; s++) {
                if (*s == '"' && s[1] != '"') break;
                if (*s == '"') s++; /* "" */
                *out++ = *s;
            }
            if (*s == '"') s++;
            while (*s == ' ' || *s == '\t' || *s == '\r')
                s++;
            if (*s && *s != ',')
                return cc_plot_bad(err, "%s:%ld: text after the closing quote of field %d", name,
                                   lineno, n);
            *out = 0;
        } else {
            char *first = out;
            while (*s && *s != ',')
                *out++ = *s++;
            while (out > first && isspace((unsigned char)out[-1]))
                out--;
            *out = 0;
        }
        out++;
        if (*s != ',') return n;
        s++;
    }
}
