/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Broken on purpose: the entry point itself writes through a null pointer,
 * so the host dies while reading the file's descriptors. */
#include <stddef.h>

#include "cellclutch/cellclutch.h"

__attribute__((visibility("default"))) const cc_plugin_descriptor *cc_plugin_entry(unsigned index);
/* Undefined behaviour on purpose: the sanitizers would report it (and exit). */
__attribute__((visibility("default"), no_sanitize("undefined"))) const cc_plugin_descriptor *
cc_plugin_entry(unsigned index)
{
    volatile int *volatile nowhere = NULL;
    *nowhere = (int)index;
    return NULL;
}
