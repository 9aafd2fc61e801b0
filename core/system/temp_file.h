/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Writing a file safely. An output target must be a regular file or a new
 * name: device nodes, FIFOs, sockets, dangling symbolic links and anything
 * under /dev are refused. The data goes to a temporary file created beside
 * the target with O_CREAT|O_EXCL|O_NOFOLLOW under an unpredictable name
 * (mkostemps: "NAME.XXXXXX.tmp"), is flushed to disk, and only then renamed
 * to the target, so a reader never sees a half-written file under the final
 * name and a planted symbolic link cannot redirect the write. A target that
 * is a symbolic link to a regular file is written where the link points
 * (the link is kept). A file replaced keeps its permission bits; a new one
 * gets those of open(..., 0666) under the umask. Only a temporary this process created, and whose
 * device and inode are still those it created, is ever removed. */
#ifndef CC_TEMP_FILE_H
#define CC_TEMP_FILE_H

#include <stdio.h>
#include <sys/types.h>

#include "cellclutch/error.h"

typedef struct cc_temp {
    char *target; /* the final name (symbolic links resolved), malloc'd */
    char *tmp;    /* the temporary's name, malloc'd; NULL when none */
    int fd;       /* open descriptor of the temporary; -1 once closed */
    dev_t dev;    /* identity of the temporary as created */
    ino_t ino;
} cc_temp;

/* Whether `path` may be written as the `what` of a command (e.g. "output"):
 * absent (in an existing folder) or a regular file, not a folder, a device,
 * a FIFO, a socket, a dangling link, or under /dev. -1 with a message
 * naming what, the path and the reason (bad input: exit 2). */
int cc_output_target_check(const char *what, const char *path, cc_error *err);

/* Before a run: cc_output_target_check, then that a file can be created in
 * the target's folder (a temporary is created and removed). */
int cc_temp_check_writable(const char *what, const char *path, cc_error *err);

/* Create the temporary for `path` (checked as cc_output_target_check);
 * t->fd is open for writing. -1 with a message; *t is then empty. */
int cc_temp_open(cc_temp *t, const char *what, const char *path, cc_error *err);

/* A stdio stream on t->fd (t->fd then belongs to the stream: after fclose
 * set nothing, cc_temp_publish does not need the descriptor). NULL with a
 * message. */
FILE *cc_temp_stream(cc_temp *t, cc_error *err);

/* Close t->fd (when a library such as HDF5 writes the temporary by name). */
void cc_temp_close_fd(cc_temp *t);

/* Whether the open descriptor fd (e.g. HDF5's) refers to the temporary
 * that was created: 0, or -1 with a message (the name was replaced). */
int cc_temp_verify_fd(const cc_temp *t, int fd, cc_error *err);

/* fsync the temporary, check that the target is still a writable target,
 * rename the temporary to it and fsync the folder. On failure -1 with a
 * message and the temporary removed. Either way t is emptied. */
int cc_temp_publish(cc_temp *t, cc_error *err);

/* Remove the temporary (only when it is still the file created) and empty
 * t. Safe on an empty t. */
void cc_temp_discard(cc_temp *t);

#endif
