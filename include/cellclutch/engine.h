/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libcellclutch: the cellclutch engine as a library (README "Embedding:
 * libcellclutch").
 *
 * Load a model from YAML text or a file with --set style overrides, run its
 * samples, and read back each sample's summary and recorded frames in
 * memory, or have the run write the HDF5 output and JSON summary exactly as
 * `cellclutch run` does (the command line is built on this API).
 *
 *   cellclutch_model *m;
 *   cellclutch_messages *msg;
 *   if (cellclutch_model_from_file("m.yaml", NULL, 0, NULL, &m, &msg) != CELLCLUTCH_OK)
 *       ... print cellclutch_message(msg, i) for i < cellclutch_messages_count(msg) ...
 *   cellclutch_run_request rq;
 *   cellclutch_run_request_init(&rq);
 *   rq.samples = 3;
 *   rq.keep_frames = 1;
 *   cellclutch_result *r;
 *   int status = cellclutch_run(m, &rq, &r, &msg);
 *   ... cellclutch_result_summary(r, 0, &s), cellclutch_cell_doubles(r, 0, ...) ...
 *   cellclutch_result_free(r); cellclutch_messages_free(msg); cellclutch_model_free(m);
 *
 * Handles are opaque; everything else is plain C types. Every function that
 * can fail returns a cellclutch_status; the reasons are messages, one per
 * line, "FILE:LINE:COL: error: ..." for a model's (never printed by the
 * library). Functions taking a handle accept NULL where it says so only.
 *
 * Threads. A loaded model is read-only: any number of threads may read it
 * and its accessors. Loading and running are serialised inside the library
 * (one at a time per process; other callers wait), because a run stops on
 * a process-wide flag: while cellclutch_run runs, SIGINT and SIGTERM stop it
 * at the next step boundary (the samples so far are kept, as with a
 * progress callback that returns non-zero) and the previous handlers are
 * put back when it returns. Samples run on `threads` threads of the
 * library's own (OpenMP). A result is read-only and independent of the
 * model; any thread may read it until it is freed. Plugins run in the
 * process: one that crashes takes the process with it (the library's
 * handlers name the plugin on stderr first). */
#ifndef CELLCLUTCH_ENGINE_H
#define CELLCLUTCH_ENGINE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(CELLCLUTCH_BUILDING_LIBRARY)
#define CELLCLUTCH_API __attribute__((visibility("default")))
#else
#define CELLCLUTCH_API
#endif

/* The major version of this API; the library's SONAME is libcellclutch.so.N
 * with this N, which changes only when a program built against an older
 * header would break. */
#define CELLCLUTCH_API_MAJOR 1

/* ---- versions, statuses, messages ------------------------------------------ */

/* The library's version, "MAJOR.MINOR.PATCH" of the cellclutch release. */
CELLCLUTCH_API const char *cellclutch_version(void);
/* The CELLCLUTCH_API_MAJOR the library was built with. */
CELLCLUTCH_API int cellclutch_api_major(void);

typedef enum cellclutch_status {
    CELLCLUTCH_OK = 0,
    CELLCLUTCH_STOPPED = 1,   /* the run was stopped early; the samples so far are kept */
    CELLCLUTCH_BAD_INPUT = 2, /* a model, option or output path at fault: see the messages */
    CELLCLUTCH_FAILED = 3     /* a runtime failure (a plugin, writing a file, memory) */
} cellclutch_status;

/* A word for a status ("ok", "stopped", "bad input", "failed", "unknown"). */
CELLCLUTCH_API const char *cellclutch_status_string(int status);

/* A list of messages (errors and warnings), in the order found. */
typedef struct cellclutch_messages cellclutch_messages;
/* The number of messages; 0 for NULL. */
CELLCLUTCH_API size_t cellclutch_messages_count(const cellclutch_messages *messages);
/* Message i (no trailing newline), valid until the list is freed; NULL when
 * out of range. */
