/* Temporary-name-then-rename file creation shared by the HDF5 output and the
 * JSON summary (temp_file.h). */
#include "temp_file.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

char *cc_temp_name(const char *path)
{
    size_t n = strlen(path) + 32;
    char *tmp = malloc(n);
    if (tmp) snprintf(tmp, n, "%s.tmp.%ld", path, (long)getpid());
    return tmp;
}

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

int cc_temp_create(const char *path, const char *tmp_path, cc_error *err)
{
    char *dir = folder_of(path);
    if (!dir) return cc_error_set(err, "cannot create '%s': out of memory", path);
    struct stat st;
    int rc = 0;
    if (stat(dir, &st) != 0) {
        rc = cc_error_set(err, "cannot create '%s': folder '%s' does not exist (%s)", path, dir,
                          strerror(errno));
    } else if (!S_ISDIR(st.st_mode)) {
        rc = cc_error_set(err, "cannot create '%s': '%s' is not a folder", path, dir);
    } else {
        int fd = open(tmp_path, O_WRONLY | O_CREAT | O_TRUNC, 0666);
        if (fd < 0)
            rc = cc_error_set(err, "cannot create '%s' in folder '%s': %s", tmp_path, dir,
                              strerror(errno));
        else
            close(fd);
    }
    free(dir);
    return rc;
}

int cc_temp_check_writable(const char *what, const char *path, cc_error *err)
{
    if (!path || !*path) return cc_error_set(err, "%s: the path is empty", what);
    struct stat st;
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode))
        return cc_error_set(err, "cannot write the %s '%s': it is a folder", what, path);
    char *dir = folder_of(path), *tmp = cc_temp_name(path);
    int rc = 0;
    if (!dir || !tmp) {
        rc = cc_error_set(err, "cannot write the %s '%s': out of memory", what, path);
    } else if (stat(dir, &st) != 0) {
        rc = cc_error_set(err, "cannot write the %s '%s': folder '%s' does not exist (%s)", what,
                          path, dir, strerror(errno));
    } else if (!S_ISDIR(st.st_mode)) {
        rc = cc_error_set(err, "cannot write the %s '%s': '%s' is not a folder", what, path, dir);
    } else {
        int fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL, 0666);
        if (fd < 0) {
            rc = cc_error_set(err,
                              "cannot write the %s '%s': cannot create a file in folder '%s': %s",
                              what, path, dir, strerror(errno));
        } else {
            close(fd);
            unlink(tmp);
        }
    }
    free(dir);
    free(tmp);
    return rc;
}

int cc_temp_publish(const char *tmp_path, const char *path, cc_error *err)
{
    int fd = open(tmp_path, O_RDONLY);
    if (fd < 0) return cc_error_set(err, "cannot reopen '%s': %s", tmp_path, strerror(errno));
    if (fsync(fd) != 0) {
        int e = errno;
        close(fd);
        return cc_error_set(err, "cannot flush '%s' to disk: %s", tmp_path, strerror(e));
    }
    close(fd);
    if (rename(tmp_path, path) != 0)
        return cc_error_set(err, "cannot rename '%s' to '%s': %s", tmp_path, path, strerror(errno));
    /* Make the rename itself durable; failure here does not undo it. */
    char *dir = folder_of(path);
    if (dir) {
        int dfd = open(dir, O_RDONLY);
        if (dfd >= 0) {
            (void)fsync(dfd);
            close(dfd);
        }
        free(dir);
    }
    return 0;
}
