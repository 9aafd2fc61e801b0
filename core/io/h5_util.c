/* SPDX-License-Identifier: GPL-3.0-or-later */
/* HDF5 attribute helpers, and columns written a chunk at a time (h5_util.h). */
#include "h5_util.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libdeflate.h>

#include "plane_deflate.h"

/* HDF5 keeps the setting per thread: once on each is enough. */
static _Thread_local int quiet;

void cc_h5u_quiet(void)
{
    if (quiet) return;
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    quiet = 1;
}

typedef struct {
    char text[384];
} innermost;

/* The innermost description on one line: a failed write's long
 * "file write failed: time = ..., error message = 'File too large', ..."
 * becomes "file write failed: File too large". */
static herr_t take_first(unsigned n, const H5E_error2_t *e, void *data)
{
    innermost *in = data;
    if (n != 0 || !e->desc) return 0;
    const char *msg = strstr(e->desc, "error message = '"), *colon = strchr(e->desc, ':');
    if (msg && colon && colon < msg) {
        msg += strlen("error message = '");
        const char *end = strchr(msg, '\'');
        int len = end ? (int)(end - msg) : (int)strlen(msg);
        snprintf(in->text, sizeof in->text, "%.*s: %.*s", (int)(colon - e->desc), e->desc, len,
                 msg);
    } else {
        snprintf(in->text, sizeof in->text, "%s", e->desc);
    }
    for (char *c = in->text; *c; c++)
        if (*c == '\n') *c = ' ';
    return 0;
}

static int poisoned;

void cc_h5u_poison(void)
{
    poisoned = 1;
}

int cc_h5u_poisoned(void)
{
    return poisoned;
}

int cc_h5u_fail(cc_error *err, const char *fmt, ...)
{
    if (!err) return -1;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
    innermost in = {{0}};
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, take_first, &in);
    if (in.text[0]) {
        size_t used = strlen(err->message);
        snprintf(err->message + used, sizeof err->message - used, ": HDF5: %s", in.text);
    }
    H5Eclear2(H5E_DEFAULT);
    return -1;
}

/* The name of loc for messages ("/" for the file). */
static void loc_name(hid_t loc, char *buf, size_t size)
{
    ssize_t n = H5Iget_name(loc, buf, size);
    if (n <= 0) snprintf(buf, size, "?");
}

/* A scalar attribute (n == 0) or a 1-D one of n values. */
static int write_attr_n(hid_t loc, const char *name, hid_t file_type, hid_t mem_type,
                        const void *value, hsize_t n, cc_error *err)
{
    char where[256]; /* named first: any HDF5 call clears the error stack */
    loc_name(loc, where, sizeof where);
    hid_t space = H5I_INVALID_HID, attr = H5I_INVALID_HID;
    htri_t exists = H5Aexists(loc, name);
    int ok = exists >= 0 && (exists == 0 || H5Adelete(loc, name) >= 0);
    if (ok) ok = (space = n ? H5Screate_simple(1, &n, NULL) : H5Screate(H5S_SCALAR)) >= 0;
    if (ok) ok = (attr = H5Acreate2(loc, name, file_type, space, H5P_DEFAULT, H5P_DEFAULT)) >= 0;
    if (ok) ok = H5Awrite(attr, mem_type, value) >= 0;
    if (ok && H5Aclose(attr) < 0)
        ok = 0;
    else if (ok)
        attr = H5I_INVALID_HID;
    int rc = 0;
    if (!ok) {
        /* Report before cleaning up, for the same reason. */
        rc = cc_h5u_fail(err, "cannot write attribute '%s' of '%s'", name, where);
    }
    if (attr >= 0) H5Aclose(attr);
    if (space >= 0) H5Sclose(space);
    return rc;
}

static int write_attr(hid_t loc, const char *name, hid_t file_type, hid_t mem_type,
                      const void *value, cc_error *err)
{
    return write_attr_n(loc, name, file_type, mem_type, value, 0, err);
}

