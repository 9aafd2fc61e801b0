/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The executable's folder and an output's folder (core/system/paths.h). */
#include "paths.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

char *cc_exe_dir(void)
{
    char buf[4096];
    ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
    if (n <= 0) return NULL;
    buf[n] = '\0';
    char *slash = strrchr(buf, '/');
    if (!slash) return NULL;
    *slash = '\0';
    return strdup(buf[0] ? buf : "/");
}

int cc_make_parent_folder(const char *path)
{
    const char *slash = strrchr(path, '/');
    if (!slash) return 0;
    char dir[4096];
    size_t len = (size_t)(slash - path);
    if (len == 0 || len >= sizeof dir) return 0;
    memcpy(dir, path, len);
    dir[len] = '\0';
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) return -1;
    return 0;
}

/* A file's identity: its device and inode, or for a name that does not
 * exist yet its folder's and its name. */
typedef struct file_identity {
    dev_t dev;
    ino_t ino;
    const char *name; /* NULL when the file exists */
} file_identity;

static int identify(const char *path, file_identity *id)
{
    struct stat st;
    if (stat(path, &st) == 0) {
        *id = (file_identity){.dev = st.st_dev, .ino = st.st_ino};
        return 0;
    }
    const char *slash = strrchr(path, '/');
    char dir[4096];
    if (!slash) {
        snprintf(dir, sizeof dir, ".");
    } else {
        size_t len = (size_t)(slash - path);
        if (len >= sizeof dir) return -1;
        memcpy(dir, path, len ? len : 1);
        dir[len ? len : 1] = '\0';
    }
    if (stat(dir, &st) != 0) return -1;
    *id = (file_identity){.dev = st.st_dev, .ino = st.st_ino, .name = slash ? slash + 1 : path};
    return 0;
}

static int same_file(const file_identity *a, const file_identity *b)
{
    if (a->dev != b->dev || a->ino != b->ino) return 0;
    if (!a->name || !b->name) return !a->name && !b->name;
    return !strcmp(a->name, b->name);
}

int cc_paths_distinct(const cc_named_path *paths, size_t n, cc_error *err)
{
    for (size_t i = 0; i < n; i++) {
        if (!paths[i].path || !paths[i].output) continue;
        file_identity a;
        if (identify(paths[i].path, &a) != 0) continue; /* its own check reports it */
        for (size_t j = 0; j < n; j++) {
            if (j == i || !paths[j].path || (paths[j].output && j < i)) continue;
            file_identity b;
            if (identify(paths[j].path, &b) != 0 || !same_file(&a, &b)) continue;
            if (!strcmp(paths[i].what, paths[j].what))
                return cc_error_set(err,
                                    "'%s' and '%s' are the same file: each %s must be a file "
                                    "of its own",
                                    paths[i].path, paths[j].path, paths[i].what);
            return cc_error_set(err,
                                "the %s '%s' is the same file as the %s '%s': writing it would "
                                "destroy the other; give it another name",
                                paths[i].what, paths[i].path, paths[j].what, paths[j].path);
        }
    }
    return 0;
}
