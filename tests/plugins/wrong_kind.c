/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A test plugin of kind cil, used where a speed_load plugin is expected. */
#include <stddef.h>

#include "cellclutch/cellclutch.h"

static const cc_cil_ops wrong_kind_ops = {.size = sizeof(cc_cil_ops)};

static const cc_plugin_descriptor wrong_kind_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_CIL,
    .name = "wrong_kind",
    .summary = "A cil plugin without CIL.",
    .ops = &wrong_kind_ops,
};

CC_PLUGIN_EXPORT(&wrong_kind_descriptor)