int cc_h5u_attr_int64_array(hid_t loc, const char *name, const int64_t *values, size_t n,
                            cc_error *err)
{
    if (n > 0) return write_attr_n(loc, name, H5T_STD_I64LE, H5T_NATIVE_INT64, values, n, err);
    /* no values: an attribute with an empty (null) dataspace */
    hid_t space = H5Screate(H5S_NULL), attr = H5I_INVALID_HID;
    int ok = space >= 0 && (H5Aexists(loc, name) == 0 || H5Adelete(loc, name) >= 0) &&
             (attr = H5Acreate2(loc, name, H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT)) >= 0;
    int rc = ok ? 0 : cc_h5u_fail(err, "cannot write attribute '%s'", name);
    if (attr >= 0 && H5Aclose(attr) < 0 && rc == 0)
        rc = cc_h5u_fail(err, "cannot write attribute '%s'", name);
    if (space >= 0) H5Sclose(space);
    return rc;
}

int cc_h5u_attr_string(hid_t loc, const char *name, const char *value, cc_error *err)
{
    hid_t type = H5Tcopy(H5T_C_S1);
    if (type < 0 || H5Tset_size(type, H5T_VARIABLE) < 0 || H5Tset_cset(type, H5T_CSET_UTF8) < 0) {
        if (type >= 0) H5Tclose(type);
        return cc_h5u_fail(err, "cannot make a string type for attribute '%s'", name);
    }
    const char *v = value ? value : "";
    int rc = write_attr(loc, name, type, type, &v, err);
    H5Tclose(type);
    return rc;
}

int cc_h5u_attr_double(hid_t loc, const char *name, double value, cc_error *err)
{
    return write_attr(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value, err);
}

int cc_h5u_attr_int(hid_t loc, const char *name, int value, cc_error *err)
{
    return write_attr(loc, name, H5T_STD_I32LE, H5T_NATIVE_INT, &value, err);
}

int cc_h5u_attr_int64(hid_t loc, const char *name, int64_t value, cc_error *err)
{
    return write_attr(loc, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value, err);
}

int cc_h5u_attr_uint64(hid_t loc, const char *name, uint64_t value, cc_error *err)
{
    return write_attr(loc, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, &value, err);
}

int cc_h5u_compression_available(void)
{
    unsigned info;
    if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) <= 0 || H5Zfilter_avail(H5Z_FILTER_SHUFFLE) <= 0)
        return 0;
    if (H5Zget_filter_info(H5Z_FILTER_DEFLATE, &info) < 0 ||
        !(info & H5Z_FILTER_CONFIG_ENCODE_ENABLED))
        return 0;
    if (H5Zget_filter_info(H5Z_FILTER_SHUFFLE, &info) < 0 ||
        !(info & H5Z_FILTER_CONFIG_ENCODE_ENABLED))
        return 0;
    return 1;
}

static size_t type_size(cc_h5u_type t)
{
    switch (t) {
    case CC_H5U_I8:
        return sizeof(int8_t);
    case CC_H5U_I32:
        return sizeof(int32_t);
    case CC_H5U_I64:
        return sizeof(int64_t);
    case CC_H5U_F64:
        return sizeof(double);
    }
    return 1;
}

static hid_t file_type(cc_h5u_type t)
{
    switch (t) {
    case CC_H5U_I8:
        return H5T_STD_I8LE;
    case CC_H5U_I32:
        return H5T_STD_I32LE;
    case CC_H5U_I64:
        return H5T_STD_I64LE;
    case CC_H5U_F64:
        return H5T_IEEE_F64LE;
    }
    return H5I_INVALID_HID;
}

/* ---- packing chunks ------------------------------------------------------------ */

