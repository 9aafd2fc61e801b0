/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The sweep: block of a model file (README "Ensembles, sweeps, shards and MPI"): lists of values
 * for dotted keys, combined as a Cartesian product, optionally with groups of lists of equal length
 * that advance together (zip):
 *
 *     sweep:
 *       product:
 *         params.k: [0.5, 1, 2]
 *         run.seed: [1, 2]
 *       zip:                      # or a list of such groups
 *         params.F_d: [0.5, 0.75]
 *         params.k_cc: [1, 2]
 *
 * Every product key and every zip group is one factor, in the order they
 * are written; the last factor varies fastest. A point is the model with
 * its values applied through the same path and checks as --set (after the
 * --set options), so a bad key or value is reported at the sweep entry. */
#ifndef CC_SWEEP_H
#define CC_SWEEP_H

#include <stddef.h>

#include "diag.h"
#include "model_load.h"
#include "yaml_tree.h"

typedef struct cc_sweep_factor {
    size_t n_values;
    size_t first_key, n_keys; /* the keys that advance together */
} cc_sweep_factor;

typedef struct cc_sweep {
    int present;   /* the model has a sweep: block */
    size_t n_keys; /* swept keys, factor by factor */
    char **keys;   /* dotted paths */
    const cc_ynode **key_nodes, **lists;
    size_t n_factors;
    cc_sweep_factor *factors;
    size_t n_points; /* 1 without a sweep block */
    /* owned: the parsed tree the nodes point into, and the --set labels */
    cc_ynode *root;
    char **labels;
    size_t n_labels;
} cc_sweep;

/* Read the sweep block of `text` (with the sets applied first, so that
 * `--set sweep.product.params.k=[1,2]` works). Problems of the YAML or the
 * sets themselves are left for the model loader to report. Returns 0, or -1
 * after reporting to d. */
int cc_sweep_read(cc_sweep *s, const char *source, const char *text, const char *const *sets,
                  size_t n_sets, cc_diag *d);
/* The overrides of point p (n_keys entries written to out). */
void cc_sweep_point(const cc_sweep *s, size_t p, cc_model_override *out);
void cc_sweep_free(cc_sweep *s);

/* The --set option that makes the model an ablation sweep: point 0 the
 * model itself, point i the model with mechanism kinds[i-1] set to the
 * plugin off_names[i-1] (the kinds table's off_plugin):
 * "sweep={zip: {mechanisms.K: [BASE, OFF, BASE, ...], ...}}", BASE the
 * model's block of that kind after the sets (as flow YAML), or
 * base_names[i] when it has none (the default plugin). malloc'd; NULL
 * after reporting to d (a kind given twice, a block too long). */
char *cc_sweep_ablation_set(const char *source, const char *text, const char *const *sets,
                            size_t n_sets, const char *const *kinds, const char *const *base_names,
                            const char *const *off_names, size_t n, cc_diag *d);

#endif
