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
    size_t *n_cells, *n_springs;
    size_t *events_before; /* events recorded before this frame */
    /* per cell row, all frames concatenated */
    size_t n_rows, cap_rows;
    long *id, *parent;
    double *x, *half_length, *tension, *traction, *head_force;
    int *polarity, *attached;
    /* per spring row */
    size_t n_spring_rows, cap_spring_rows;
    double *spring_tension;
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
/* Bytes held, for memory accounting and messages. */
size_t cc_sbuf_bytes(const cc_sample_buffer *b);
void cc_sbuf_free(cc_sample_buffer *b);

#endif
