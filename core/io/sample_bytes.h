/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The one serializer of a sample: its summary and its record (the frames
 * and events of a sample buffer) as bytes, and back. The checkpoint file
 * (checkpoint_file.c) holds its finished samples and the current one's
 * record in this form, and the MPI ranks of an ensemble (run/ensemble.c)
 * send their samples to rank 0 in it. The columns come from record.h's
 * lists, in their order.
 *
 * Bytes go out through a sink (a file with its digest, a count, memory)
 * and come back through a reader that treats them as hostile: the first
 * problem found, naming the field (and its sample) being read, ends it,
 * and every count is checked against the bytes left before anything is
 * allocated. The reader's primitives serve the rest of the checkpoint
 * file too. Native byte order: for the same build on the same kind of
 * machine. */
#ifndef CC_SAMPLE_BYTES_H
#define CC_SAMPLE_BYTES_H

#include <stddef.h>
#include <stdint.h>

#include "record.h"
#include "sample_buffer.h"

/* Where bytes go: put(context, p, n) takes n bytes from p. */
typedef struct cc_byte_sink {
    void (*put)(void *context, const void *p, size_t n);
    void *context;
} cc_byte_sink;

void cc_sample_bytes_put_summary(const cc_byte_sink *k, const cc_sample_summary *s);
void cc_sample_bytes_put_buffer(const cc_byte_sink *k, const cc_sample_buffer *b);

/* Bytes of a summary, and the least a sample (summary and counts) takes. */
#define CC_SAMPLE_SUMMARY_BYTES (12 * 8)
#define CC_SAMPLE_BYTES_LEAST   (CC_SAMPLE_SUMMARY_BYTES + (2 + CC_GROUP_COUNT) * 8)

/* Reading n bytes from p, from `at` on. */
typedef struct cc_byte_reader {
    const unsigned char *p;
    size_t n, at;
    const char *field; /* the field being read */
    long sample;       /* its sample; -1 for fields of no sample */
    char why[512];     /* what was wrong, once bad */
    int bad;
} cc_byte_reader;

/* Mark r bad (the first time only) with why: "[sample S, ]field 'F': ...". */
void cc_bytes_refuse(cc_byte_reader *r, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
size_t cc_bytes_left(const cc_byte_reader *r);
/* n bytes into out (zeros once bad). */
void cc_bytes_get(cc_byte_reader *r, void *out, size_t n);
int64_t cc_bytes_i64(cc_byte_reader *r);
uint64_t cc_bytes_u64(cc_byte_reader *r);
double cc_bytes_f64(cc_byte_reader *r);
/* An unsigned size in [lo, hi]; lo when bad. */
uint64_t cc_bytes_size(cc_byte_reader *r, const char *field, uint64_t lo, uint64_t hi);
/* n elements of `size` bytes into a new array (NULL for none): refused
 * before anything is allocated when the bytes do not hold them. */
void *cc_bytes_array(cc_byte_reader *r, const char *field, size_t n, size_t size);

/* A summary; a buffer (empty when r went bad: its counts would not match
 * its arrays). An event of no known kind reads as kind -1, for
 * cc_sbuf_check to refuse. */
void cc_sample_bytes_get_summary(cc_byte_reader *r, cc_sample_summary *s);
void cc_sample_bytes_get_buffer(cc_byte_reader *r, cc_sample_buffer *b);

#endif
