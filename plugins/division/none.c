/* SPDX-License-Identifier: GPL-3.0-or-later */
/* none: cells never divide. The rate operation is NULL, as kinds.h allows,
 * so the host runs no division stage; the plugin keeps no state. */
#include <stddef.h>

#include "cellclutch/cellclutch.h"

static const cc_division_ops none_ops = {
    .size = sizeof(cc_division_ops), .rate = NULL, /* no division stage */
};

static const cc_plugin_descriptor none_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_DIVISION,
    .name = "none",
    .summary = "No division",
    .params = NULL,
    .n_params = 0,
    .config_size = 0,
    .create = NULL,
    .destroy = NULL,
    .ops = &none_ops,
};

CC_PLUGIN_EXPORT(&none_descriptor)
