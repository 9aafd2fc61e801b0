/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Checked reads of single HDF5 attributes from a file that may be hostile:
 * the attribute must hold exactly one value (a scalar, or a simple
 * dataspace of one point) of the expected type class, in range, before its
 * value is used. Each function returns 0 when it read the value, 1 when
 * the attribute is absent, and -1 with err set when it is there but not
 * what was expected; the message names `where` (e.g. "out.h5:/points/000001"),
 * the attribute and what was expected. */
#ifndef CC_H5_CHECK_H
#define CC_H5_CHECK_H

#include <stddef.h>
#include <stdint.h>

#include <hdf5.h>

#include "cellclutch/error.h"

/* Longest string attribute read (bytes); a longer fixed-length one is refused. */
#define CC_H5C_MAX_STRING ((size_t)64 << 20)

/* A number (integer or floating-point class); with `finite` NaN and
 * infinities are refused. */
int cc_h5c_real(hid_t loc, const char *where, const char *name, int finite, double *value,
                cc_error *err);
/* A whole number in [lo, hi] (integer class, or floating-point holding a
 * whole number). */
int cc_h5c_long(hid_t loc, const char *where, const char *name, long long lo, long long hi,
                long long *value, cc_error *err);
/* An unsigned 64-bit integer (a seed): integer class, not negative. */
int cc_h5c_u64(hid_t loc, const char *where, const char *name, uint64_t *value, cc_error *err);
/* A string (fixed- or variable-length, any size up to CC_H5C_MAX_STRING; a
 * NULL variable-length string reads as ""), truncated to fit buf. */
int cc_h5c_text(hid_t loc, const char *where, const char *name, char *buf, size_t size,
                cc_error *err);
/* The same, whole, malloc'd into *value. */
int cc_h5c_text_dup(hid_t loc, const char *where, const char *name, char **value, cc_error *err);

/* Whether path (relative to loc) names an object of this file through hard
 * links only: 1 yes, 0 when some part is absent, -1 with err set (naming
 * where/PART) when a part is a soft, external or user-defined link (an
 * external one would make the reader open a file the input names) or an
 * object the file also holds under another name. */
int cc_h5c_hard_path(hid_t loc, const char *path, const char *where, cc_error *err);

/* "an integer", "a string", ... for messages. */
const char *cc_h5c_class_name(H5T_class_t c);

/* Set err to "WHERE: no attribute 'NAME' (expected WHAT)"; returns -1. */
int cc_h5c_missing(cc_error *err, const char *where, const char *name, const char *what);

#endif