CELLCLUTCH_API const char *cellclutch_message(const cellclutch_messages *messages, size_t i);
/* Free a list (NULL: nothing). */
CELLCLUTCH_API void cellclutch_messages_free(cellclutch_messages *messages);

/* ---- models ---------------------------------------------------------------- */

typedef struct cellclutch_model cellclutch_model;

/* Load and check a model from YAML text. `source` names it in messages
 * (e.g. the file it came from; NULL: "<text>"). `sets` are n_sets
 * "KEY=VALUE" strings applied on top, like `--set` (errors name them as
 * "--set KEY=VALUE"). `plugin_path` is a ':'-separated list of folders
 * searched for plugins before the usual search path (README "Plugins"),
 * NULL for none. Each plugin's own checks run too (one instance of sample
 * 0 is made). On CELLCLUTCH_OK *model is the new model (free it with
 * cellclutch_model_free); else *model is NULL. *messages (when messages is
 * not NULL) receives the errors, or on success the warnings of settings
 * that are valid but numerically unsound, possibly none; free it. */
CELLCLUTCH_API int cellclutch_model_from_text(const char *source, const char *yaml,
                                              const char *const *sets, size_t n_sets,
                                              const char *plugin_path, cellclutch_model **model,
                                              cellclutch_messages **messages);
/* The same from a YAML file (at most 64 MiB), named `path` in messages. */
CELLCLUTCH_API int cellclutch_model_from_file(const char *path, const char *const *sets,
                                              size_t n_sets, const char *plugin_path,
                                              cellclutch_model **model,
                                              cellclutch_messages **messages);
/* The YAML of the built-in default model (the one `cellclutch run` runs
 * without a model file; load it with source "<embedded>"). */
CELLCLUTCH_API const char *cellclutch_default_model_text(void);
/* Free a model (NULL: nothing); no run of it may be under way. */
CELLCLUTCH_API void cellclutch_model_free(cellclutch_model *model);

/* What a model says: its name, the source it was loaded as, the steps of a
 * sample, the step dt (min), its samples and seed, the steps between
 * recorded frames, and the output file it names (NULL when none). Strings
 * are valid until the model is freed. */
CELLCLUTCH_API const char *cellclutch_model_name(const cellclutch_model *model);
CELLCLUTCH_API const char *cellclutch_model_source(const cellclutch_model *model);
CELLCLUTCH_API long cellclutch_model_steps(const cellclutch_model *model);
CELLCLUTCH_API double cellclutch_model_dt(const cellclutch_model *model);
CELLCLUTCH_API long cellclutch_model_samples(const cellclutch_model *model);
CELLCLUTCH_API unsigned long long cellclutch_model_seed(const cellclutch_model *model);
CELLCLUTCH_API long cellclutch_model_record_every(const cellclutch_model *model);
CELLCLUTCH_API const char *cellclutch_model_output_path(const cellclutch_model *model);

/* ---- runs ------------------------------------------------------------------ */

/* Called during a run, from one of the threads running samples (one call at
 * a time, at most about ten times a second), and once more from the calling
 * thread when the run ends: the steps done so far of steps_total, the
 * samples finished of samples_total. Return 0 to go on; non-zero to stop:
 * every running sample stops at its next step boundary, no new one starts,
 * and the run returns CELLCLUTCH_STOPPED with the samples written so far
 * (the outputs, when asked for, are marked incomplete, as after SIGINT).
 * It may not load, run or free models or results (the library is busy
 * with the run: that would wait for ever). */
typedef int (*cellclutch_progress_fn)(void *user, long steps_done, long steps_total,
                                      long samples_done, long samples_total);

