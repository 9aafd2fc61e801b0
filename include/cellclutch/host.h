/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Services the host hands to a plugin at create time. A plugin reaches the
 * host only through this table (it never links against the host). Fields are
 * only ever appended; a plugin MUST check `size` before using a field added
 * after the ABI version it was written for (CC_HOST_HAS). */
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
    /* ---- appended in ABI 2 ---- */
    /* Warn about a setting of the model that is valid but unsound (a plugin's
     * cross-field warning). `param` names the key the warning is about (one
     * of the plugin's own parameters, or a key of params:, e.g. "T_s"), or is
     * NULL; the host shows the warning with the plugin's kind and name and
     * at that key's place in the model file. MAY be called from create only.
     * MAY be NULL: a host that makes instances for a run, after the model's
     * warnings were collected once at load time, passes none, and the plugin
     * then skips its warnings. */
    void (*warn)(void *context, const char *param, const char *message);
    /* The run's time step (min) and probability form, for warnings about
     * rates per step: 1 when events happen with probability
     * 1 - exp(-rate dt), 0 for min(1, rate dt). Meaningful only when warn is
     * not NULL. */
    double dt;
    int exact_probability;
} cc_host;

/* The size of the first ABI-2 host table (a plugin MAY use every field of it
 * when size >= this). */
#define CC_HOST_SIZE_V2_0 sizeof(cc_host)

/* Whether the host has field `field` (host->size covers it). */
#define CC_HOST_HAS(host, field)                                                                   \
    ((host) && (host)->size >= offsetof(cc_host, field) + sizeof((host)->field))

#endif
