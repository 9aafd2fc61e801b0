/* Writing a file safely: the data goes to PATH.tmp.PID in the same folder,
 * is flushed to disk, and only then renamed to PATH, so a reader never sees
 * a half-written file under the final name. */
#ifndef CC_TEMP_FILE_H
#define CC_TEMP_FILE_H

#include "cellclutch/error.h"

/* The temporary name for `path` ("PATH.tmp.PID"), malloc'd; NULL when out
 * of memory. */
char *cc_temp_name(const char *path);

/* Check that the folder of `path` exists and that a file can be created in
 * it, by creating (and keeping, empty) `tmp_path`. On failure returns -1
 * with a message naming the folder and the reason. */
int cc_temp_create(const char *path, const char *tmp_path, cc_error *err);

/* Before a run: check that `path` (the `what` of the run, e.g. "output")
 * can be written when the run ends: its folder exists, is a folder and
 * takes a new file (a probe file PATH.tmp.PID is created and removed), and
 * path itself is not a folder. On failure returns -1 with a message naming
 * the path, the folder and the reason. */
int cc_temp_check_writable(const char *what, const char *path, cc_error *err);

/* fsync `tmp_path`, rename it to `path` and fsync the folder. On failure
 * returns -1 with a message (the temporary file is left for the caller to
 * remove). */
int cc_temp_publish(const char *tmp_path, const char *path, cc_error *err);

#endif
