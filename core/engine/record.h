/* What a run hands to its outputs: recorded frames, events and per-sample
 * scalars. Plain data, shared by the HDF5 writer and the JSON summary. */
#ifndef CC_RECORD_H
#define CC_RECORD_H

#include <stddef.h>

typedef enum {
    CC_EVENT_PROTRUSION = 0, /* cell protruded; other = -1 */
    CC_EVENT_FLIP = 1,       /* cell repolarised by CIL; other = new polarity */
    CC_EVENT_DIVISION = 2,   /* cell divided; other = daughter id */
    CC_EVENT_WALL_RELEASE = 3,
    CC_EVENT_RING_CLOSURE = 4
} cc_event_kind;

typedef struct cc_event {
    long step;   /* step during which it happened */
    double time; /* end of that step, min */
    int kind;    /* cc_event_kind */
    long cell;   /* cell id, -1 for boundary events */
    long other;
} cc_event;

/* One recorded state, after the last stage of step `step`. Arrays have n
 * (cells) or n_springs entries and are only read during the call. */
typedef struct cc_frame {
    long step;
    double time;
    size_t n;
    const long *id;
    const long *parent; /* -1 for an initial cell */
    const double *x;
    const double *half_length;
    const int *polarity;
    const double *tension;
    const double *traction;
    const double *head_force;
    const int *attached;
    size_t n_springs;             /* n-1 open, n on a closed ring (last = closing spring) */
    const double *spring_tension; /* spring j joins cell j and j+1 (mod n) */
} cc_frame;

typedef struct cc_sample_summary {
    long sample;
    long steps;
    double time_final;
    long cells_initial, cells_final;
    double com_initial, com_final;
    long protrusions;
    double mean_cycle_time; /* NAN when no cell protruded twice */
    long flips;
    double first_flip_time; /* NAN when none */
    long divisions;
} cc_sample_summary;

#endif
