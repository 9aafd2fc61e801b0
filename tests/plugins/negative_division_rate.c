/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Broken on purpose (the run must stop with its name): a division rate of
 * -1/min for every cell once the run has passed step 10. */
#include <stddef.h>

#include "cellclutch/cellclutch.h"

static void negative_division_rate_rate(void *instance, const cc_cells_view *cells, double *rate)
{
    (void)instance;
    for (size_t j = 0; j < cells->n; ++j)
        rate[j] = cells->step > 10 ? -1.0 : 0.0;
}

static const cc_division_ops negative_division_rate_ops = {.size = sizeof(cc_division_ops),
                                                           .rate = negative_division_rate_rate};

static const cc_plugin_descriptor negative_division_rate_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_DIVISION,
    .name = "negative_division_rate",
    .summary = "Negative division rate after step 10",
    .ops = &negative_division_rate_ops,
};

CC_PLUGIN_EXPORT(&negative_division_rate_descriptor)
