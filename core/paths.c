/* The executable's folder and an output's folder (core/paths.h). */
#include "paths.h"

#include <errno.h>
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