typedef struct cellclutch_run_request {
    long samples;            /* <= 0: the model's */
    int threads;             /* samples run in parallel on this many threads; <= 0: every core */
    unsigned long long seed; /* with seed_given; else the model's */
    int seed_given;
    int check_invariants;        /* check the state after every stage (slower) */
    long record_every;           /* steps between recorded frames; <= 0: the model's */
    int keep_frames;             /* keep every sample's frames and events in the result */
    const char *output_path;     /* write the HDF5 output here (as `run -o`); NULL: none */
    const char *summary_path;    /* write the JSON summary here (as `run --summary`); NULL: none */
    long checkpoint_every;       /* > 0: checkpoint every this many steps (not with keep_frames) */
    const char *checkpoint_path; /* the checkpoint file, with checkpoint_every */
    int progress_line;           /* draw the command line's progress line on stderr */
    cellclutch_progress_fn progress; /* NULL: none */
    void *progress_user;             /* handed to progress */
} cellclutch_run_request;

/* Fill a request with the defaults: everything the model's, no outputs,
 * nothing kept, every core. */
CELLCLUTCH_API void cellclutch_run_request_init(cellclutch_run_request *request);

typedef struct cellclutch_result cellclutch_result;

/* Run the model's samples as asked. Returns CELLCLUTCH_OK, or
 * CELLCLUTCH_STOPPED (the progress callback or a signal stopped it) with
 * *result holding the samples finished so far; both write the outputs asked
 * for. On an error (CELLCLUTCH_BAD_INPUT for the request or output paths,
 * CELLCLUTCH_FAILED) *result is NULL, no output file is left, and
 * *messages (messages not NULL) says why; free both. The output files are
 * the ones `cellclutch run` writes for the same model, seed and options,
 * byte for byte. */
CELLCLUTCH_API int cellclutch_run(const cellclutch_model *model,
                                  const cellclutch_run_request *request, cellclutch_result **result,
                                  cellclutch_messages **messages);
/* Free a result and everything its accessors returned (NULL: nothing). */
CELLCLUTCH_API void cellclutch_result_free(cellclutch_result *result);

/* ---- a result: the run ------------------------------------------------------ */

/* The samples finished (all of them unless stopped), the seed used, the
 * signal that stopped the run (0: none, or the progress callback), whether
 * it was stopped early, its wall time and the steps of one sample per wall
 * second over all samples. */
CELLCLUTCH_API long cellclutch_result_samples(const cellclutch_result *result);
CELLCLUTCH_API unsigned long long cellclutch_result_seed(const cellclutch_result *result);
CELLCLUTCH_API int cellclutch_result_signal(const cellclutch_result *result);
CELLCLUTCH_API int cellclutch_result_stopped(const cellclutch_result *result);
CELLCLUTCH_API double cellclutch_result_wall_seconds(const cellclutch_result *result);
CELLCLUTCH_API double cellclutch_result_steps_per_second(const cellclutch_result *result);

/* One sample's scalars: the keys of a sample in the --summary JSON. */
typedef struct cellclutch_sample_summary {
    long sample;
    long steps; /* steps done (fewer than the model's when stopped) */
    double time_final;
    long cells_initial, cells_final;
    double com_initial, com_final; /* centre of mass, um */
    long protrusions;
    double mean_cycle_time; /* NAN when no cell protruded twice */
    long flips;
    double first_flip_time; /* NAN when none */
    long divisions;
} cellclutch_sample_summary;

/* Sample i's summary into *out: CELLCLUTCH_OK, or CELLCLUTCH_BAD_INPUT when
 * i is not a sample of the result. */
CELLCLUTCH_API int cellclutch_result_summary(const cellclutch_result *result, long i,
                                             cellclutch_sample_summary *out);

/* ---- a result: the recorded frames (with keep_frames) ----------------------- */

/* Every accessor below returns a pointer into the result (valid until it is
 * freed, never to be written) and its length in *n, or NULL with *n = 0
 * when sample i has no such record (not a sample, keep_frames off, or the
 * model's output.observables left it out). A sample's frames are the states
 * recorded every record_every steps, the initial one first (and, when the
 * run was stopped, the state it stopped in). */

/* Per frame: the step and the time (min). */
CELLCLUTCH_API const long *cellclutch_frame_steps(const cellclutch_result *result, long i,
                                                  size_t *n);
