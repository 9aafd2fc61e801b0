/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the CIL plugins built on Eq 7 share (relocate, flip_one): the
 * parameters K' and F_CIL, an instance holding them with the model's F_hs,
 * the head factor of Eq 6 and the pair rate K' exp(|t|/F_CIL) of Eq 7. The
 * plugins differ only in what the host does with the rate (kinds.h:
 * relocation_rate or flip_rate). A header of this folder's plugins, like
 * boundary/wall_pair.h: each plugin still builds into one shared object. */
#ifndef CC_EQ7_LAW_H
#define CC_EQ7_LAW_H

#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

typedef struct eq7_config {
    double K_prime; /* prefactor K', 1/min */
    double F_CIL;   /* force scale, nN */
} eq7_config;

/* The two parameter specs, with each plugin's help texts. */
#define EQ7_PARAMS(K_prime_help, F_CIL_help)                                                       \
    {                                                                                              \
        {                                                                                          \
            .name = "K_prime",                                                                     \
            .type = CC_PARAM_REAL,                                                                 \
            .offset = offsetof(eq7_config, K_prime),                                               \
            .default_value = 1.0,                                                                  \
            .min = 0.0,                                                                            \
            .max = HUGE_VAL,                                                                       \
            .unit = "1/min",                                                                       \
            .help = K_prime_help,                                                                  \
        },                                                                                         \
            {                                                                                      \
                .name = "F_CIL",                                                                   \
                .type = CC_PARAM_REAL,                                                             \
                .offset = offsetof(eq7_config, F_CIL),                                             \
                .default_value = 1.5,                                                              \
                .min = 0.0,                                                                        \
                .max = HUGE_VAL,                                                                   \
                .flags = CC_PARAM_MIN_EXCLUSIVE,                                                   \
                .unit = "nN",                                                                      \
                .help = F_CIL_help,                                                                \
            },                                                                                     \
    }

typedef struct eq7_instance {
    double F_hs, K_prime, F_CIL;
} eq7_instance;

/* The instance of a filled config; NULL with a message in err. */
static inline eq7_instance *eq7_create(const void *config, const cc_params *model, cc_error *err)
{
    const eq7_config *cfg = config;
    if (!(cfg->F_CIL > 0)) {
        cc_error_set(err, "F_CIL must be > 0 (got %g)", cfg->F_CIL);
        return NULL;
    }
    eq7_instance *self = malloc(sizeof *self);
    if (!self) {
        cc_error_set(err, "out of memory");
        return NULL;
    }
    *self = (eq7_instance){.F_hs = model->F_hs, .K_prime = cfg->K_prime, .F_CIL = cfg->F_CIL};
    return self;
}

static inline void eq7_destroy(void *instance)
{
    free(instance);
}

/* Eq 6 for every cell. */
static inline void eq7_head_factor(void *instance, size_t n, const double *head_force, double *g)
{
    const eq7_instance *self = instance;
    for (size_t j = 0; j < n; ++j)
        g[j] = cc_law_head_factor(head_force[j], self->F_hs);
}

/* Eq 7 for every head-to-head pair. */
static inline void eq7_pair_rate(void *instance, size_t n_pairs, const double *compression,
                                 double *rate)
{
    const eq7_instance *self = instance;
    for (size_t q = 0; q < n_pairs; ++q)
        rate[q] = cc_law_cil_rate(compression[q], self->K_prime, self->F_CIL);
}

#endif
