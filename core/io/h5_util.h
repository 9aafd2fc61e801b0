/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Small HDF5 helpers for the output file: attributes of the scalar types
 * the layout uses, and buffered extendible 1-D datasets ("columns") that
 * collect rows in memory and write them in blocks. Every helper reports a
 * failure as -1 with a message naming the object and the operation, followed
 * by the innermost HDF5 error description. */
#ifndef CC_H5_UTIL_H
#define CC_H5_UTIL_H

#include <stddef.h>
#include <stdint.h>

#include <hdf5.h>

#include "cellclutch/error.h"

/* Bytes of a chunk of a compressed column: the rows it holds in memory
 * before it writes them as one chunk. Uncompressed columns use chunks of
 * CC_H5U_PLAIN_CHUNK_BYTES, so that short datasets pad little. */
#define CC_H5U_BLOCK_BYTES       32768
#define CC_H5U_PLAIN_CHUNK_BYTES 8192

/* The deflate levels a packer takes (0: no compression). */
#define CC_H5U_LEVEL_MAX 12

/* Silence HDF5's automatic error printing; failures are reported through
 * cc_error instead. */
void cc_h5u_quiet(void);

/* After a file's write failed, HDF5 (1.10) may crash when it closes that
 * file again at exit: cc_h5u_poison records that it happened, and main then
 * ends the process with _exit, skipping HDF5's exit handler (the file was
 * already removed). */
void cc_h5u_poison(void);
int cc_h5u_poisoned(void);

/* Set err to the formatted message plus ": HDF5: <innermost description>"
 * when HDF5 has one; returns -1. */
int cc_h5u_fail(cc_error *err, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Scalar attributes on loc (a file, group or dataset), replacing any of the
 * same name. Strings are variable-length UTF-8; NULL writes "". */
/* H5Gcreate2 without modification times (reproducible bytes); < 0 on failure. */
hid_t cc_h5u_group_create(hid_t loc, const char *name);

int cc_h5u_attr_string(hid_t loc, const char *name, const char *value, cc_error *err);
int cc_h5u_attr_double(hid_t loc, const char *name, double value, cc_error *err);
int cc_h5u_attr_int(hid_t loc, const char *name, int value, cc_error *err);
int cc_h5u_attr_int64(hid_t loc, const char *name, int64_t value, cc_error *err);
int cc_h5u_attr_uint64(hid_t loc, const char *name, uint64_t value, cc_error *err);
/* A 1-D attribute of n int64 values (n == 0: an empty, null dataspace). */
int cc_h5u_attr_int64_array(hid_t loc, const char *name, const int64_t *values, size_t n,
                            cc_error *err);

typedef enum { CC_H5U_I8, CC_H5U_I32, CC_H5U_I64, CC_H5U_F64 } cc_h5u_type;

/* How a file's columns encode their chunks, made once per file: level 0
 * stores them as they are; 1..CC_H5U_LEVEL_MAX shuffles each chunk's bytes
 * and deflates them (libdeflate, a zlib stream) into the chunk HDF5's
 * shuffle + deflate filters would read back, written with H5Dwrite_chunk.
 * The datasets declare those standard filters, so any HDF5 reader decodes
 * them. The buffers are the size of a chunk, shared by the columns. */
struct libdeflate_compressor;
struct cc_plane_coder;
typedef struct cc_h5u_packer {
    int level;
    double noise; /* byte planes deflate would save less of are stored as they are */
    struct libdeflate_compressor *deflate;
    unsigned char *shuffled, *packed; /* a chunk's shuffled bytes; its stream */
    size_t packed_size;
    double *c_log2_c;              /* c log2 c for the counts of a byte plane */
    struct cc_plane_coder *planes; /* by_planes: plane_deflate.h instead of libdeflate */
} cc_h5u_packer;

int cc_h5u_packer_init(cc_h5u_packer *p, int level, int by_planes, double noise, cc_error *err);
void cc_h5u_packer_free(cc_h5u_packer *p);

/* An extendible 1-D dataset written one chunk at a time. Its chunk buffer
 * is kept across cc_h5u_column_create calls on the same struct (zeroed
 * once by the caller) and freed by cc_h5u_column_free. */
typedef struct cc_h5u_column {
    hid_t dset; /* H5I_INVALID_HID when not open */
    cc_h5u_type type;
    size_t elem_size;
    char path[96];      /* for messages, e.g. "/samples/000001/cells/x" */
    unsigned char *buf; /* one chunk: cap rows */
    size_t n_buf, cap;  /* rows held, rows that fit */
    size_t buf_bytes;   /* bytes allocated at buf */
    hsize_t n_file;     /* rows in the file's full chunks before buf */
    hsize_t extent;     /* the dataset's current size */
    size_t period;      /* rows after which values tend to repeat (0: none) */
    cc_h5u_packer *packer;
} cc_h5u_column;

/* Create the empty dataset `name` in `group` (chunked, unlimited, with
 * shuffle + deflate when the packer compresses), with a `unit` attribute
 * when unit is not NULL. `path` names it in messages. */
int cc_h5u_column_create(cc_h5u_column *c, hid_t group, const char *name, const char *path,
                         cc_h5u_type type, const char *unit, cc_h5u_packer *packer, cc_error *err);
/* Append n rows converted from the caller's type. */
int cc_h5u_column_f64(cc_h5u_column *c, const double *v, size_t n, cc_error *err);
int cc_h5u_column_long(cc_h5u_column *c, const long *v, size_t n, cc_error *err); /* I64 */
int cc_h5u_column_int(cc_h5u_column *c, const int *v, size_t n, cc_error *err);   /* I8, I32 */
int cc_h5u_column_one_i64(cc_h5u_column *c, int64_t v, cc_error *err);
/* Write the rows held in memory (a partial chunk is written again when
 * more rows fill it). */
int cc_h5u_column_flush(cc_h5u_column *c, cc_error *err);
/* Flush and close; closes even when the flush fails. */
int cc_h5u_column_close(cc_h5u_column *c, cc_error *err);
/* Close without writing what is held (after a failure). */
void cc_h5u_column_discard(cc_h5u_column *c);
/* Free the chunk buffer (after close or discard). */
void cc_h5u_column_free(cc_h5u_column *c);

/* Whether shuffle and deflate can both encode in this HDF5 library (a
 * dataset declaring them cannot be created otherwise). */
int cc_h5u_compression_available(void);

#endif