CELLCLUTCH_API const double *cellclutch_frame_times(const cellclutch_result *result, long i,
                                                    size_t *n);
/* Frame f's cells are rows cell_offsets[f] .. cell_offsets[f+1]-1 of the
 * cell columns; its springs rows spring_offsets[f] .. spring_offsets[f+1]-1
 * of the spring tensions. Both have frames + 1 entries. */
CELLCLUTCH_API const size_t *cellclutch_frame_cell_offsets(const cellclutch_result *result, long i,
                                                           size_t *n);
CELLCLUTCH_API const size_t *cellclutch_frame_spring_offsets(const cellclutch_result *result,
                                                             long i, size_t *n);

/* The per-cell columns, rows of every frame concatenated, by type. */
typedef enum cellclutch_cell_column {
    CELLCLUTCH_CELL_ID = 0,      /* long: the cell's id */
    CELLCLUTCH_CELL_PARENT,      /* long: the id it divided from, -1 for an initial cell */
    CELLCLUTCH_CELL_X,           /* double: midpoint, um */
    CELLCLUTCH_CELL_HALF_LENGTH, /* double: um */
    CELLCLUTCH_CELL_TENSION,     /* double */
    CELLCLUTCH_CELL_TRACTION,    /* double */
    CELLCLUTCH_CELL_HEAD_FORCE,  /* double */
    CELLCLUTCH_CELL_POLARITY,    /* int: +1 or -1 */
    CELLCLUTCH_CELL_ATTACHED,    /* int: attached adhesions */
    /* double: an elastic substrate's displacement at the midpoint, um (0 on a
     * rigid one) */
    CELLCLUTCH_CELL_SUBSTRATE_U,
    /* double: the cell's share of the substrate's elastic energy, nN um */
    CELLCLUTCH_CELL_STRAIN_ENERGY
} cellclutch_cell_column;

/* A column of the type it holds; NULL (and *n = 0) for a column of another
 * type. */
CELLCLUTCH_API const long *cellclutch_cell_longs(const cellclutch_result *result, long i,
                                                 cellclutch_cell_column column, size_t *n);
CELLCLUTCH_API const double *cellclutch_cell_doubles(const cellclutch_result *result, long i,
                                                     cellclutch_cell_column column, size_t *n);
CELLCLUTCH_API const int *cellclutch_cell_ints(const cellclutch_result *result, long i,
                                               cellclutch_cell_column column, size_t *n);
/* The spring tensions, springs of every frame concatenated (spring j of a
 * frame joins its cells j and j+1, the last one closing a ring). */
CELLCLUTCH_API const double *cellclutch_spring_tensions(const cellclutch_result *result, long i,
                                                        size_t *n);

typedef enum cellclutch_event_kind {
    CELLCLUTCH_EVENT_PROTRUSION = 0, /* other = -1 */
    CELLCLUTCH_EVENT_FLIP = 1,       /* repolarised by CIL; other = the new polarity */
    CELLCLUTCH_EVENT_DIVISION = 2,   /* other = the daughter's id */
    CELLCLUTCH_EVENT_WALL_RELEASE = 3,
    CELLCLUTCH_EVENT_RING_CLOSURE = 4
} cellclutch_event_kind;

typedef struct cellclutch_event {
    long step;   /* the step during which it happened */
    double time; /* the end of that step, min */
    int kind;    /* cellclutch_event_kind */
    long cell;   /* the cell's id, -1 for a boundary event */
    long other;
} cellclutch_event;

/* The sample's events in the order they happened. */
CELLCLUTCH_API const cellclutch_event *cellclutch_events(const cellclutch_result *result, long i,
                                                         size_t *n);

/* ---- plugins and analyses as JSON (for bindings) --------------------------- */

/* Free a text an API function returned (NULL: nothing). */
CELLCLUTCH_API void cellclutch_text_free(char *text);

