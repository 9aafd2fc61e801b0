/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Broken on purpose: a constructor that calls exit(0) while the host opens
 * the file, before any of its plugin code is asked for. */
#include <stddef.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

__attribute__((constructor)) static void load_exit_on_load(void)
{
    exit(0);
}

static const cc_plugin_descriptor load_exit_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SPEED_LOAD,
    .name = "load_exit",
    .summary = "Exits when loaded",
    .ops = NULL,
};

CC_PLUGIN_EXPORT(&load_exit_descriptor)
