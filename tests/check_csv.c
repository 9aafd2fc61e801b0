/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of the RFC 4180 reader of chart files (core/analysis/csv.h):
 * quoted fields with commas, doubled quotes and line breaks, CRLF, a quote
 * inside an unquoted field, comment lines, line numbers after a record of
 * several lines, and the refusals (a quote not closed, text after a closing
 * quote, a NUL byte, a record too long); then whole chart files through
 * cc_plot_chart. */
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "csv.h"
#include "plot.h"
#include "test_util.h"

#define SIZE 256

typedef struct records {
    int n;
    char text[8][SIZE];
    long line[8], lines[8];
    int last_rc;
    cc_error err;
} records;

/* Every record of `data` (n bytes), until the end or an error. */
static void read_all_records(const char *data, size_t n, records *r)
{
    memset(r, 0, sizeof *r);
    FILE *f = fmemopen((void *)data, n, "r");
    ck_assert(f != NULL);
    long lineno = 1;
    for (;;) {
        long lines = 0;
        char buf[SIZE];
        int rc = cc_csv_read_record(f, buf, SIZE, "t.csv", lineno, &lines, &r->err);
        r->last_rc = rc;
        if (rc <= 0 || r->n == 8) break;
        snprintf(r->text[r->n], SIZE, "%s", buf);
        r->line[r->n] = lineno;
        r->lines[r->n] = lines;
        r->n++;
        lineno += lines;
    }
    fclose(f);
}

static int split(const char *s, char fields[][SIZE], cc_error *err)
{
    char out[SIZE];
    char *field[16];
    int n = cc_csv_split(s, out, field, 16, "t.csv", 7, err);
    for (int i = 0; i < n; i++)
        snprintf(fields[i], SIZE, "%s", field[i]);
    return n;
}

START_TEST(test_quoted_fields)
{
    char f[16][SIZE];
    cc_error err = {{0}};
    ck_assert_int_eq(split("\"a, \"\"q\"\"\",1, \"2\" ,3", f, &err), 4);
    ck_assert_str_eq(f[0], "a, \"q\"");
    ck_assert_str_eq(f[1], "1");
    ck_assert_str_eq(f[2], "2");
    ck_assert_str_eq(f[3], "3");
    ck_assert_int_eq(split("\"\"\"\",\"\"", f, &err), 2); /* a lone quote; an empty field */
    ck_assert_str_eq(f[0], "\"");
    ck_assert_str_eq(f[1], "");
    ck_assert_int_eq(split(",,", f, &err), 3);
    ck_assert_str_eq(f[2], "");
    ck_assert_int_eq(split("a,", f, &err), 2);
    ck_assert_int_eq(split("5\" disk , 1", f, &err), 2); /* a quote inside stays */
    ck_assert_str_eq(f[0], "5\" disk");
    ck_assert_int_eq(split("\"two\r\nlines\",x", f, &err), 2);
    ck_assert_str_eq(f[0], "two\r\nlines");
    ck_assert_int_eq(split("\"a\"b,1", f, &err), CC_PLOT_BAD_DATA);
    ck_assert_msg(strstr(err.message, "t.csv:7: text after the closing quote of field 1"), "%s",
                  err.message);
}
END_TEST

START_TEST(test_records)
{
    records r;
    /* CRLF and LF; a quoted line break keeps the record going; the next
     * record's line number counts it */
    static const char text[] = "series,x,y,yerr\r\n\"two\r\nlines, \"\"q\"\"\",1,2,3\r\nb,4,5,6\n"
                               "5\" disk,1,2,3\nlast,7,8,9";
    read_all_records(text, sizeof text - 1, &r);
    ck_assert_int_eq(r.last_rc, 0);
    ck_assert_int_eq(r.n, 5);
    ck_assert_str_eq(r.text[0], "series,x,y,yerr");
    ck_assert_str_eq(r.text[1], "\"two\r\nlines, \"\"q\"\"\",1,2,3");
    ck_assert_int_eq(r.line[1], 2);
    ck_assert_int_eq(r.lines[1], 2);
    ck_assert_str_eq(r.text[2], "b,4,5,6");
    ck_assert_int_eq(r.line[2], 4);
    ck_assert_str_eq(r.text[3], "5\" disk,1,2,3"); /* not a quoted field: ends at its line */
    ck_assert_int_eq(r.line[3], 5);
    ck_assert_str_eq(r.text[4], "last,7,8,9"); /* no line break at the end */
    ck_assert_int_eq(r.line[4], 6);
    /* a comment line ends at its line break, quotes or not */
    static const char comment[] = "# title: \"a quote\nseries,x,y,yerr\n";
    read_all_records(comment, sizeof comment - 1, &r);
    ck_assert_int_eq(r.n, 2);
    ck_assert_str_eq(r.text[0], "# title: \"a quote");
    ck_assert_str_eq(r.text[1], "series,x,y,yerr");
}
END_TEST

