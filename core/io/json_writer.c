/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The streaming JSON writer (json_writer.h). */
#include "json_writer.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void cc_json_init(cc_json *j, FILE *out)
{
    memset(j, 0, sizeof *j);
    j->out = out;
}

static void put(cc_json *j, const char *s)
{
    if (fputs(s, j->out) == EOF) j->failed = 1;
}

static void newline_indent(cc_json *j)
{
    put(j, "\n");
    for (int i = 0; i < j->depth; i++)
        put(j, "  ");
}

/* Separator and indentation before a value (or a key) at the current level. */
static void before_item(cc_json *j)
{
    if (j->after_key) {
        j->after_key = 0;
        return;
    }
    if (j->depth > 0) {
        if (j->count[j->depth - 1] > 0) put(j, ",");
        j->count[j->depth - 1]++;
        newline_indent(j);
    }
}

static void begin(cc_json *j, const char *open)
{
    before_item(j);
    put(j, open);
    if (j->depth >= CC_JSON_MAX_DEPTH) {
        j->failed = 1;
        return;
    }
    j->count[j->depth++] = 0;
}

static void end(cc_json *j, const char *close)
{
    if (j->depth <= 0 || j->after_key) {
        j->failed = 1;
        return;
    }
    int had_items = j->count[j->depth - 1] > 0;
    j->depth--;
    if (had_items) newline_indent(j);
    put(j, close);
    if (j->depth == 0) put(j, "\n");
}

void cc_json_begin_object(cc_json *j)
{
    begin(j, "{");
}
void cc_json_end_object(cc_json *j)
{
    end(j, "}");
}
void cc_json_begin_array(cc_json *j)
{
    begin(j, "[");
}
void cc_json_end_array(cc_json *j)
{
    end(j, "]");
}

/* Bytes of the well-formed UTF-8 sequence at p (1 to 4), or 0 when it is
 * not one (a stray continuation byte, an overlong form, a surrogate, a
 * code point above U+10FFFF or a sequence cut short). */
static size_t utf8_length(const unsigned char *p)
{
    unsigned char c = p[0];
    size_t n;
    unsigned char lo = 0x80, hi = 0xbf; /* the range of the second byte */
    if (c >= 0xc2 && c <= 0xdf)
        n = 2;
    else if (c >= 0xe0 && c <= 0xef) {
        n = 3;
        if (c == 0xe0) lo = 0xa0;
        if (c == 0xed) hi = 0x9f;
    } else if (c >= 0xf0 && c <= 0xf4) {
        n = 4;
        if (c == 0xf0) lo = 0x90;
        if (c == 0xf4) hi = 0x8f;
    } else
        return 0;
    if (p[1] < lo || p[1] > hi) return 0;
    for (size_t i = 2; i < n; i++)
        if (p[i] < 0x80 || p[i] > 0xbf) return 0;
    return n;
}

static void write_string(cc_json *j, const char *s)
{
    put(j, "\"");
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        char esc[8];
        switch (*p) {
        case '"':
            put(j, "\\\"");
            break;
        case '\\':
            put(j, "\\\\");
            break;
        case '\n':
            put(j, "\\n");
            break;
        case '\r':
            put(j, "\\r");
            break;
        case '\t':
            put(j, "\\t");
            break;
        case '\b':
            put(j, "\\b");
            break;
        case '\f':
            put(j, "\\f");
            break;
        default:
            if (*p < 0x20 || *p == 0x7f) {
                snprintf(esc, sizeof esc, "\\u%04x", *p);
                put(j, esc);
            } else if (*p < 0x80) {
                if (fputc(*p, j->out) == EOF) j->failed = 1;
            } else {
                /* Well-formed UTF-8 passes through; anything else becomes
                 * U+FFFD, one per byte, so the output is always valid JSON. */
                size_t n = utf8_length(p);
                if (n == 0) {
                    put(j, "\xef\xbf\xbd");
                } else {
                    if (fwrite(p, 1, n, j->out) != n) j->failed = 1;
                    p += n - 1;
                }
            }
        }
    }
    put(j, "\"");
}

void cc_json_key(cc_json *j, const char *key)
{
    before_item(j);
    write_string(j, key);
    put(j, ": ");
    j->after_key = 1;
}

void cc_json_string(cc_json *j, const char *s)
{
    before_item(j);
    if (s)
        write_string(j, s);
    else
        put(j, "null");
}

void cc_json_long(cc_json *j, long long v)
{
    char buf[32];
    snprintf(buf, sizeof buf, "%lld", v);
    before_item(j);
    put(j, buf);
}

void cc_json_ulong(cc_json *j, unsigned long long v)
{
    char buf[32];
    snprintf(buf, sizeof buf, "%llu", v);
    before_item(j);
    put(j, buf);
}

void cc_json_format_double(char *buf, size_t size, double v)
{
    if (!isfinite(v)) {
        snprintf(buf, size, "null");
        return;
    }
    for (int digits = 15; digits <= 17; digits++) {
        snprintf(buf, size, "%.*g", digits, v);
        if (digits == 17 || strtod(buf, NULL) == v) break;
    }
}

void cc_json_double(cc_json *j, double v)
{
    char buf[40];
    cc_json_format_double(buf, sizeof buf, v);
    before_item(j);
    put(j, buf);
}

void cc_json_null(cc_json *j)
{
    before_item(j);
    put(j, "null");
}

void cc_json_bool(cc_json *j, int v)
{
    before_item(j);
    put(j, v ? "true" : "false");
}

int cc_json_failed(const cc_json *j)
{
    return j->failed || ferror(j->out);
}
