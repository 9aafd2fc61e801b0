/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A cil test plugin whose table is truncated to the ABI 2.0 minimum
 * (CC_CIL_OPS_SIZE_V2_0): it ends after relocation_rate, before the
 * appended flip_rate, and says so in `size`. The host must load it, fill
 * flip_rate with NULL, relocate adhesions, and never read past the table.
 * The relocation is certain (a huge rate), head stopping as Eq 6. */
#include <stddef.h>

#include "cellclutch/cellclutch.h"

typedef struct cil_v1_ops {
    size_t size;
    void (*head_factor)(void *instance, size_t n, const double *head_force, double *g);
    void (*relocation_rate)(void *instance, size_t n_pairs, const double *compression,
                            double *rate);
} cil_v1_ops;

static void cil_v1_head_factor(void *instance, size_t n, const double *head_force, double *g)
{
    (void)instance;
    for (size_t j = 0; j < n; j++)
        g[j] = head_force[j] >= 0 ? 1.0 : head_force[j] > -1.5 ? 1.0 + head_force[j] / 1.5 : 0.0;
}

static void cil_v1_rate(void *instance, size_t n_pairs, const double *compression, double *rate)
{
    (void)instance;
    (void)compression;
    for (size_t q = 0; q < n_pairs; q++)
        rate[q] = 1e6;
}

static const cil_v1_ops cil_v1_table_ops = {
    .size = sizeof(cil_v1_ops),
    .head_factor = cil_v1_head_factor,
    .relocation_rate = cil_v1_rate,
};

_Static_assert(sizeof(cil_v1_ops) == CC_CIL_OPS_SIZE_V2_0, "the ABI 2.0 minimum cil table");

static const cc_plugin_descriptor cil_v1_table_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_CIL,
    .name = "cil_v1_table",
    .summary = "Test cil plugin with the minimum ABI 2.0 table.",
    .ops = &cil_v1_table_ops,
};

CC_PLUGIN_EXPORT(&cil_v1_table_descriptor)