START_TEST(test_refusals)
{
    records r;
    static const char open_quote[] = "a,1,2,3\n\"never closed,1,2,3\nb,1,2,3\n";
    read_all_records(open_quote, sizeof open_quote - 1, &r);
    ck_assert_int_eq(r.last_rc, CC_PLOT_BAD_DATA);
    ck_assert_msg(strstr(r.err.message, "t.csv:2: a quoted field is not closed"), "%s",
                  r.err.message);
    static const char nul[] = "a,1\n\"x\ny\0\",2\n";
    read_all_records(nul, sizeof nul - 1, &r);
    ck_assert_int_eq(r.last_rc, CC_PLOT_BAD_DATA);
    ck_assert_msg(strstr(r.err.message, "t.csv:3: a NUL byte at column 2"), "%s", r.err.message);
    char big[2 * SIZE];
    memset(big, 'a', sizeof big);
    read_all_records(big, sizeof big, &r);
    ck_assert_int_eq(r.last_rc, CC_PLOT_BAD_DATA);
    ck_assert_msg(strstr(r.err.message, "t.csv:1: line longer than 255 bytes"), "%s",
                  r.err.message);
    big[0] = '"';
    big[10] = '\n';
    read_all_records(big, sizeof big, &r);
    ck_assert_int_eq(r.last_rc, CC_PLOT_BAD_DATA);
    ck_assert_msg(strstr(r.err.message, "t.csv:1: a quoted field from here runs over 255 bytes"),
                  "%s", r.err.message);
}
END_TEST

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    ck_assert(f != NULL);
    fputs(text, f);
    fclose(f);
}

START_TEST(test_chart_files)
{
    char csv[64], out[64];
    snprintf(csv, sizeof csv, "csvchart-%ld.csv", (long)getpid());
    snprintf(out, sizeof out, "csvchart-%ld.png", (long)getpid());
    cc_error err = {{0}};
    /* a series name with a comma, doubled quotes and a line break, CRLF */
    write_file(csv, "# title: RFC 4180\r\nseries,x,y,yerr\r\n\"k = 1,\r\n\"\"fast\"\"\",1,2,0.1\r\n"
                    "\"k = 1,\r\n\"\"fast\"\"\",2,3,nan\r\nplain,1,1,0\r\n");
    ck_assert_msg(cc_plot_chart(csv, "errorbar", out, &err) == 0, "%s", err.message);
    ck_assert_int_eq(access(out, F_OK), 0);
    unlink(out);
    /* the header may be quoted too */
    write_file(csv, "\"series\",\"x\",\"y\",\"yerr\"\na,1,2,3\n");
    ck_assert_msg(cc_plot_chart(csv, "scatter", out, &err) == 0, "%s", err.message);
    unlink(out);
    /* line numbers count the lines of a quoted field */
    write_file(csv, "series,x,y,yerr\n\"a\nb\",1,2,3\nc,x,2,3\n");
    ck_assert_int_eq(cc_plot_chart(csv, "scatter", out, &err), CC_PLOT_BAD_DATA);
    ck_assert_msg(strstr(err.message, ":4: 'x' is not a number (column x"), "%s", err.message);
    write_file(csv, "series,x,y,yerr\na,1,2,3\n\"b,1,2,3\n");
    ck_assert_int_eq(cc_plot_chart(csv, "scatter", out, &err), CC_PLOT_BAD_DATA);
    ck_assert_msg(strstr(err.message, ":3: a quoted field is not closed"), "%s", err.message);
    write_file(csv, "series,x,y,yerr\n\"a\"x,1,2,3\n");
    ck_assert_int_eq(cc_plot_chart(csv, "scatter", out, &err), CC_PLOT_BAD_DATA);
    ck_assert_msg(strstr(err.message, ":2: text after the closing quote of field 1"), "%s",
                  err.message);
    /* a quoted number is a number; a quoted field may not hide a fourth column */
    write_file(csv, "series,x,y,yerr\na,\"1\",\"2\",\"nan\"\n");
    ck_assert_msg(cc_plot_chart(csv, "histogram", out, &err) == 0, "%s", err.message);
    unlink(out);
    write_file(csv, "series,x,y,yerr\na,1,\"2,3\"\n");
    ck_assert_int_eq(cc_plot_chart(csv, "scatter", out, &err), CC_PLOT_BAD_DATA);
    ck_assert_msg(strstr(err.message, ":2: expected 'series,x,y,yerr'"), "%s", err.message);
    ck_assert_int_ne(access(out, F_OK), 0);
    unlink(out);
    unlink(csv);
    cc_plot_release_caches();
}
END_TEST

static Suite *csv_suite(void)
{
    Suite *s = suite_create("csv");
    TCase *tc = tcase_create("rfc4180");
    tcase_add_test(tc, test_quoted_fields);
    tcase_add_test(tc, test_records);
    tcase_add_test(tc, test_refusals);
    tcase_add_test(tc, test_chart_files);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(csv_suite)
