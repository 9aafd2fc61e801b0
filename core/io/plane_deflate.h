/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A deflate coder for one shuffled chunk of a recorded column: the bytes
 * HDF5's shuffle filter would make of it, laid out as byte planes (byte j
 * of every element together). What the planes hold decides the coding, at
 * a few instructions a byte instead of a general compressor's tens:
 *
 *   - a plane of noise (the low bytes of a double's mantissa: deflate
 *     would save under `noise` of it) is a stored block;
 *   - the other planes, together, are one block with its own Huffman
 *     codes, matched only against the byte before and the bytes one and
 *     two `period`s back (a column of per-cell values repeats each frame's
 *     cells), so runs of equal bytes (the high bytes of an integer) and
 *     frame-to-frame repeats cost a few bits, the rest its entropy;
 *   - a block that would not be smaller than storing it is stored.
 *
 * The result is a standard zlib stream (RFC 1950/1951): HDF5's deflate
 * filter, zlib and every HDF5 reader decode it. */
#ifndef CC_PLANE_DEFLATE_H
#define CC_PLANE_DEFLATE_H

#include <stddef.h>
#include <stdint.h>

/* The working memory of a coder for chunks of up to max_bytes bytes,
 * allocated once; NULL when out of memory. */
typedef struct cc_plane_coder cc_plane_coder;
cc_plane_coder *cc_plane_coder_new(size_t max_bytes, double noise);
void cc_plane_coder_free(cc_plane_coder *c);

/* The most bytes the stream of n input bytes in planes of `plane` takes. */
size_t cc_plane_deflate_bound(size_t n, size_t plane);

/* The zlib stream of the n <= 65536 bytes at `in`, planes of `plane` bytes
 * (n a multiple of it; plane == n: one plane) of which the first `used`
 * hold data (the rest zeros: a chunk's last rows), into out (room:
 * out_size, at least the bound). `period` (0: none) is the distance in a
 * plane at which its bytes tend to repeat. Returns the stream's size, 0
 * when it did not fit. */
size_t cc_plane_deflate(cc_plane_coder *c, const unsigned char *in, size_t n, size_t plane,
                        size_t used, size_t period, unsigned char *out, size_t out_size);

#endif
