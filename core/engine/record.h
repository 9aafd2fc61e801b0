/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What a run hands to its outputs: recorded frames, events and per-sample
 * scalars. Plain data, shared by the HDF5 writer and the JSON summary.
 *
 * The recorded per-cell, per-spring, per-anchor and grid columns are one
 * list each, X(field, name, type, store, unit): the field of cc_frame (and
 * of the sample buffer), the dataset's name under /samples/N/GROUP (the
 * groups: CC_RECORD_GROUPS),
 * the C type of a value, how the file stores it (I8, I32, I64 or F64 of
 * h5_util.h) and its unit attribute (NULL: none). The frame (below), the
 * sample buffer (io/sample_buffer.c), the HDF5 writer and reader
 * (io/output_h5.c, io/h5_read.c), the serializer of a sample that the
 * checkpoint and MPI share (io/sample_bytes.c) and the embedding API's
 * kept frames (library/embed_result.c) all come from these lists, in
 * this order (which is the order of the datasets in the file). A new
 * recorded column is one line here plus its computation in cc_sim_frame
 * (engine/sim_frame.c). */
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

#define CC_RECORD_CELL_COLUMNS(X)                                                                  \
    X(id, "id", long, I64, NULL)                                                                   \
    X(parent, "parent", long, I64, NULL) /* -1 for an initial cell */                              \
    X(x, "x", double, F64, "um")                                                                   \
    X(half_length, "half_length", double, F64, "um")                                               \
    X(tension, "tension", double, F64, "nN")                                                       \
    X(traction, "traction", double, F64, "nN")                                                     \
    X(head_force, "head_force", double, F64, "nN")                                                 \
    X(polarity, "polarity", int, I8, NULL)                                                         \
    X(attached, "attached", int, I32, NULL)                                                        \
    X(substrate_u, "substrate_u", double, F64, "um") /* 0 on a rigid substrate */                  \
    X(strain_energy, "strain_energy", double, F64, "nN um")

/* Spring j joins cell j and j+1 (mod n). */
#define CC_RECORD_SPRING_COLUMNS(X) X(spring_tension, "tension", double, F64, "nN")

/* An elastic substrate's (models/MODEL.md §8.1), only on a substrate with
 * layer operations: one row per attached adhesion whose anchor is placed,
 * sorted by anchor (then cell, then slot), ... */
#define CC_RECORD_ANCHOR_COLUMNS(X)                                                                \
    X(anchor_x, "x", double, F64, "um")         /* the anchor a_i on the undeformed substrate */   \
    X(anchor_u, "u", double, F64, "um")         /* the substrate's displacement there */           \
    X(anchor_force, "force", double, F64, "nN") /* the adhesion's pull on the substrate */         \
    X(anchor_cell, "cell", long, I64, NULL)     /* the id of its cell */

/* ... and the displacement on the lab-frame grid x = k h (whole k, h =
 * output.substrate_grid_spacing) from the leftmost rear edge to the
 * rightmost front edge, output.substrate_grid_margin beyond each. */
#define CC_RECORD_MAX_GRID ((size_t)1 << 24) /* grid points a frame may have */
#define CC_RECORD_GRID_COLUMNS(X)                                                                  \
    X(grid_x, "x", double, F64, "um")                                                              \
    X(grid_u, "u", double, F64, "um")

/* The ragged groups of a frame, X(group, count, COLUMNS, offset): the
 * group's name (its datasets under /samples/N/GROUP), the cc_frame field
 * of its rows in a frame, its list of columns, and the dataset of
 * /samples/N/frames that says where each frame's rows begin. Every
 * frame's rows of a group are contiguous, frame after frame. */
#define CC_RECORD_GROUPS(X)                                                                        \
    X(cells, n, CC_RECORD_CELL_COLUMNS, "cell_offset")                                             \
    X(springs, n_springs, CC_RECORD_SPRING_COLUMNS, "spring_offset")                               \
    X(anchors, n_anchors, CC_RECORD_ANCHOR_COLUMNS, "anchor_offset")                               \
    X(grid, n_grid, CC_RECORD_GRID_COLUMNS, "grid_offset")
#define CC_RECORD_GROUP_INDEX(group, count, COLUMNS, offset) CC_GROUP_##group,
enum { CC_RECORD_GROUPS(CC_RECORD_GROUP_INDEX) CC_GROUP_COUNT };
#undef CC_RECORD_GROUP_INDEX

/* The place of each column in its list: CC_CELL_COLUMN_id, ... */
#define CC_RECORD_COLUMN_INDEX(field, name, type, store, unit) CC_CELL_COLUMN_##field,
enum { CC_RECORD_CELL_COLUMNS(CC_RECORD_COLUMN_INDEX) CC_CELL_COLUMN_COUNT };
#undef CC_RECORD_COLUMN_INDEX
#define CC_RECORD_COLUMN_INDEX(field, name, type, store, unit) CC_SPRING_COLUMN_##field,
enum { CC_RECORD_SPRING_COLUMNS(CC_RECORD_COLUMN_INDEX) CC_SPRING_COLUMN_COUNT };
#undef CC_RECORD_COLUMN_INDEX

/* One recorded state, after the last stage of step `step`. Arrays have n
 * (cells) or n_springs entries and are only read during the call. */
typedef struct cc_frame {
    long step;
    double time;
    size_t n;
#define CC_FRAME_COLUMN(field, name, type, store, unit) const type *field;
    CC_RECORD_CELL_COLUMNS(CC_FRAME_COLUMN)
    size_t n_springs; /* n-1 open, n on a closed ring (last = closing spring) */
    CC_RECORD_SPRING_COLUMNS(CC_FRAME_COLUMN)
    size_t n_anchors; /* 0 (and the columns NULL) when the substrate is not recorded */
    CC_RECORD_ANCHOR_COLUMNS(CC_FRAME_COLUMN)
    size_t n_grid;
    CC_RECORD_GRID_COLUMNS(CC_FRAME_COLUMN)
#undef CC_FRAME_COLUMN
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
