/* Checkpoints: a run that writes its whole state every N steps, so that
 * `cellclutch resume` can continue it after a crash, a kill or a signal and
 * write the same output an uninterrupted run writes (every dataset and
 * attribute; the summary but for wall_seconds).
 *
 * A checkpoint holds the model's text, source and --set options, the run's
 * options, the identity of every plugin it loaded (name, file and the
 * file's SHA-256; built-in plugins have no file), the summaries and
 * recorded frames and events of the finished samples, and of the current
 * sample its frames and events so far and its full state: every cell and
 * adhesion array of cc_state with the per-cell adhesion sums, the boundary
 * state, the random stream, the step, the summary totals and the cycle-time
 * accumulators. Plugin instances are made again from the model (plugins
 * keep no state between steps but what is in cc_state and its boundary
 * state). It is written to a temporary name, flushed to disk and renamed
 * over the last one, and ends with the SHA-256 of everything before it; it
 * is removed when the run completes.
 *
 * A checkpoint is read as hostile: the digest only detects accidents (anyone
 * can recompute it), so every count is checked against the bytes left
 * before anything is allocated, and the state against the model as strictly
 * as a model file is checked. No path stored in it is written, removed or
 * entered: where resume writes is given by its caller (the folder and the
 * output and summary names the run had are kept for messages only).
 *
 * Samples run one after another on one thread, and the recorded frames of
 * the run are held in memory and in the checkpoint until the end (about the
 * size of the output file). Sweeps and MPI are not supported. The file is
 * for the same build on the same kind of machine (native byte order). */
#ifndef CC_CHECKPOINT_H
#define CC_CHECKPOINT_H

#include <stddef.h>

#include "cellclutch/error.h"
#include "model.h"
#include "run.h"

typedef struct cc_checkpoint_options {
    long every;              /* steps between checkpoints of a sample, >= 1 */
    const char *path;        /* the checkpoint file */
    const char *const *sets; /* the --set options, to load the model again */
    size_t n_sets;
} cc_checkpoint_options;

/* What a checkpoint file holds (read by cc_checkpoint_read). */
typedef struct cc_checkpoint cc_checkpoint;

/* Run model's samples with checkpoints (o->threads is ignored: one sample at
 * a time). Returns 0, CC_RUN_INTERRUPTED (a checkpoint of the step reached
 * was written before the incomplete output), or -1 with a message. */
int cc_checkpoint_run(const cc_model *model, const cc_run_options *o,
                      const cc_checkpoint_options *co, cc_run_result *result, cc_error *err);

/* Read a checkpoint; NULL with a message naming the file and what is wrong
 * when it cannot be read, is not a regular file or not a checkpoint, is
 * damaged or truncated, is from another version, or holds a count, length
 * or string that does not fit. */
cc_checkpoint *cc_checkpoint_read(const char *path, cc_error *err);
/* The same from n bytes in memory; `name` names it in messages. */
cc_checkpoint *cc_checkpoint_read_bytes(const char *name, const unsigned char *bytes, size_t n,
                                        cc_error *err);
void cc_checkpoint_free(cc_checkpoint *c);

/* Bytes of the digest that ends a checkpoint. */
#define CC_CHECKPOINT_DIGEST_SIZE 32
/* Write the digest of bytes[0 .. n - 32) into the last 32 bytes (n >= 32):
 * for tests and the fuzzer, which make checkpoints the writer did not. */
void cc_checkpoint_seal(unsigned char *bytes, size_t n);

/* Whether c's saved state fits `model` (loaded from c's text and sets):
 * every count, index, order and value of the finished samples' records and
 * of the current sample's state, which must also pass the invariants of
 * --check-invariants. -1 with a message naming the checkpoint, the sample
 * and the field. */
int cc_checkpoint_check(cc_checkpoint *c, const cc_model *model, cc_error *err);

/* Whether every plugin `model` loaded is the one the run loaded: the same
 * name, built in or from a file, and a file with the same SHA-256. -1 with a
 * message naming the kind, the plugin and its path. */
int cc_checkpoint_check_plugins(const cc_checkpoint *c, const cc_model *model, cc_error *err);

/* The model and the --set options stored in c. */
const char *cc_checkpoint_source(const cc_checkpoint *c);
const char *cc_checkpoint_text(const cc_checkpoint *c);
const char *const *cc_checkpoint_sets(const cc_checkpoint *c, size_t *n);
/* For messages only: the folder the run was started in, and the output and
 * summary paths it named (NULL for none). Never opened. */
const char *cc_checkpoint_folder(const cc_checkpoint *c);
const char *cc_checkpoint_output(const cc_checkpoint *c);
const char *cc_checkpoint_summary(const cc_checkpoint *c);
/* Where it stopped: the current sample and its step. */
long cc_checkpoint_sample(const cc_checkpoint *c);
long cc_checkpoint_step(const cc_checkpoint *c);

/* Where resume writes, as its caller decided (never from the file). */
typedef struct cc_resume_paths {
    const char *checkpoint; /* the file read: rewritten at every checkpoint, removed at the end */
    const char *output;     /* NULL: none; else the run must have had one (c holds its frames) */
    const char *summary;    /* NULL: none */
} cc_resume_paths;

/* Continue the run of c with `model` (loaded from c's text and sets) after
 * cc_checkpoint_check (called here when it was not). Returns as
 * cc_checkpoint_run. */
int cc_checkpoint_resume(const cc_model *model, cc_checkpoint *c, const cc_resume_paths *paths,
                         cc_run_result *result, cc_error *err);

#endif
