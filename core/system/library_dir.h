/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Where the core's own code lies: the folder of libcellclutch.so when the
 * core is that shared library, of the executable when it is linked in. The
 * installed library finds the installed plugins from there, whichever
 * program loaded it. */
#ifndef CC_LIBRARY_DIR_H
#define CC_LIBRARY_DIR_H

/* The folder, absolute and resolved, malloc'd; NULL when unknown. */
char *cc_library_dir(void);

/* path made absolute and resolved (realpath), malloc'd; NULL when it does
 * not exist. */
char *cc_resolved_path(const char *path);

#endif
