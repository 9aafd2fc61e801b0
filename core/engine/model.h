/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A validated model: everything a run needs (models/MODEL.md, README "Model
 * files"). The engine reads it; model_load.h makes one from YAML, checking
 * every key, type and range before anything runs. */
#ifndef CC_MODEL_H
#define CC_MODEL_H

#include <stddef.h>

#include "cellclutch/kinds.h"
#include "cellclutch/plugin.h"

typedef enum {
    CC_POLARITY_RANDOM = 0, /* each cell +-1 with probability 1/2 */
    CC_POLARITY_SPLIT,      /* left floor(N/2) cells -1, the rest +1 */
    CC_POLARITY_ALL_LEFT,
    CC_POLARITY_ALL_RIGHT,
    CC_POLARITY_LIST /* explicit list, one +1/-1 per cell */
} cc_polarity_rule;

typedef enum {
    CC_PROBABILITY_LINEAR = 0, /* P = min(1, k dt), the paper's */
    CC_PROBABILITY_EXACT = 1   /* P = 1 - exp(-k dt) */
} cc_probability_form;

/* run.integrator: where within a step its events are taken to happen. */
typedef enum {
    /* models/MODEL.md §6 as written: every rate held at its stage-start value over
     * dt, every event at the end of its stage */
    CC_INTEGRATOR_HELD = 0,
    /* the events of a step at its middle on average, the detachment rate
     * integrated along the step (adhesions.c, stage_contract.c) [choice] */
    CC_INTEGRATOR_MIDSTEP = 1
} cc_integrator;

/* output.observables */
#define CC_OBS_CELLS   0x1u /* per-cell arrays */
#define CC_OBS_SPRINGS 0x2u /* per-spring tension */
#define CC_OBS_EVENTS  0x4u /* protrusions, flips, divisions, boundary events */
#define CC_OBS_ALL     (CC_OBS_CELLS | CC_OBS_SPRINGS | CC_OBS_EVENTS)
/* output.substrate: an elastic substrate's anchors and grid (record.h),
 * recorded with the cells on a substrate with layer operations
 * (cc_model_recorded); the loader sets both unless the model says less. */
#define CC_OBS_ANCHORS   0x8u
#define CC_OBS_GRID      0x10u
#define CC_OBS_SUBSTRATE (CC_OBS_ANCHORS | CC_OBS_GRID)

/* output.substrate_grid_spacing and _margin when a model leaves them 0
 * (one not made by the loader), um: 3 decay lengths of elastic_layer's
 * defaults (models/MODEL.md §8.1). */
#define CC_GRID_SPACING_DEFAULT 1.0
#define CC_GRID_MARGIN_DEFAULT  30.0

/* output.compression: default (0, so that a zeroed model has it), fast,
 * none, or a deflate level 1..CC_COMPRESSION_LEVEL_MAX. */
#define CC_COMPRESSION_DEFAULT   0
#define CC_COMPRESSION_FAST      (-1)
#define CC_COMPRESSION_NONE      (-2)
#define CC_COMPRESSION_LEVEL_MAX 12

/* Where a key of the model was given (FILE:LINE:COL, or "--set ..."). */
typedef struct cc_place {
    char *origin; /* owned; NULL when not given */
    long line, col;
} cc_place;

typedef struct cc_mechanism {
    const cc_plugin_descriptor *descriptor;
    const char *path; /* where it was loaded from (owned by the registry) */
    void *config;     /* descriptor->config_size bytes, every field filled */
    cc_place at;      /* the plugin's block (or the mechanisms block, for a default) */
    cc_place *places; /* descriptor->n_params: where each parameter was given */
} cc_mechanism;

typedef struct cc_model {
    char *source; /* file name as given, or "<embedded>" */
    char *text;   /* YAML text as read */
    char *sets;   /* the --set overrides applied, "KEY=VALUE" joined by '\n'; "" if none */
    char *name;   /* `name:` or the file's base name */

    cc_params params;

    long n_cells;
    double spacing; /* initial midpoint spacing, µm (2 L0 + l0 when not given) */
    cc_polarity_rule polarity;
    int *polarity_list; /* n_cells entries when CC_POLARITY_LIST, else NULL */

    cc_mechanism mechanism[CC_KIND_COUNT];

    long steps;
    double dt;
    unsigned long long seed;
    long samples;
    cc_probability_form probability;
    cc_integrator integrator;

    char *output_path; /* NULL when the model names none */
    long record_every; /* record after every this many steps (>= 1) */
    unsigned observables;
    int compression; /* CC_COMPRESSION_*, or a deflate level */
    /* the substrate's grid (record.h): spacing h > 0 and margin >= 0, um */
    double grid_spacing, grid_margin;

    /* The unit of a params: key ("um"; "" when dimensionless) from the
     * loader's key table, for the outputs; NULL in a model the loader did
     * not make. */
    const char *(*param_unit)(const char *key);
} cc_model;

/* What a run of m records: output.observables, and with the cells the
 * elastic substrate's anchors and grid that output.substrate names
 * (CC_OBS_ANCHORS, CC_OBS_GRID) when the substrate plugin has layer
 * operations (kinds.h). */
static inline unsigned cc_model_recorded(const cc_model *m)
{
    const cc_plugin_descriptor *d = m->mechanism[CC_KIND_SUBSTRATE].descriptor;
    const cc_substrate_ops *ops = d ? (const cc_substrate_ops *)d->ops : NULL;
    int layer = ops && ops->layer_stiffness && (m->observables & CC_OBS_CELLS);
    return (m->observables & ~CC_OBS_SUBSTRATE) | (layer ? m->observables & CC_OBS_SUBSTRATE : 0u);
}

#endif
