/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The checkpoint file: writing one, reading one back as hostile, sealing
 * it with its digest, and checking what it holds against the model and the
 * plugins loaded. It knows nothing of how a run goes on: the checkpointed
 * driver (run/checkpoint_run.c, run/checkpoint.h) writes it and continues
 * from it; `cellclutch resume`, the tests and the fuzzer read it.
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
 * over the last one, and ends with the SHA-256 of everything before it.
 *
 * A checkpoint is read as hostile: the digest only detects accidents (anyone
 * can recompute it), so every count is checked against the bytes left
 * before anything is allocated, and the state against the model as strictly
 * as a model file is checked. No path stored in it is written, removed or
 * entered (the folder and the output and summary names the run had are
 * kept for messages only). The file is for the same build on the same kind
 * of machine (native byte order). */
#ifndef CC_CHECKPOINT_FILE_H
#define CC_CHECKPOINT_FILE_H

#include <stddef.h>

#include "cellclutch/error.h"
#include "model.h"
#include "plugin_kinds.h"
#include "record.h"
#include "sample_buffer.h"
#include "sha256_file.h"

/* What a checkpoint file holds (read by cc_checkpoint_read). */
typedef struct cc_checkpoint cc_checkpoint;

/* One mechanism's plugin as the run loaded it. */
typedef struct cc_plugin_identity {
    char *name;                           /* the descriptor's name */
    char *path;                           /* the file it was loaded from; NULL when built in */
    unsigned char sha256[CC_SHA256_SIZE]; /* of that file; zero when built in */
} cc_plugin_identity;

/* The identity of every plugin m loaded (CC_KIND_COUNT entries): its name,
 * and its file's path and SHA-256 (none for a built-in plugin). 0, or -1
 * with a message; free with cc_plugin_identities_free either way. */
int cc_plugin_identify(const cc_model *m, cc_plugin_identity *out, cc_error *err);
void cc_plugin_identities_free(cc_plugin_identity *plugins);

struct cc_sim;

/* What a checkpoint is written from: the run's identity and options, its
 * finished samples, and the current sample (sim NULL: none) with its record
 * so far. */
typedef struct cc_checkpoint_contents {
    const cc_model *model; /* its source and text */
    const char *folder;    /* the run's working folder (for messages) */
    const char *const *sets;
    size_t n_sets;
    unsigned long long seed;
    long samples;
    int check_invariants;
    const char *output_path, *summary_path; /* NULL: none */
    long every;
    double wall;                       /* wall seconds of the run so far */
    const cc_plugin_identity *plugins; /* CC_KIND_COUNT entries */
    long n_done;
    const cc_sample_summary *sums; /* n_done entries */
    const cc_sample_buffer *bufs;  /* n_done entries */
    const struct cc_sim *sim;
    const cc_sample_buffer *cur;
} cc_checkpoint_contents;

/* Write a checkpoint to path (a temporary, flushed and renamed over it).
 * 0, or -1 with a message naming the file. */
int cc_checkpoint_write(const char *path, const cc_checkpoint_contents *contents, cc_error *err);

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
 * and the field. checkpoint_check.c */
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

/* A field of the provenance of the program that wrote c (the keys of
 * provenance.h: "build_commit", ...); NULL for another key. */
const char *cc_checkpoint_provenance(const cc_checkpoint *c, const char *key);

#endif
