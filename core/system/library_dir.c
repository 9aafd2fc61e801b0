/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The folder of the file the core's code was loaded from (library_dir.h). */
#define _GNU_SOURCE /* dladdr */
#include "library_dir.h"

#include <dlfcn.h>
#include <stdlib.h>
#include <string.h>

char *cc_library_dir(void)
{
    Dl_info info;
    if (!dladdr((void *)cc_library_dir, &info) || !info.dli_fname || info.dli_fname[0] != '/')
        return NULL;
    char *path = realpath(info.dli_fname, NULL);
    if (!path) return NULL;
    char *slash = strrchr(path, '/');
    if (slash == path)
        slash[1] = '\0';
    else
        *slash = '\0';
    return path;
}

char *cc_resolved_path(const char *path)
{
    return path ? realpath(path, NULL) : NULL;
}
