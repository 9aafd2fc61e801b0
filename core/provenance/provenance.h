/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Where a run's program came from (README "Output": provenance): the source
 * commit and whether the tree was modified (when built from git; else
 * "unknown"), the build type, compiler and flags, captured by the build
 * (build_info.cmake), and the versions of GSL, HDF5 and libyaml as the
 * libraries report them at run time; and the SHA-256 of a plugin file. Every
 * output and `--version` write the same fields, in this order. */
#ifndef CC_PROVENANCE_H
#define CC_PROVENANCE_H

#include <stddef.h>

#include "sha256_file.h"

/* Written by the build into generated/build_info.c. */
extern const char cc_build_commit[];        /* 40 (or 64) hex digits, or "unknown" */
extern const char cc_build_tree_modified[]; /* "yes", "no" or "unknown" */
extern const char cc_build_type[];          /* CMAKE_BUILD_TYPE */
extern const char cc_build_compiler[];      /* "GNU 12.2.0" */
extern const char cc_build_flags[];         /* the C flags of the build type and options */

#define CC_PROVENANCE_FIELDS 9

typedef struct cc_provenance {
    const char *key[CC_PROVENANCE_FIELDS];
    const char *value[CC_PROVENANCE_FIELDS];
    char gsl[32], hdf5[32], libyaml[32], libdeflate[32];
} cc_provenance;

/* Fill p: key[i] = value[i] for build_commit, build_tree_modified,
 * build_type, build_compiler, build_flags, gsl_version, hdf5_version,
 * libyaml_version, libdeflate_version. The values point into p or at constants. */
void cc_provenance_get(cc_provenance *p);

/* The SHA-256 of the plugin file at `path` as 64 hex digits in hex;
 * "built in" for a plugin compiled into the program (path "(built in)"),
 * "unknown" when the file cannot be read. A file's digest is computed once
 * per process (plugins are loaded once), so a sweep's many points cost one
 * read per file. */
void cc_provenance_plugin_sha256(const char *path, char hex[CC_SHA256_HEX_SIZE]);

#endif
