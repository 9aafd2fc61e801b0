/* SPDX-License-Identifier: GPL-3.0-or-later */
/* SHA-256 digests (nettle): of a file read by path in chunks, of bytes in
 * memory, and as text. A digest tells whether two files hold the same
 * bytes; it proves nothing about who wrote them. */
#ifndef CC_SHA256_FILE_H
#define CC_SHA256_FILE_H

#include <stddef.h>

#include "cellclutch/error.h"

#define CC_SHA256_SIZE     32
#define CC_SHA256_HEX_SIZE (2 * CC_SHA256_SIZE + 1)

/* The digest of the regular file at `path`, read in chunks. -1 with a
 * message naming `what` (e.g. "plugin file") and the path when it cannot be
 * opened, is not a regular file, or a read fails. */
int cc_sha256_file(const char *what, const char *path, unsigned char digest[CC_SHA256_SIZE],
                   cc_error *err);

/* The digest of n bytes at p. */
void cc_sha256_bytes(const void *p, size_t n, unsigned char digest[CC_SHA256_SIZE]);

/* The digest as 64 lower-case hex digits and a NUL. */
void cc_sha256_hex(const unsigned char digest[CC_SHA256_SIZE], char hex[CC_SHA256_HEX_SIZE]);

#endif
