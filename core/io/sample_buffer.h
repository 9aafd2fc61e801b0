/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One sample's recorded frames and events held in memory, so that samples
 * simulated in parallel can be written to the HDF5 file later, in sample
 * order, by one writer. Replaying a buffer makes exactly the calls to the
 * writer (same order, same data) that recording the sample directly would
 * have made, so the file does not depend on how many threads ran. */
#ifndef CC_SAMPLE_BUFFER_H
#define CC_SAMPLE_BUFFER_H

#include <stddef.h>

#include "cellclutch/error.h"
#include "output_h5.h"
#include "record.h"

typedef struct cc_sample_buffer {
    /* per frame */
    size_t n_frames, cap_frames;
    long *step;
    double *time;
    size_t *events_before;             /* events recorded before this frame */
    size_t *per_frame[CC_GROUP_COUNT]; /* its rows of each group (record.h's CC_RECORD_GROUPS) */
    /* per group, the rows of all frames concatenated: their number, the
     * room for them, and the group's columns of record.h */
    size_t rows[CC_GROUP_COUNT], cap_rows[CC_GROUP_COUNT];
#define CC_SBUF_COLUMN(field, name, type, store, unit) type *field;
#define CC_SBUF_GROUP(group, count, COLUMNS, offset)   COLUMNS(CC_SBUF_COLUMN)
    CC_RECORD_GROUPS(CC_SBUF_GROUP)
#undef CC_SBUF_GROUP
#undef CC_SBUF_COLUMN
    /* events in the order they happened */
    size_t n_events, cap_events;
    cc_event *events;
} cc_sample_buffer;

/* Append a copy of the frame (0, or -1 with a message when out of memory). */
int cc_sbuf_frame(cc_sample_buffer *b, const cc_frame *f, cc_error *err);
int cc_sbuf_event(cc_sample_buffer *b, const cc_event *e, cc_error *err);
/* Write the frames and events into the sample open in h (between
 * cc_h5_begin_sample and cc_h5_end_sample) in their original order. */
int cc_sbuf_replay(const cc_sample_buffer *b, cc_h5 *h, cc_error *err);
/* What a buffer read from a file may hold: frames and events at steps
 * 0..last_step (frame times step * dt), 1..max_cells cells a frame, places
 * within max_place of the origin, 0..max_attached attached adhesions a
 * cell (and as many anchors), at most max_grid grid points a frame. */
typedef struct cc_sbuf_limits {
    long last_step;
    double dt;
    size_t max_cells;
    double max_place;
    int max_attached;
    size_t max_grid;
} cc_sbuf_limits;

/* Whether b can be replayed: its frame, row and event counts agree with
 * each other (every frame's rows of each group add up to its rows, events
 * before a frame never decrease nor exceed the events), steps increase
 * within the limits, and every value is finite and in range. 0, or -1 with
 * what is wrong (naming the field and frame, row or event) in why. */
int cc_sbuf_check(const cc_sample_buffer *b, const cc_sbuf_limits *lim, char *why, size_t size);

/* Bytes held, for memory accounting and messages. */
size_t cc_sbuf_bytes(const cc_sample_buffer *b);
void cc_sbuf_free(cc_sample_buffer *b);

#endif
