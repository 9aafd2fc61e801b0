/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Reading a cellclutch HDF5 output file (layout in README "Output") back
 * with the HDF5 C API, for `plot` and `analyze`: the root attributes, the
 * parameters, the mechanisms' plugin parameters, and one sample at a time
 * (frames, per-cell rows, springs and events as flat arrays). A group the
 * run did not record (output.observables) reads as zero rows.
 *
 * A sweep file (`cellclutch sweep`, or `merge` of its shards) holds one
 * run per point, in the group /points/NNNNNN laid out like the root of a
 * run's file (run attributes, parameters, samples); the file's identity
 * (model_name) and status (complete, interrupted) stay at the root. A
 * reader opened on a point (cc_h5r_open_point) reads that point's run as
 * if it were a file of its own: every read below is relative to it.
 *
 * Every file is treated as hostile until checked: each attribute and
 * dataset is checked for its type class, rank, shape and range before it
 * is used, sizes are computed with overflow checks and capped by what the
 * file can hold, and a sample is handed out only when every invariant
 * below holds. A refusal names the file, the object's path inside it and
 * what was expected. */
#ifndef CC_H5_READ_H
#define CC_H5_READ_H

#include <stddef.h>
#include <stdint.h>

#include "cellclutch/error.h"
#include "record.h"

typedef struct cc_h5r cc_h5r;

typedef struct cc_h5r_info {
    char model_name[128]; /* truncated when longer (possibly inside a UTF-8 sequence) */
    double dt;            /* min, finite and > 0 */
    long steps;           /* per sample, >= 0 */
    long record_every;    /* steps between recorded frames, >= 1 */
    long n_cells;         /* initial cells, 1 ... CC_H5R_MAX_CELLS */
    long samples;         /* samples written, >= 1 and at most the groups under /samples
                             (0 only for a point a stopped sweep did not reach) */
    char boundary[64];    /* plugin names of the mechanisms */
    char substrate[64];
    char speed_load[64];
    char cil[64];
    char division[64];
    int exact_probability; /* detach_probability: 1 exact, 0 linear (the paper's; also when absent)
                            */
    int midstep;           /* integrator: 1 midstep, 0 held (also when absent) */
    int complete;          /* root attribute complete (1: the run finished) */
    int interrupted;       /* 1 when a signal stopped the run (then complete = 0) */
    int signal;            /* that signal */
    /* of a sweep file's point (cc_h5r_open_point); of a run's file -1, 0, "" */
    long point;      /* the point read, 0 ... points - 1 */
    long points;     /* the points the file holds, >= 1 */
    char sweep[512]; /* its swept values as a label: the KEY=VALUE lines of the
                        point's attribute 'sweep' joined by ", " (e.g.
                        "params.k=4"), control characters as '?', truncated */
} cc_h5r_info;

/* Initial cells a file may claim. */
#define CC_H5R_MAX_CELLS (1L << 20)

/* One sample. Frame f's cells are rows cell_offset[f] ... cell_offset[f+1]-1
 * (left to right), its springs spring_offset[f] ... spring_offset[f+1]-1.
 *
 * Guaranteed once cc_h5r_read_sample returned 0:
 * - n_frames >= 1; step[0] = 0 and time[0] = 0 (the initial state), step[]
 *   and time[] (finite) non-decreasing;
 * - cell_offset[0] = spring_offset[0] = 0, both non-decreasing; every
 *   frame has at most as many springs as cells; when cells are recorded
 *   (id != NULL) cell_offset[n_frames] = n_rows, when springs are
 *   (spring_tension != NULL) spring_offset[n_frames] = n_spring_rows;
 * - the cells group is wholly present (every column, n_rows rows each) or
 *   wholly absent (all NULL, n_rows = 0), likewise springs and events;
 *   but substrate_u and strain_energy are NULL in a file written before
 *   they were recorded (each of them on its own);
 * - 0 <= id < cc_h5r_id_bound(s), -1 <= parent < that bound; |x| and
 *   half_length (>= 0) and substrate_u at most 1e12 um, tension, traction,
 *   head_force and spring tensions at most 1e100 nN, strain_energy at most
 *   1e100 nN um in size (so sums and spans are finite); polarity -1 or +1,
 *   attached >= 0;
 * - anchors and grid (an elastic substrate's, record.h) each wholly
 *   present, with their offsets (anchor_offset, grid_offset: 0 first,
 *   non-decreasing, ending at their rows), or wholly absent (NULL, 0
 *   rows); anchors/x non-decreasing and grid/x increasing within each
 *   frame, grid/x evenly spaced (one spacing, the sample's first, in every
 *   frame, to rounding), x and u at most 1e12 um and force at most 1e100 nN
 *   in size, anchors/cell in [0, id bound) and, when cells are recorded,
 *   the id of one of its frame's cells;
 * - ev_kind in 0..4, ev_step >= 0, ev_time finite; the cell of a
 *   protrusion, flip or division in [0, id bound), of a wall release or
 *   ring closure -1; a flip's other -1 or +1, a division's other (the
 *   daughter) in [0, id bound). */
