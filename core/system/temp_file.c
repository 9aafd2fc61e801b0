/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Output targets and their temporary files (temp_file.h). */
#define _GNU_SOURCE /* mkostemps */
#include "temp_file.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* The folder part of path ("." when it has none), malloc'd. */
static char *folder_of(const char *path)
{
    const char *slash = strrchr(path, '/');
    if (!slash) return strdup(".");
    if (slash == path) return strdup("/");
    size_t n = (size_t)(slash - path);
    char *dir = malloc(n + 1);
    if (dir) {
        memcpy(dir, path, n);
        dir[n] = '\0';
    }
    return dir;
}

static const char *base_of(const char *path)
{
    const char *slash = strrchr(path, '/');
    return slash ? slash + 1 : path;
}

static int under_dev(const char *resolved)
{
    return !strcmp(resolved, "/dev") || !strncmp(resolved, "/dev/", 5);
}

static const char *kind_of(mode_t mode)
{
    if (S_ISDIR(mode)) return "a folder";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

/* Resolve `path` to the name that will be replaced: the file a symbolic
 * link points to when it exists, else path itself in its resolved folder.
 * Refuses what cc_output_target_check refuses. */
static char *resolve_target(const char *what, const char *path, cc_error *err)
{
    if (!path || !*path) {
        cc_error_set(err, "%s: the path is empty", what);
        return NULL;
    }
    const char *base = base_of(path);
    if (!*base || !strcmp(base, ".") || !strcmp(base, "..")) {
        cc_error_set(err, "cannot write the %s '%s': it names a folder", what, path);
        return NULL;
    }
    struct stat lst, st;
    char resolved[PATH_MAX];
    if (lstat(path, &lst) == 0) {
        if (stat(path, &st) != 0) {
            if (errno == ENOENT)
                cc_error_set(err, "cannot write the %s '%s': a symbolic link to nothing", what,
                             path);
            else
                cc_error_set(err, "cannot write the %s '%s': %s", what, path, strerror(errno));
            return NULL;
        }
        if (!S_ISREG(st.st_mode)) {
            cc_error_set(err, "cannot write the %s '%s': it is %s", what, path,
                         kind_of(st.st_mode));
            return NULL;
        }
        if (!realpath(path, resolved)) {
            cc_error_set(err, "cannot write the %s '%s': %s", what, path, strerror(errno));
            return NULL;
        }
    } else {
        if (errno != ENOENT && errno != ENOTDIR) {
            cc_error_set(err, "cannot write the %s '%s': %s", what, path, strerror(errno));
            return NULL;
        }
        char *dir = folder_of(path);
        if (!dir) {
            cc_error_set(err, "cannot write the %s '%s': out of memory", what, path);
            return NULL;
        }
        char dir_resolved[PATH_MAX];
        int ok = realpath(dir, dir_resolved) != NULL;
        int e = errno;
        if (!ok) {
            cc_error_set(err, "cannot write the %s '%s': folder '%s' does not exist (%s)", what,
                         path, dir, strerror(e));
            free(dir);
            return NULL;
        }
        if (stat(dir_resolved, &st) != 0 || !S_ISDIR(st.st_mode)) {
            cc_error_set(err, "cannot write the %s '%s': '%s' is not a folder", what, path, dir);
            free(dir);
            return NULL;
        }
        free(dir);
        int n = snprintf(resolved, sizeof resolved, "%s%s%s", dir_resolved,
                         strcmp(dir_resolved, "/") ? "/" : "", base);
        if (n < 0 || (size_t)n >= sizeof resolved) {
            cc_error_set(err, "cannot write the %s '%s': the path is too long", what, path);
            return NULL;
        }
    }
    if (under_dev(resolved)) {
        cc_error_set(err, "cannot write the %s '%s': it is under /dev (%s)", what, path, resolved);
        return NULL;
    }
    char *out = strdup(resolved);
    if (!out) cc_error_set(err, "cannot write the %s '%s': out of memory", what, path);
    return out;
}

int cc_output_target_check(const char *what, const char *path, cc_error *err)
{
    char *t = resolve_target(what, path, err);
    free(t);
    return t ? 0 : -1;
}

/* The mode a new file gets from open(…, 0666) under the process's umask. */
static mode_t new_file_mode(void)
{
    static mode_t mode;
    static int known;
    if (!known) {
        mode_t mask = umask(022);
        umask(mask);
        mode = 0666 & ~mask;
        known = 1;
    }
    return mode;
}

/* The permissions the published file gets: those of the file it replaces
 * (a private result stays private), else those of a new file. */
static mode_t target_mode(const char *target)
{
    struct stat st;
    if (stat(target, &st) == 0 && S_ISREG(st.st_mode)) return st.st_mode & 0777;
    return new_file_mode();
}

int cc_temp_open(cc_temp *t, const char *what, const char *path, cc_error *err)
{
    *t = (cc_temp){.fd = -1};
    char *target = resolve_target(what, path, err);
    if (!target) return -1;
    size_t n = strlen(target) + sizeof ".XXXXXX.tmp";
    char *tmp = malloc(n);
    if (!tmp) {
        free(target);
        return cc_error_set(err, "cannot write the %s '%s': out of memory", what, path);
    }
    /* a target whose name is near NAME_MAX gets a temporary named by a
     * shortened prefix of it, so that the temporary's name is legal too */
    size_t dir_len = (size_t)(base_of(target) - target), keep = strlen(target) - dir_len;
    if (keep > NAME_MAX - (sizeof ".XXXXXX.tmp" - 1)) keep = NAME_MAX - (sizeof ".XXXXXX.tmp" - 1);
    snprintf(tmp, n, "%.*s.XXXXXX.tmp", (int)(dir_len + keep), target);
    /* mkostemps opens with O_RDWR|O_CREAT|O_EXCL: the name is new, so no
     * planted link is followed */
    int fd = mkostemps(tmp, 4, O_CLOEXEC | O_NOFOLLOW);
    if (fd < 0) {
        int e = errno;
        struct stat lst; /* name the folder as the user did, unless a link led elsewhere */
        int link = lstat(path, &lst) == 0 && S_ISLNK(lst.st_mode);
        char *dir = folder_of(link ? target : path);
        cc_error_set(err, "cannot write the %s '%s': cannot create a file in folder '%s': %s", what,
                     path, dir ? dir : "?", strerror(e));
        free(dir);
        free(tmp);
        free(target);
        return -1;
    }
    struct stat st;
    if (fstat(fd, &st) != 0) {
        int e = errno;
        close(fd);
        unlink(tmp);
        free(tmp);
        free(target);
        return cc_error_set(err, "cannot write the %s '%s': %s", what, path, strerror(e));
    }
    (void)fchmod(fd, target_mode(target));
    t->target = target;
    t->tmp = tmp;
    t->fd = fd;
    t->dev = st.st_dev;
    t->ino = st.st_ino;
    return 0;
}

int cc_temp_check_writable(const char *what, const char *path, cc_error *err)
{
    cc_temp t;
    if (cc_temp_open(&t, what, path, err) != 0) return -1;
    cc_temp_discard(&t);
    return 0;
}

FILE *cc_temp_stream(cc_temp *t, cc_error *err)
{
    FILE *f = fdopen(t->fd, "wb");
    if (!f) {
        cc_error_set(err, "cannot write '%s': %s", t->target, strerror(errno));
        return NULL;
    }
    t->fd = -1; /* the stream's now */
    return f;
}

void cc_temp_close_fd(cc_temp *t)
{
    if (t->fd >= 0) close(t->fd);
    t->fd = -1;
}

int cc_temp_verify_fd(const cc_temp *t, int fd, cc_error *err)
{
    struct stat st;
    if (fstat(fd, &st) != 0 || st.st_dev != t->dev || st.st_ino != t->ino)
        return cc_error_set(err, "the temporary file '%s' was replaced while it was written",
                            t->tmp);
    return 0;
}

/* Whether the name t->tmp still is the file created. */
static int still_ours(const cc_temp *t)
{
    struct stat st;
    return t->tmp && lstat(t->tmp, &st) == 0 && S_ISREG(st.st_mode) && st.st_dev == t->dev &&
           st.st_ino == t->ino;
}

void cc_temp_discard(cc_temp *t)
{
    if (t->fd >= 0) close(t->fd);
    if (still_ours(t)) unlink(t->tmp);
    free(t->tmp);
    free(t->target);
    *t = (cc_temp){.fd = -1};
}

int cc_temp_publish(cc_temp *t, cc_error *err)
{
    int rc = 0;
    if (!still_ours(t)) {
        rc = cc_error_set(err, "the temporary file '%s' was removed or replaced", t->tmp);
        cc_temp_discard(t);
        return rc;
    }
    int fd = t->fd >= 0 ? t->fd : open(t->tmp, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) {
        rc = cc_error_set(err, "cannot reopen '%s': %s", t->tmp, strerror(errno));
    } else {
        if (fsync(fd) != 0)
            rc = cc_error_set(err, "cannot flush '%s' to disk: %s", t->tmp, strerror(errno));
        if (fd != t->fd) close(fd);
    }
    /* the target may have become a device or a folder while the run ran */
    struct stat st;
    if (rc == 0 && lstat(t->target, &st) == 0 && !S_ISREG(st.st_mode))
        rc = cc_error_set(err, "cannot replace '%s': it is now %s", t->target, kind_of(st.st_mode));
    if (rc == 0 && rename(t->tmp, t->target) != 0)
        rc =
            cc_error_set(err, "cannot rename '%s' to '%s': %s", t->tmp, t->target, strerror(errno));
    if (rc != 0) {
        cc_temp_discard(t);
        return rc;
    }
    /* Make the rename itself durable; failure here does not undo it. */
    char *dir = folder_of(t->target);
    if (dir) {
        int dfd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (dfd >= 0) {
            (void)fsync(dfd);
            close(dfd);
        }
        free(dir);
    }
    free(t->tmp);
    t->tmp = NULL; /* renamed: nothing to remove */
    cc_temp_discard(t);
    return 0;
}