/* Every plugin of `kind` ("speed_load", ...; NULL: every kind) found on the
 * search path (`plugin_path` first, ':'-separated, NULL for none) as one JSON
 * object: "search_path", and "plugins", one object per plugin with "kind",
 * "name", "summary", "path" and "params" (each "name", "type" of "real",
 * "integer", "boolean", "unit", "optional", "default" (null when optional),
 * "min", "max" (null when unbounded), "min_exclusive", "max_exclusive",
 * "help"). What `cellclutch plugins` prints, as data; it opens the same
 * files. On CELLCLUTCH_OK *json is the text (free it with
 * cellclutch_text_free); else *json is NULL and *messages says why. */
CELLCLUTCH_API int cellclutch_plugins_json(const char *kind, const char *plugin_path, char **json,
                                           cellclutch_messages **messages);

/* `cellclutch analyze PATH --what WHAT --json` as a function: the same
 * analysis (speed, com, traction-profile, release-wave, domains,
 * tension-profile, division-wave, ring, overview) of an output file, read by the same
 * checked reader, as the same JSON object (plus "interrupted"). `options`
 * are n_options "KEY=VALUE" strings: transient, v1, t_cycle, stalled,
 * static_speed, cells (as the command's --transient ... --cells), times (com
 * rows; 0: every frame), incomplete (non-zero: read the output of a run
 * stopped by a signal) and point (of a sweep file: that point; without it
 * a sweep file gives {n_points, points: [...]}, one document per point, as
 * `analyze --json` does). On CELLCLUTCH_OK *json is the text (free it with
 * cellclutch_text_free); else *json is NULL and *messages says why
 * (CELLCLUTCH_BAD_INPUT: the options, the file or its contents). */
CELLCLUTCH_API int cellclutch_analyze_json(const char *path, const char *what,
                                           const char *const *options, size_t n_options,
                                           char **json, cellclutch_messages **messages);

/* ---- a result: an elastic substrate's record (with keep_frames) ------------ */

/* On a substrate with layer operations (models/MODEL.md §8.1) and
 * output.observables with substrate, each frame also records the anchors of
 * its attached adhesions (placed ones, sorted by anchor) and the
 * substrate's displacement on the grid x = k h around the cluster (README
 * "Output": anchors/ and grid/). Frame f's anchors are rows
 * anchor_offsets[f] .. anchor_offsets[f+1]-1 of the anchor columns, its
 * grid points rows grid_offsets[f] .. grid_offsets[f+1]-1 of the grid's;
 * both have frames + 1 entries, all 0 when nothing was recorded. */
CELLCLUTCH_API const size_t *cellclutch_frame_anchor_offsets(const cellclutch_result *result,
                                                             long i, size_t *n);
CELLCLUTCH_API const size_t *cellclutch_frame_grid_offsets(const cellclutch_result *result, long i,
                                                           size_t *n);
typedef enum cellclutch_substrate_column {
    CELLCLUTCH_ANCHOR_X = 0, /* the anchor on the undeformed substrate, um */
    CELLCLUTCH_ANCHOR_U,     /* the substrate's displacement there, um */
    CELLCLUTCH_ANCHOR_FORCE, /* the adhesion's pull on the substrate, nN (+ towards +x) */
    CELLCLUTCH_GRID_X,       /* a grid point, um */
    CELLCLUTCH_GRID_U        /* the substrate's displacement there, um */
} cellclutch_substrate_column;
CELLCLUTCH_API const double *cellclutch_substrate_doubles(const cellclutch_result *result, long i,
                                                          cellclutch_substrate_column column,
                                                          size_t *n);
/* The id of each anchor's cell. */
CELLCLUTCH_API const long *cellclutch_anchor_cells(const cellclutch_result *result, long i,
                                                   size_t *n);

/* ---- the command line ------------------------------------------------------ */

/* Run the `cellclutch` command line with argv (argv[0] the program); returns
 * its exit status. What the cellclutch executable is. */
CELLCLUTCH_API int cellclutch_main(int argc, char **argv);

#ifdef __cplusplus
}
#endif

#endif
