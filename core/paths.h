/* Where things are on disk: the executable's folder (for plugin and
 * pkg-config folders relative to it) and the folder an output goes into. */
#ifndef CC_PATHS_H
#define CC_PATHS_H

/* The folder of the running executable, malloc'd; NULL when unknown. */
char *cc_exe_dir(void);

/* Create the folder that holds `path` (one level, like the default
 * cellclutch-out/); 0 when it exists afterwards or path has no folder. */
int cc_make_parent_folder(const char *path);

#endif