typedef struct cc_h5r_sample {
    long index;
    size_t n_frames;
    int64_t *step;
    double *time;
    int64_t *cell_offset;   /* n_frames + 1 */
    int64_t *spring_offset; /* n_frames + 1 */
    /* n_frames + 1 each; NULL when the file has no anchors, no grid */
    int64_t *anchor_offset, *grid_offset;
    size_t n_rows;
    /* the columns of record.h, as read: a long as int64_t */
#define CC_H5R_TYPE_I64                               int64_t
#define CC_H5R_TYPE_F64                               double
#define CC_H5R_TYPE_I32                               int
#define CC_H5R_TYPE_I8                                int
#define CC_H5R_COLUMN(field, name, type, store, unit) CC_H5R_TYPE_##store *field;
    CC_RECORD_CELL_COLUMNS(CC_H5R_COLUMN)
    size_t n_spring_rows;
    CC_RECORD_SPRING_COLUMNS(CC_H5R_COLUMN)
    size_t n_anchor_rows;
    CC_RECORD_ANCHOR_COLUMNS(CC_H5R_COLUMN)
    size_t n_grid_rows;
    CC_RECORD_GRID_COLUMNS(CC_H5R_COLUMN)
#undef CC_H5R_COLUMN
    size_t n_events;
    int64_t *ev_step, *ev_cell, *ev_other;
    double *ev_time;
    int *ev_kind;
    size_t id_bound; /* every id and event cell is below it */
} cc_h5r_sample;

/* Open path read-only; refuses a file whose root attribute complete != 1
 * (saying so when a signal stopped its run), and a sweep file (open its
 * points with cc_h5r_open_point). */
cc_h5r *cc_h5r_open(const char *path, cc_error *err);
/* The same, but with allow_incomplete also opens the file of a run stopped
 * by a signal (info.interrupted = 1): its last samples may end early (each
 * sample's frames say how far it got). */
cc_h5r *cc_h5r_open_ex(const char *path, int allow_incomplete, cc_error *err);
/* The same for a file held in memory (size bytes, copied); `name` names it
 * in messages. */
cc_h5r *cc_h5r_open_image(const void *image, size_t size, const char *name, int allow_incomplete,
                          cc_error *err);
/* The number of points of a sweep or merged-sweep file (>= 1; its root
 * attribute 'points', checked against the groups under /points), 0 for
 * the file of one run, -1 with err set when path is neither (or one shard
 * of several: those are merged first). */
long cc_h5r_points(const char *path, cc_error *err);
/* Open point `point` (0 ... points - 1) of a sweep or merged-sweep file:
 * info, parameters and samples are then that point's (info.point,
 * info.points, info.sweep say which). Every check of cc_h5r_open_ex holds,
 * and the point group must be a group of its own with attribute 'point' =
 * its index and a string attribute 'sweep'. Refuses the file of one run.
 * With allow_incomplete, a point of a stopped sweep holds the samples
 * written (its attribute 'samples' is the number it was to have). */
cc_h5r *cc_h5r_open_point(const char *path, long point, int allow_incomplete, cc_error *err);
/* cc_h5r_open_image, of point `point` (-1: the file of one run). */
cc_h5r *cc_h5r_open_image_point(const void *image, size_t size, const char *name, long point,
                                int allow_incomplete, cc_error *err);
void cc_h5r_close(cc_h5r *r);
const cc_h5r_info *cc_h5r_get_info(const cc_h5r *r);
/* Where r's objects are in messages: "FILE:" for a run's file,
 * "FILE:/points/NNNNNN" for a sweep's point (an object's path follows). */
const char *cc_h5r_where(const cc_h5r *r);

/* A numeric attribute of /parameters (e.g. "L0", "T_s"); returns 0, or -1
 * when it is absent. The parameters the analyses and plots use (L0,
 * r_contr, T_s, F_hs, l0, k) were checked when the file was opened:
 * finite, >= 0, r_contr < 1. */
int cc_h5r_param(const cc_h5r *r, const char *name, double *value);
/* A numeric attribute of /parameters/mechanisms/KIND (e.g. "boundary",
 * "release_step"); 0, or -1 when absent or not one finite number. */
int cc_h5r_mechanism_param(const cc_h5r *r, const char *kind, const char *name, double *value);

/* Read sample `index` (0-based, < info.samples) into s; on failure s is
 * left empty and err says why. */
int cc_h5r_read_sample(cc_h5r *r, long index, cc_h5r_sample *s, cc_error *err);
void cc_h5r_sample_free(cc_h5r_sample *s);
/* Check the sample in group gpath of an open file (name for messages) as
 * cc_h5r_read_sample does, against n_cells initial cells: 0, or -1 with
 * err naming the object. For merge, whose shards hold their samples
 * under /points. */
int cc_h5r_check_sample_group(int64_t file, const char *name, const char *gpath, long n_cells,
                              cc_error *err);

/* Rows of frame f at offsets off (cell_offset, anchor_offset, ...). */
static inline size_t cc_h5r_frame_rows(const int64_t *off, size_t f)
{
    return (size_t)(off[f + 1] - off[f]);
}

/* Number of cells in frame f. */
static inline size_t cc_h5r_frame_cells(const cc_h5r_sample *s, size_t f)
{
    return (size_t)(s->cell_offset[f + 1] - s->cell_offset[f]);
}

/* Ids and event cells of s are below this (memory for a table by id). */
static inline size_t cc_h5r_id_bound(const cc_h5r_sample *s)
{
    return s->id_bound;
}

#endif
