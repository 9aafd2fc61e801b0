/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A broken test plugin: a shared object without the cc_plugin_entry symbol. */
#include "cellclutch/cellclutch.h"

__attribute__((visibility("default"))) const cc_plugin_descriptor *cc_plugin_entri(unsigned index);
__attribute__((visibility("default"))) const cc_plugin_descriptor *cc_plugin_entri(unsigned index)
{
    (void)index;
    return NULL;
}
