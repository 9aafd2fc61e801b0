/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What checkpoint_file.c reads from a file and checkpoint_check.c
 * validates: the parts of a checkpoint as they were read, before anything
 * trusts them. The checkpointed driver (run/checkpoint_run.c) takes the
 * run's options, finished samples and current state from them, and the
 * fuzzer restores the current sample. */
#ifndef CC_CHECKPOINT_INTERNAL_H
#define CC_CHECKPOINT_INTERNAL_H

#include <stdint.h>

#include "checkpoint_file.h"
#include "provenance.h"
#include "record.h"
#include "sample_buffer.h"
#include "sha256_file.h"
#include "state.h"

/* Largest counts and places a checkpoint may hold: cells as the model's
 * cells.count allows, runs as its run.samples allows, places within 10^12
 * um of the origin (beyond, neighbouring cells are not distinct doubles). */
#define CC_CKPT_MAX_CELLS   10000000L
#define CC_CKPT_MAX_SAMPLES 1000000000L
#define CC_CKPT_MAX_PLACE   1e12
#define CC_CKPT_MAX_A       (1u << 20)

/* The current sample's saved state (cc_sim and its cc_state). */
typedef struct cc_saved_sim {
    long step;
    double time;
    cc_sample_summary totals;
    double cycle_sum;
    long cycle_count;
    uint64_t rng[4];
    size_t n, A;
    long next_id;
    size_t boundary_state_size; /* the boundary plugin's state block */
    _Alignas(16) unsigned char boundary_state[CC_BOUNDARY_STATE_MAX];
#define CC_SAVED_FIELD(type, name) type *name;
    CC_STATE_CELL_ARRAYS(CC_SAVED_FIELD)
    CC_STATE_ADHESION_ARRAYS(CC_SAVED_FIELD)
#undef CC_SAVED_FIELD
} cc_saved_sim;

struct cc_checkpoint {
    char *path;
    /* the provenance of the program that wrote it (provenance.h) */
    char *provenance_key[CC_PROVENANCE_FIELDS], *provenance_value[CC_PROVENANCE_FIELDS];
    char *folder, *source, *text; /* folder and source: for messages only */
    char **sets;
    size_t n_sets;
    unsigned long long seed;
    long samples;
    int check_invariants;
    char *output_path, *summary_path; /* as the run named them: for messages only */
    long every;
    double wall;
    cc_plugin_identity plugins[CC_KIND_COUNT];
    long n_done;
    cc_sample_summary *sums; /* n_done entries */
    cc_sample_buffer *bufs;  /* n_done entries */
    int has_current;
    long current;
    cc_sample_buffer cur;
    cc_saved_sim sim;
    int checked; /* cc_checkpoint_check passed for the model */
};

/* Validate c against m: -1 with a message naming the field at fault (no
 * file name; the caller adds it). checkpoint_check.c */
int cc_ckpt_check_state(const cc_checkpoint *c, const cc_model *m, char *why, size_t size);

/* A sim for sample `sample` of m with the saved state v (already checked
 * by cc_ckpt_check_state). NULL with a message. checkpoint_check.c */
struct cc_sim *cc_ckpt_restore_sim(const cc_model *m, unsigned long long seed, long sample,
                                   int check_invariants, const cc_saved_sim *v, cc_error *err);

#endif
