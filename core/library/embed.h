/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The parts of libcellclutch's handles (include/cellclutch/engine.h) that its
 * own files share, and that the command line reads besides the API. */
#ifndef CC_EMBED_H
#define CC_EMBED_H

#include <pthread.h>
#include <stddef.h>

#include "cellclutch/engine.h"
#include "model_load.h"
#include "plugin_registry.h"
#include "run.h"
#include "sample_buffer.h"

struct cellclutch_messages {
    char **lines;
    size_t n;
};

struct cellclutch_model {
    cc_model model;
    cc_plugin_registry *reg;
    char *path;  /* the model file, NULL for text */
    char **sets; /* the overrides applied (stored in a checkpoint) */
    size_t n_sets;
};

/* One sample's record as kept: a copy of its buffer, with offsets. */
typedef struct cc_kept_sample {
    cc_sample_buffer b;
    size_t
        *offsets[CC_GROUP_COUNT]; /* n_frames + 1 each: where each frame's rows of a group begin */
    int present;
} cc_kept_sample;

struct cellclutch_result {
    cc_run_result run;
    unsigned long long seed;
    int stopped;
    cc_kept_sample *kept; /* samples_asked entries when frames were kept, else NULL */
    long samples_asked;
};

/* Loading and running take this lock (one at a time per process). */
extern pthread_mutex_t cc_embed_lock;

/* Messages: a new list with each line of text (NULL on no memory). */
cellclutch_messages *cc_messages_from_text(const char *text);
/* Append one line; 0 or -1 (no memory). */
int cc_messages_add(cellclutch_messages *m, const char *line);

/* Keep a copy of a sample's record in k; 0, or -1 when out of memory. */
int cc_kept_copy(cc_kept_sample *k, const cc_sample_buffer *b);
void cc_kept_free(cc_kept_sample *k);

/* The command line's exit status for a status of the API. */
int cc_embed_exit_code(int status);

#endif
