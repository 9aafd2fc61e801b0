/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The model file's key tables (models/MODEL.md §9 for params) and the helpers that
 * turn an unknown key into a useful hint (core/model/model_schema.h). */
#include "model_schema.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define P(field) offsetof(cc_params, field)
#define M(field) offsetof(cc_model, field)
#define POS      CC_FIELD_MIN_EXCLUSIVE

static const cc_field top_fields[] = {
    {"name", CC_FIELD_SPECIAL, 0, 0, 0, 0, 0, "", "Model name; default: the file's base name."},
    {"params", CC_FIELD_SPECIAL, 0, 0, 0, 0, 0, "", "Physical parameters (models/MODEL.md §9)."},
    {"cells", CC_FIELD_SPECIAL, 0, 0, 0, 0, 0, "", "The initial cells."},
    {"mechanisms", CC_FIELD_SPECIAL, 0, 0, 0, 0, 0, "", "One plugin per mechanism kind."},
    {"run", CC_FIELD_SPECIAL, 0, 0, 0, 0, 0, "", "Steps, time step, seed, samples."},
    {"output", CC_FIELD_SPECIAL, 0, 0, 0, 0, 0, "", "What is recorded, and where."},
    {"sweep", CC_FIELD_SPECIAL, 0, 0, 0, 0, 0, "",
     "Values to sweep for `cellclutch sweep` (README: Ensembles, sweeps, shards and MPI); ignored "
     "by run with a warning."},
};

static const cc_field param_fields[] = {
    {"L0", CC_FIELD_REAL, P(L0), 5, 0, HUGE_VAL, POS, "um", "Rest half-length of a cell."},
    {"v_f", CC_FIELD_REAL, P(v_f), 5, 0, HUGE_VAL, POS, "um/min", "Free contraction speed."},
    {"r_contr", CC_FIELD_REAL, P(r_contr), 0.2, 0, 1, POS | CC_FIELD_MAX_EXCLUSIVE, "",
     "Maximum contraction ratio."},
    {"T_s", CC_FIELD_REAL, P(T_s), 10, 0, HUGE_VAL, POS, "nN", "Stall tension."},
    {"F_hs", CC_FIELD_REAL, P(F_hs), 1.5, 0, HUGE_VAL, POS, "nN", "Head-stopping force (Eq 6)."},
    {"l0", CC_FIELD_REAL, P(l0), 5, 0, HUGE_VAL, POS, "um", "Rest length of the cell-cell spring."},
    {"k_cc", CC_FIELD_REAL, P(k_cc), 1, 0, HUGE_VAL, POS, "nN/um", "Cell-cell spring stiffness."},
    {"k", CC_FIELD_REAL, P(k), 1, 0, HUGE_VAL, POS, "nN/um", "Cell-substrate adhesion stiffness."},
    {"K", CC_FIELD_REAL, P(K), 10, 0, HUGE_VAL, POS, "1/min",
     "Attachment rate and detachment prefactor (Eq 4)."},
    {"F_d", CC_FIELD_REAL, P(F_d), 0.75, 0, HUGE_VAL, POS, "nN",
     "Critical detachment force (Eq 4)."},
    {"N_back", CC_FIELD_INT, P(N_back), 8, 1, 1000000, 0, "",
     "Adhesions in the back half, including the back-end one."},
    {"N_front", CC_FIELD_INT, P(N_front), 10, 1, 1000000, 0, "",
     "Adhesions in the front half, including the front-end one."},
};

static const cc_field cell_fields[] = {
    {"count", CC_FIELD_LONG, M(n_cells), 1, 1, 10000000, 0, "",
     "Number of cells; default 1 (or the length of a polarity list)."},
    {"spacing", CC_FIELD_REAL, M(spacing), NAN, 0, HUGE_VAL, POS | CC_FIELD_COMPUTED, "um",
     "Initial midpoint spacing; default 2 L0 + l0."},
    {"polarity", CC_FIELD_SPECIAL, M(polarity), 0, 0, 0, 0, "",
     "random | split | all_left | all_right | [1, -1, ...]."},
};

