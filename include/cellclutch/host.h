/* Services the host hands to a plugin at create time. A plugin reaches the
 * host only through this table (it never links against the host). Fields are
 * only ever appended; a plugin MUST check `size` before using a field added
 * after the ABI version it was written for. */
#ifndef CELLCLUTCH_HOST_H
#define CELLCLUTCH_HOST_H

#include <stddef.h>

enum { CC_LOG_DEBUG = 0, CC_LOG_INFO = 1, CC_LOG_WARNING = 2 };

typedef struct cc_host {
    size_t size;   /* sizeof(cc_host) as the host was built */
    void *context; /* pass back to every service */
    /* Log a message (the host prefixes kind and name). MAY be called from
     * create and destroy; MUST NOT be called from an operation in the hot
     * loop. */
    void (*log)(void *context, int level, const char *message);
} cc_host;

#endif
