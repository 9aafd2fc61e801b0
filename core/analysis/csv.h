/* SPDX-License-Identifier: GPL-3.0-or-later */
/* RFC 4180 CSV records, for the chart files of `cellclutch plot CHART.csv`
 * (plot_charts.c): fields separated by commas, records ended by CRLF or LF;
 * a field in double quotes may hold commas, line breaks and doubled quotes
 * ("" for one "). Lines starting with '#' are comments, read whole. Every
 * limit is the caller's buffer: nothing grows with the file. */
#ifndef CC_CSV_H
#define CC_CSV_H

#include <stddef.h>
#include <stdio.h>

#include "cellclutch/error.h"

/* One record of f into buf as written (quotes kept, its final line break
 * and a CR before it dropped): one line, or several when a quoted field
 * holds line breaks. `lineno` is its first line (for messages); *lines
 * counts the line breaks read, so the next record starts at lineno +
 * *lines. 1, 0 at the end of the file, CC_PLOT_BAD_DATA for a record of
 * `size` bytes or more, a NUL byte or a quote still open at the end of the
 * file, -1 for a read error. */
int cc_csv_read_record(FILE *f, char *buf, size_t size, const char *name, long lineno, long *lines,
                       cc_error *err);

/* Split record s into at most max fields, unquoted into out (as large as
 * s) with field[i] pointing at each: spaces (and a CR) around a field and
 * its quotes are dropped, a quote inside an unquoted field is kept. The
 * count, or CC_PLOT_BAD_DATA for text after a closing quote or more than
 * max fields. */
int cc_csv_split(const char *s, char *out, char **field, int max, const char *name, long lineno,
                 cc_error *err);

#endif