static const cc_field run_fields[] = {
    {"steps", CC_FIELD_LONG, M(steps), 20000, 0, 1e15, 0, "", "Number of time steps."},
    {"dt", CC_FIELD_REAL, M(dt), 0.01, 0, HUGE_VAL, POS, "min", "Time step."},
    {"seed", CC_FIELD_U64, M(seed), 1, 0, 18446744073709551615.0, 0, "",
     "Seed of the random streams."},
    {"samples", CC_FIELD_LONG, M(samples), 1, 1, 1e9, 0, "", "Independent samples."},
    {"detach_probability", CC_FIELD_SPECIAL, M(probability), 0, 0, 0, 0, "",
     "linear (min(1, k dt), the paper's) | exact (1 - exp(-k dt))."},
    {"integrator", CC_FIELD_SPECIAL, M(integrator), 0, 0, 0, 0, "",
     "held (every rate held over dt at its stage-start value, every event at a stage's end: "
     "the paper's) | midstep (events at mid-step on average: detachment rates integrated along "
     "the step, half a step of exposure for adhesions that change state in it, the floor's "
     "crossing located within the step)."},
};

static const cc_field output_fields[] = {
    {"path", CC_FIELD_SPECIAL, M(output_path), 0, 0, 0, 0, "", "HDF5 output file; default none."},
    {"every", CC_FIELD_LONG, M(record_every), 10, 1, 1e15, 0, "",
     "Record after every this many steps."},
    {"observables", CC_FIELD_SPECIAL, M(observables), 0, 0, 0, 0, "",
     "List of cells, springs, events (default all)."},
    {"compression", CC_FIELD_SPECIAL, M(compression), 0, 0, 0, 0, "",
     "How the recorded datasets are compressed: default | fast (larger files, less time) | none "
     "| a deflate level 1 to 12."},
    {"substrate", CC_FIELD_SPECIAL, M(observables), 0, 0, 0, 0, "",
     "An elastic substrate's records beside the cells: a list of anchors (anchors/: each attached "
     "adhesion's anchor, displacement, force and cell), grid (grid/: the displacement on the grid "
     "below) (default all; none: only the cells' substrate_u and strain_energy)."},
    {"substrate_grid_spacing", CC_FIELD_REAL, M(grid_spacing), CC_GRID_SPACING_DEFAULT, 1e-3, 1e6,
     0, "um",
     "An elastic substrate's recorded grid (grid/x, grid/u, with the cells): the spacing h of its "
     "points x = k h."},
    {"substrate_grid_margin", CC_FIELD_REAL, M(grid_margin), CC_GRID_MARGIN_DEFAULT, 0, 1e6, 0,
     "um", "How far the grid reaches beyond the cluster's outer edges."},
};

#define N(a) (sizeof a / sizeof a[0])

static const char *const polarity_rules[] = {"random", "split", "all_left", "all_right"};
static const char *const probability_forms[] = {"linear", "exact"};
static const char *const integrators[] = {"held", "midstep"};
static const char *const observables[] = {"cells", "springs", "events"};
static const char *const compressions[] = {"default", "fast", "none"};
static const char *const substrate_records[] = {"anchors", "grid"};

static const struct {
    const char *block, *field;
    const char *const *words;
    size_t n;
} field_choices[] = {
    {"cells", "polarity", polarity_rules, N(polarity_rules)},
    {"run", "detach_probability", probability_forms, N(probability_forms)},
    {"run", "integrator", integrators, N(integrators)},
    {"output", "observables", observables, N(observables)},
    {"output", "substrate", substrate_records, N(substrate_records)},
    {"output", "compression", compressions, N(compressions)},
};

const char *const *cc_field_choices(const char *block, const char *field, size_t *n)
{
    for (size_t i = 0; i < N(field_choices); i++)
        if (!strcmp(field_choices[i].block, block) && !strcmp(field_choices[i].field, field)) {
            *n = field_choices[i].n;
            return field_choices[i].words;
        }
    *n = 0;
    return NULL;
}

const cc_block cc_model_blocks[] = {
    {"", top_fields, N(top_fields)},
    {"params", param_fields, N(param_fields)},
    {"cells", cell_fields, N(cell_fields)},
    {"run", run_fields, N(run_fields)},
    {"output", output_fields, N(output_fields)},
};
const size_t cc_model_n_blocks = N(cc_model_blocks);

const cc_block *cc_model_block(const char *name)
{
    for (size_t i = 0; i < cc_model_n_blocks; i++)
        if (strcmp(cc_model_blocks[i].name, name) == 0) return &cc_model_blocks[i];
    return NULL;
}

cc_params cc_model_default_params(void)
{
    cc_params P = {.size = sizeof P};
    for (size_t i = 0; i < N(param_fields); i++)
        cc_field_store(&param_fields[i], &P, param_fields[i].default_value);
    return P;
}

void cc_field_store(const cc_field *f, void *base, double v)
{
    void *at = (char *)base + f->offset;
    switch (f->type) {
    case CC_FIELD_REAL:
        *(double *)at = v;
        break;
    case CC_FIELD_INT:
        *(int *)at = (int)v;
        break;
    case CC_FIELD_LONG:
        *(long *)at = (long)v;
        break;
    case CC_FIELD_U64:
        *(unsigned long long *)at = (unsigned long long)v;
        break;
    case CC_FIELD_SPECIAL:
        break;
    }
}

