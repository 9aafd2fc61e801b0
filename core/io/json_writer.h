/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A small streaming JSON writer: objects, arrays, escaped strings (always
 * valid UTF-8: an ill-formed byte becomes U+FFFD), integers
 * and doubles written in the shortest form that reads back to the same
 * value (NaN and infinities, which JSON lacks, become null). Output is
 * indented two spaces per level. Errors of the stream are remembered and
 * reported by cc_json_failed. */
#ifndef CC_JSON_WRITER_H
#define CC_JSON_WRITER_H

#include <stdio.h>

#define CC_JSON_MAX_DEPTH 32

typedef struct cc_json {
    FILE *out;
    int depth;
    int count[CC_JSON_MAX_DEPTH]; /* items written so far at each level */
    int after_key;                /* a key was written; its value comes next */
    int failed;
} cc_json;

void cc_json_init(cc_json *j, FILE *out);
void cc_json_begin_object(cc_json *j);
void cc_json_end_object(cc_json *j);
void cc_json_begin_array(cc_json *j);
void cc_json_end_array(cc_json *j);
/* Inside an object: the key of the next value. */
void cc_json_key(cc_json *j, const char *key);
void cc_json_string(cc_json *j, const char *s); /* NULL writes null */
void cc_json_long(cc_json *j, long long v);
void cc_json_ulong(cc_json *j, unsigned long long v);
void cc_json_double(cc_json *j, double v); /* non-finite writes null */
void cc_json_null(cc_json *j);
void cc_json_bool(cc_json *j, int v);
/* Non-zero when a write failed or the nesting was misused. */
int cc_json_failed(const cc_json *j);

/* Write v into buf (at least 32 bytes) in the shortest %.Ng form, N <= 17,
 * that strtod reads back exactly; "null" when v is not finite. */
void cc_json_format_double(char *buf, size_t size, double v);

#endif
