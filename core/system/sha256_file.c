/* SPDX-License-Identifier: GPL-3.0-or-later */
/* SHA-256 of files and bytes (sha256_file.h), with nettle's sha256. */
#include "sha256_file.h"

#include <errno.h>
#include <fcntl.h>
#include <nettle/sha2.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

_Static_assert(CC_SHA256_SIZE == SHA256_DIGEST_SIZE, "SHA-256 digests are 32 bytes");

enum { CHUNK = 1 << 16 };

/* Feed everything readable from fd into ctx; 0, or the errno of a failed read. */
static int hash_stream(int fd, struct sha256_ctx *ctx)
{
    unsigned char buf[CHUNK];
    for (;;) {
        ssize_t got = read(fd, buf, sizeof buf);
        if (got == 0) return 0;
        if (got < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        sha256_update(ctx, (size_t)got, buf);
    }
}

int cc_sha256_file(const char *what, const char *path, unsigned char digest[CC_SHA256_SIZE],
                   cc_error *err)
{
    /* O_NONBLOCK: a FIFO put in the file's place must not hang the open */
    int fd = open(path, O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) return cc_error_set(err, "cannot open %s '%s': %s", what, path, strerror(errno));
    struct stat st;
    if (fstat(fd, &st) != 0) {
        int e = errno;
        close(fd);
        return cc_error_set(err, "cannot hash %s '%s': %s", what, path, strerror(e));
    }
    if (!S_ISREG(st.st_mode)) {
        close(fd);
        return cc_error_set(err, "cannot hash %s '%s': not a regular file", what, path);
    }
    struct sha256_ctx ctx;
    sha256_init(&ctx);
    int e = hash_stream(fd, &ctx);
    close(fd);
    if (e) return cc_error_set(err, "cannot read %s '%s': %s", what, path, strerror(e));
    sha256_digest(&ctx, CC_SHA256_SIZE, digest);
    return 0;
}

void cc_sha256_bytes(const void *p, size_t n, unsigned char digest[CC_SHA256_SIZE])
{
    struct sha256_ctx ctx;
    sha256_init(&ctx);
    sha256_update(&ctx, n, p);
    sha256_digest(&ctx, CC_SHA256_SIZE, digest);
}

void cc_sha256_hex(const unsigned char digest[CC_SHA256_SIZE], char hex[CC_SHA256_HEX_SIZE])
{
    static const char digits[] = "0123456789abcdef";
    for (int i = 0; i < CC_SHA256_SIZE; i++) {
        hex[2 * i] = digits[digest[i] >> 4];
        hex[2 * i + 1] = digits[digest[i] & 15];
    }
    hex[2 * CC_SHA256_SIZE] = '\0';
}
