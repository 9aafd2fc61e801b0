/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A broken test plugin: its descriptor claims fewer bytes than this ABI needs. */
#include <stddef.h>

#include "cellclutch/cellclutch.h"

static const cc_speed_load_ops small_descriptor_ops = {.size = sizeof(cc_speed_load_ops)};

static const cc_plugin_descriptor small_descriptor_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = 16,
    .kind = CC_KIND_SPEED_LOAD,
    .name = "small_descriptor",
    .summary = "Too small.",
    .ops = &small_descriptor_ops,
};

CC_PLUGIN_EXPORT(&small_descriptor_descriptor)
