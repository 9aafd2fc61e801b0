/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Where things are on disk: the executable's folder (for plugin and
 * pkg-config folders relative to it) and the folder an output goes into. */
#ifndef CC_PATHS_H
#define CC_PATHS_H

#include <stddef.h>

#include "cellclutch/error.h"

/* The folder of the running executable, malloc'd; NULL when unknown. */
char *cc_exe_dir(void);

/* Create the folder that holds `path` (one level, like the default
 * cellclutch-out/); 0 when it exists afterwards or path has no folder. */
int cc_make_parent_folder(const char *path);

/* One path a command reads or writes, for cc_paths_distinct. */
typedef struct cc_named_path {
    const char *what; /* e.g. "output", "summary", "model file" */
    const char *path; /* NULL: not used this time */
    int output;       /* 1 when the command writes it */
} cc_named_path;

/* Whether the outputs among paths[0..n-1] are distinct files from each
 * other and from every input: compared by device and inode (a path that
 * does not exist yet by its folder's device and inode and its name), so
 * "./a.h5", "a.h5" and a link to it are one file. -1 with a message naming
 * both when two coincide (bad input: exit 2). */
int cc_paths_distinct(const cc_named_path *paths, size_t n, cc_error *err);

#endif
