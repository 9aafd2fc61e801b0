/* Broken on purpose: the entry point itself writes through a null pointer,
 * so the host dies while reading the file's descriptors. */
#include <stddef.h>

#include "cellclutch/cellclutch.h"

__attribute__((visibility("default"))) const cc_plugin_descriptor *cc_plugin_entry(unsigned index);
__attribute__((visibility("default"))) const cc_plugin_descriptor *cc_plugin_entry(unsigned index)
{
    volatile int *volatile nowhere = NULL;
    *nowhere = (int)index;
    return NULL;
}