void cc_param_store(const cc_param_spec *p, void *config, double v)
{
    void *at = (char *)config + p->offset;
    switch (p->type) {
    case CC_PARAM_REAL:
        *(double *)at = v;
        break;
    case CC_PARAM_INT:
        *(long *)at = isnan(v) ? CC_PARAM_UNSET_INT : (long)v;
        break;
    case CC_PARAM_BOOL:
        *(int *)at = !isnan(v) && v != 0;
        break;
    }
}

const cc_field *cc_block_field(const cc_block *b, const char *key)
{
    for (size_t i = 0; b && i < b->n_fields; i++)
        if (strcmp(b->fields[i].name, key) == 0) return &b->fields[i];
    return NULL;
}

const char *cc_param_unit(const char *key)
{
    const cc_field *f = cc_block_field(cc_model_block("params"), key);
    return f ? f->unit : NULL;
}

size_t cc_edit_distance(const char *a, const char *b)
{
    size_t n = strlen(a), m = strlen(b);
    size_t *row = malloc((m + 1) * sizeof *row);
    if (!row) return (size_t)-1;
    for (size_t j = 0; j <= m; j++)
        row[j] = j;
    for (size_t i = 1; i <= n; i++) {
        size_t diag = row[0];
        row[0] = i;
        for (size_t j = 1; j <= m; j++) {
            size_t up = row[j];
            size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            /* A different case only is a cheap mistake. */
            if (cost && (a[i - 1] | 0x20) == (b[j - 1] | 0x20)) cost = 0;
            size_t best = diag + cost;
            if (up + 1 < best) best = up + 1;
            if (row[j - 1] + 1 < best) best = row[j - 1] + 1;
            row[j] = best;
            diag = up;
        }
    }
    size_t d = row[m];
    free(row);
    return d;
}

const char *cc_suggest(const char *key, const char *const *candidates, size_t n)
{
    const char *best = NULL;
    size_t best_d = (size_t)-1;
    for (size_t i = 0; i < n; i++) {
        size_t d = cc_edit_distance(key, candidates[i]);
        if (d < best_d) {
            best_d = d;
            best = candidates[i];
        }
    }
    size_t len = strlen(key);
    size_t limit = len <= 3 ? 1 : len <= 6 ? 2 : 3;
    /* A case-only difference (distance 0 here) is always worth suggesting. */
    return best && best_d <= limit && best_d < len ? best : NULL;
}

const char *cc_key_home(const char *key, const char *block)
{
    for (size_t i = 1; i < cc_model_n_blocks; i++) {
        const cc_block *b = &cc_model_blocks[i];
        if (strcmp(b->name, block) != 0 && cc_block_field(b, key)) return b->name;
    }
    return NULL;
}

static void number_text(char *buf, size_t size, double v)
{
    snprintf(buf, size, "%.15g", v);
}

void cc_range_text(char *buf, size_t size, double min, double max, int min_exclusive,
                   int max_exclusive)
{
    char a[64], b[64];
    number_text(a, sizeof a, min);
    number_text(b, sizeof b, max);
    int has_min = isfinite(min), has_max = isfinite(max);
    if (has_min && has_max)
        snprintf(buf, size, "in %c%s, %s%c", min_exclusive ? '(' : '[', a, b,
                 max_exclusive ? ')' : ']');
    else if (has_min)
        snprintf(buf, size, "%s %s", min_exclusive ? ">" : ">=", a);
    else if (has_max)
        snprintf(buf, size, "%s %s", max_exclusive ? "<" : "<=", b);
    else if (size)
        buf[0] = '\0';
}

static const cc_moved_key moved_keys[] = {
    {"T_div", CC_KIND_DIVISION}, {"k_div", CC_KIND_DIVISION}, {"K_prime", CC_KIND_CIL},
    {"F_CIL", CC_KIND_CIL},      {"k_w", CC_KIND_BOUNDARY},
};

const cc_moved_key *cc_moved_key_find(const char *key)
{
    for (size_t i = 0; i < sizeof moved_keys / sizeof moved_keys[0]; i++)
        if (strcmp(moved_keys[i].key, key) == 0) return &moved_keys[i];
    return NULL;
}

const cc_moved_key *cc_moved_key_at(size_t i)
{
    return i < sizeof moved_keys / sizeof moved_keys[0] ? &moved_keys[i] : NULL;
}
