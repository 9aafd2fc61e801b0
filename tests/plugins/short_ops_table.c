/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A broken test plugin: its speed_load table ends before `speed`, smaller
 * than the ABI 2.0 minimum (CC_SPEED_LOAD_OPS_SIZE_V2_0). */
#include <stddef.h>

#include "cellclutch/cellclutch.h"

static const cc_speed_load_ops short_ops_table_ops = {.size = offsetof(cc_speed_load_ops, speed)};

static const cc_plugin_descriptor short_ops_table_descriptor = {
    .size = sizeof(cc_plugin_descriptor),
    .abi_major = CC_ABI_MAJOR,
    .kind = CC_KIND_SPEED_LOAD,
    .name = "short_ops_table",
    .summary = "Operation table below the minimum.",
    .ops = &short_ops_table_ops,
};

CC_PLUGIN_EXPORT(&short_ops_table_descriptor)