int cc_h5u_packer_init(cc_h5u_packer *p, int level, int by_planes, double noise, cc_error *err)
{
    memset(p, 0, sizeof *p);
    p->noise = noise;
    if (level < 0 || level > CC_H5U_LEVEL_MAX)
        return cc_error_set(err, "compression level %d is not 0 to %d", level, CC_H5U_LEVEL_MAX);
    p->level = level;
    if (level == 0) return 0;
    p->deflate = libdeflate_alloc_compressor(level);
    if (p->deflate) /* the stored planes add 5 bytes each to what deflate would take */
        p->packed_size = libdeflate_zlib_compress_bound(p->deflate, CC_H5U_BLOCK_BYTES) + 64 * 5;
    p->shuffled = p->deflate ? malloc(CC_H5U_BLOCK_BYTES) : NULL;
    p->packed = p->shuffled ? malloc(p->packed_size) : NULL;
    /* a byte plane of elements of 2 or more bytes holds at most half a chunk */
    size_t most = CC_H5U_BLOCK_BYTES / 2;
    p->c_log2_c = p->packed ? malloc((most + 1) * sizeof *p->c_log2_c) : NULL;
    for (size_t c = 0; p->c_log2_c && c <= most; c++)
        p->c_log2_c[c] = c ? (double)c * log2((double)c) : 0;
    if (p->c_log2_c && by_planes) {
        p->planes = cc_plane_coder_new(CC_H5U_BLOCK_BYTES, noise);
        size_t bound = cc_plane_deflate_bound(CC_H5U_BLOCK_BYTES, 1);
        if (bound > p->packed_size) {
            free(p->packed);
            p->packed = malloc(bound);
            p->packed_size = bound;
        }
    }
    if (!p->c_log2_c || (by_planes && (!p->planes || !p->packed))) {
        cc_h5u_packer_free(p);
        return cc_error_set(err, "out of memory for the compressor of level %d", level);
    }
    return 0;
}

void cc_h5u_packer_free(cc_h5u_packer *p)
{
    if (p->deflate) libdeflate_free_compressor(p->deflate);
    cc_plane_coder_free(p->planes);
    free(p->shuffled);
    free(p->packed);
    free(p->c_log2_c);
    memset(p, 0, sizeof *p);
}

/* One exchange of the 8 x 8 byte transpose: the bits of mask in b with
 * those `shift` higher in a. */
#define EXCHANGE(a, b, shift, mask)                                                                \
    do {                                                                                           \
        uint64_t t_ = (((a) >> (shift)) ^ (b)) & (mask);                                           \
        (a) ^= t_ << (shift);                                                                      \
        (b) ^= t_;                                                                                 \
    } while (0)

/* HDF5's shuffle: byte j of element i goes to j * n + i. Elements of 8
 * bytes go 8 at a time, as an 8 x 8 transpose of bytes in 64-bit words. */
static void shuffle(unsigned char *restrict out, const unsigned char *restrict in, size_t n,
                    size_t size)
{
    size_t i = 0;
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
    if (size == 8) {
        for (; i + 8 <= n; i += 8) {
            uint64_t r[8];
            memcpy(r, in + i * 8, sizeof r);
            const uint64_t m32 = 0x00000000ffffffffULL, m16 = 0x0000ffff0000ffffULL,
                           m8 = 0x00ff00ff00ff00ffULL;
            EXCHANGE(r[0], r[4], 32, m32);
            EXCHANGE(r[1], r[5], 32, m32);
            EXCHANGE(r[2], r[6], 32, m32);
            EXCHANGE(r[3], r[7], 32, m32);
            EXCHANGE(r[0], r[2], 16, m16);
            EXCHANGE(r[1], r[3], 16, m16);
            EXCHANGE(r[4], r[6], 16, m16);
            EXCHANGE(r[5], r[7], 16, m16);
            EXCHANGE(r[0], r[1], 8, m8);
            EXCHANGE(r[2], r[3], 8, m8);
            EXCHANGE(r[4], r[5], 8, m8);
            EXCHANGE(r[6], r[7], 8, m8);
            unsigned char *o = out + i;
            memcpy(o, &r[0], 8);
            memcpy(o + n, &r[1], 8);
            memcpy(o + 2 * n, &r[2], 8);
            memcpy(o + 3 * n, &r[3], 8);
            memcpy(o + 4 * n, &r[4], 8);
            memcpy(o + 5 * n, &r[5], 8);
            memcpy(o + 6 * n, &r[6], 8);
            memcpy(o + 7 * n, &r[7], 8);
        }
    }
#endif
    for (size_t j = 0; j < size; j++) {
        unsigned char *o = out + j * n;
        const unsigned char *b = in + j;
        for (size_t k = i; k < n; k++)
            o[k] = b[k * size];
    }
}

/* ---- columns ------------------------------------------------------------------ */

