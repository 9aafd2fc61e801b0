/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Not a plugin: a library whose constructor creates the file named by
 * CC_TEST_MARKER when it is loaded. Put on a plugin search path, it shows
 * whether looking a plugin up ran the code of unrelated libraries. */
#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

__attribute__((constructor)) static void constructor_marker_on_load(void)
{
    const char *marker = getenv("CC_TEST_MARKER");
    if (!marker || !*marker) return;
    int fd = open(marker, O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd < 0) return;
    if (write(fd, "loaded\n", 7) < 0) {
        /* nothing to do: the marker exists */
    }
    close(fd);
}