int cc_h5u_column_create(cc_h5u_column *c, hid_t group, const char *name, const char *path,
                         cc_h5u_type type, const char *unit, cc_h5u_packer *packer, cc_error *err)
{
    int compress = packer->level > 0;
    size_t chunk_bytes = compress ? CC_H5U_BLOCK_BYTES : CC_H5U_PLAIN_CHUNK_BYTES;
    unsigned char *buf = c->buf;
    size_t buf_bytes = c->buf_bytes;
    if (buf && buf_bytes != chunk_bytes) {
        free(buf);
        buf = NULL;
    }
    if (!buf && !(buf = malloc(chunk_bytes)))
        return cc_error_set(err, "cannot buffer dataset '%s': out of memory", path);
    memset(c, 0, sizeof *c);
    c->buf = buf;
    c->buf_bytes = chunk_bytes;
    c->dset = H5I_INVALID_HID;
    c->type = type;
    c->elem_size = type_size(type);
    c->cap = chunk_bytes / c->elem_size;
    c->packer = packer;
    snprintf(c->path, sizeof c->path, "%s", path);

    /* Chunks of 32 KiB compress well; without compression smaller chunks
     * keep the padding of short datasets small. */
    hsize_t chunk = c->cap;
    hsize_t zero = 0, unlimited = H5S_UNLIMITED;
    hid_t space = H5Screate_simple(1, &zero, &unlimited);
    hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    /* No modification times: the same run must give the same bytes. */
    int ok = space >= 0 && dcpl >= 0 && H5Pset_chunk(dcpl, 1, &chunk) >= 0 &&
             H5Pset_obj_track_times(dcpl, 0) >= 0;
    if (ok && compress) /* HDF5's levels end at 9: libdeflate's 10 to 12 read back the same */
        ok = H5Pset_shuffle(dcpl) >= 0 &&
             H5Pset_deflate(dcpl, (unsigned)(packer->level < 9 ? packer->level : 9)) >= 0;
    if (ok)
        c->dset = H5Dcreate2(group, name, file_type(type), space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    int rc = c->dset < 0 ? cc_h5u_fail(err, "cannot create dataset '%s'", path) : 0;
    if (dcpl >= 0) H5Pclose(dcpl);
    if (space >= 0) H5Sclose(space);
    if (rc != 0) return -1;
    if (unit && cc_h5u_attr_string(c->dset, "unit", unit, err) != 0) {
        cc_h5u_column_discard(c);
        return -1;
    }
    return 0;
}

/* Whether a byte plane of n bytes is noise to deflate: its bytes' order-0
 * entropy leaves it less than the share `noise` to save (the low bytes of
 * a double's mantissa). Deflate spends most of its time on such bytes, for
 * next to nothing. */
static int is_noise(const cc_h5u_packer *p, const unsigned char *plane, size_t n)
{
    unsigned count[256] = {0};
    for (size_t i = 0; i < n; i++)
        count[plane[i]]++;
    /* n times the entropy in bits: n log2 n - sum of c log2 c */
    double bits = p->c_log2_c[n];
    for (int v = 0; v < 256; v++)
        bits -= p->c_log2_c[count[v]];
    return bits >= (double)n * 8 * (1 - p->noise);
}

/* The zlib stream of the n shuffled bytes at `in` (planes of `plane` bytes)
 * into out (room: out_size): every plane up to the last one that is noise
 * as stored deflate blocks, the rest deflated by libdeflate, which ends the
 * stream. Returns its size, 0 when it does not fit. */
static size_t zlib_planes(cc_h5u_packer *p, const unsigned char *in, size_t n, size_t plane,
                          unsigned char *out, size_t out_size)
{
    size_t at = 0, done = 0, stored = 0;
    if (out_size < 2 + 4) return 0;
    out[at++] = 0x78; /* deflate, 32 KiB window */
    out[at++] = 0x01; /* no dictionary, fastest; (0x78 * 256 + 0x01) % 31 == 0 */
    /* the last noise plane, looking from the last plane back */
    if (plane > 1 && plane <= CC_H5U_BLOCK_BYTES / 2 && n % plane == 0)
        for (size_t from = n; from > 0 && stored == 0; from -= plane)
            if (is_noise(p, in + from - plane, plane)) stored = from;
    while (done < stored) {
        if (out_size - at < plane + 5 + 4) return 0;
        out[at++] = 0x00; /* not final, stored; the rest of the byte is padding */
        out[at++] = (unsigned char)(plane & 0xff);
        out[at++] = (unsigned char)(plane >> 8);
        out[at++] = (unsigned char)(~plane & 0xff);
        out[at++] = (unsigned char)((~plane >> 8) & 0xff);
        memcpy(out + at, in + done, plane);
        at += plane;
        done += plane;
    }
    if (done < n) {
        size_t m = libdeflate_deflate_compress(p->deflate, in + done, n - done, out + at,
                                               out_size - at - 4);
        if (m == 0) return 0;
        at += m;
    } else { /* every plane was stored: an empty final block */
        if (out_size - at < 5 + 4) return 0;
        const unsigned char last[5] = {0x01, 0x00, 0x00, 0xff, 0xff};
        memcpy(out + at, last, sizeof last);
        at += sizeof last;
    }
    uint32_t adler = libdeflate_adler32(1, in, n);
    for (int i = 3; i >= 0; i--)
        out[at++] = (unsigned char)(adler >> (8 * i));
    return at;
}

/* The file's types are little-endian: on a big-endian machine, swap the
 * bytes of the chunk's values (twice: before packing and after). */
static void swap_on_big_endian(cc_h5u_column *c)
{
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
    for (size_t e = 0; e < c->cap; e++) {
        unsigned char *v = c->buf + e * c->elem_size;
        for (size_t a = 0, z = c->elem_size - 1; a < z; a++, z--) {
            unsigned char t = v[a];
            v[a] = v[z];
            v[z] = t;
        }
    }
#else
    (void)c;
#endif
}

/* The bytes of the chunk held (its rows past n_buf zero, as HDF5 fills
 * them), encoded as the dataset's filters would: into *out, *size bytes. */
static int pack(cc_h5u_column *c, const void **out, size_t *size, cc_error *err)
{
    size_t used = c->n_buf * c->elem_size;
    memset(c->buf + used, 0, c->buf_bytes - used);
    swap_on_big_endian(c); /* and back after the write: more rows may follow */
    cc_h5u_packer *p = c->packer;
    if (p->level == 0) {
        *out = c->buf;
        *size = c->buf_bytes;
        return 0;
    }
    const unsigned char *in = c->buf;
    if (c->elem_size > 1) { /* shuffling bytes of size 1 changes nothing */
        shuffle(p->shuffled, c->buf, c->cap, c->elem_size);
        in = p->shuffled;
    }
    if (p->planes)
        *size = cc_plane_deflate(
            p->planes, in, c->buf_bytes, c->elem_size > 1 ? c->cap : c->buf_bytes,
            c->elem_size > 1 ? c->n_buf : used, c->period, p->packed, p->packed_size);
    else
        *size = zlib_planes(p, in, c->buf_bytes, c->elem_size > 1 ? c->cap : 0, p->packed,
                            p->packed_size);
    *out = p->packed;
    if (*size == 0) return cc_error_set(err, "cannot compress a chunk of dataset '%s'", c->path);
    return 0;
}

/* Whether the n bytes at b are all zero: the first, and each equal to the
 * one before (memcmp stops at the first that differs, and is vectorised). */
static int all_zero(const unsigned char *b, size_t n)
{
    return n == 0 || (b[0] == 0 && memcmp(b, b + 1, n - 1) == 0);
}

int cc_h5u_column_flush(cc_h5u_column *c, cc_error *err)
{
    if (c->n_buf == 0) return 0;
    hsize_t size = c->n_file + c->n_buf, offset = c->n_file;
    if (size > c->extent && H5Dset_extent(c->dset, &size) < 0)
        return cc_h5u_fail(err, "cannot extend dataset '%s' to %llu rows", c->path,
                           (unsigned long long)size);
    c->extent = size;
    /* A chunk of zeros (the substrate's columns on a rigid substrate) is
     * not written: HDF5 reads a chunk never written as the dataset's fill
     * value, which is 0 (none is set), so every reader sees the same
     * values, and the chunk costs neither coding nor bytes. A partial chunk
     * only gains rows, so one skipped here is written once it holds any
     * other value. */
    if (all_zero(c->buf, c->n_buf * c->elem_size)) {
        if (c->n_buf == c->cap) {
            c->n_file = size;
            c->n_buf = 0;
        }
        return 0;
    }
    const void *bytes;
    size_t n_bytes;
    int rc = pack(c, &bytes, &n_bytes, err);
    if (rc == 0 && H5Dwrite_chunk(c->dset, H5P_DEFAULT, 0, &offset, n_bytes, bytes) < 0)
        rc = cc_h5u_fail(err, "cannot write %zu rows to dataset '%s'", c->n_buf, c->path);
    swap_on_big_endian(c);
    if (rc != 0) return -1;
    if (c->n_buf == c->cap) { /* a full chunk: the next one starts empty */
        c->n_file = size;
        c->n_buf = 0;
    }
    return 0;
}

/* Room for at least one row: write the chunk when it is full. Returns the
 * number of free rows, 0 on failure. */
static size_t room(cc_h5u_column *c, cc_error *err)
{
    if (c->n_buf == c->cap && cc_h5u_column_flush(c, err) != 0) return 0;
    return c->cap - c->n_buf;
}

int cc_h5u_column_f64(cc_h5u_column *c, const double *v, size_t n, cc_error *err)
{
    while (n > 0) {
        size_t m = room(c, err);
        if (m == 0) return -1;
        if (m > n) m = n;
        memcpy(c->buf + c->n_buf * sizeof(double), v, m * sizeof(double));
        c->n_buf += m;
        v += m;
        n -= m;
    }
    return 0;
}

int cc_h5u_column_long(cc_h5u_column *c, const long *v, size_t n, cc_error *err)
{
    while (n > 0) {
        size_t m = room(c, err);
        if (m == 0) return -1;
        if (m > n) m = n;
        int64_t *dst = (int64_t *)(void *)c->buf + c->n_buf;
        for (size_t i = 0; i < m; i++)
            dst[i] = (int64_t)v[i];
        c->n_buf += m;
        v += m;
        n -= m;
    }
    return 0;
}

int cc_h5u_column_int(cc_h5u_column *c, const int *v, size_t n, cc_error *err)
{
    while (n > 0) {
        size_t m = room(c, err);
        if (m == 0) return -1;
        if (m > n) m = n;
        if (c->type == CC_H5U_I8) {
            int8_t *dst = (int8_t *)(void *)c->buf + c->n_buf;
            for (size_t i = 0; i < m; i++)
                dst[i] = (int8_t)v[i];
        } else {
            int32_t *dst = (int32_t *)(void *)c->buf + c->n_buf;
            for (size_t i = 0; i < m; i++)
                dst[i] = (int32_t)v[i];
        }
        c->n_buf += m;
        v += m;
        n -= m;
    }
    return 0;
}

int cc_h5u_column_one_i64(cc_h5u_column *c, int64_t v, cc_error *err)
{
    if (room(c, err) == 0) return -1;
    ((int64_t *)(void *)c->buf)[c->n_buf++] = v;
    return 0;
}

int cc_h5u_column_close(cc_h5u_column *c, cc_error *err)
{
    if (c->dset < 0) return 0;
    int rc = cc_h5u_column_flush(c, err);
    if (H5Dclose(c->dset) < 0 && rc == 0) rc = cc_h5u_fail(err, "cannot close '%s'", c->path);
    c->dset = H5I_INVALID_HID;
    c->n_buf = 0;
    return rc;
}

void cc_h5u_column_discard(cc_h5u_column *c)
{
    if (c->dset >= 0) H5Dclose(c->dset);
    c->dset = H5I_INVALID_HID;
    c->n_buf = 0;
}

void cc_h5u_column_free(cc_h5u_column *c)
{
    free(c->buf);
    c->buf = NULL;
    c->buf_bytes = 0;
}

hid_t cc_h5u_group_create(hid_t loc, const char *name)
{
    hid_t gcpl = H5Pcreate(H5P_GROUP_CREATE);
    if (gcpl < 0) return H5I_INVALID_HID;
    hid_t g = H5I_INVALID_HID;
    if (H5Pset_obj_track_times(gcpl, 0) >= 0)
        g = H5Gcreate2(loc, name, H5P_DEFAULT, gcpl, H5P_DEFAULT);
    H5Pclose(gcpl);
    return g;
}
