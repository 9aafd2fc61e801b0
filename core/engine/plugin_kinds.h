/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The one table of plugin kinds: every place of the host that spells out a
 * kind's name, what it decides, its default plugin, the smallest operation
 * table it accepts or its template reads it from here. It is also the only
 * place of the host where a plugin's name appears (the default of each
 * kind); tests/cli/host_names_no_plugin.sh checks that. */
#ifndef CC_PLUGIN_KINDS_H
#define CC_PLUGIN_KINDS_H

#include <stddef.h>

#include "cellclutch/plugin.h"

typedef struct cc_kind_info {
    cc_kind kind;
    const char *name;           /* the key under `mechanisms:` and the plugin folder */
    const char *decides;        /* one line: what a plugin of this kind decides */
    const char *default_plugin; /* the paper's mechanism, used when a model names none */
    size_t min_ops_size;        /* the smallest operation table accepted (CC_*_OPS_SIZE_V2_0) */
    size_t ops_size;            /* the host's own table size; shorter tables are filled to it */
    const char *template_file;  /* core/cli/plugin_templates/FILE, for `new-plugin` */
    size_t required_op;         /* offset of the operation every plugin of the kind must
                                   give (0: none is required) */
    const char *required_op_name;
    const char *off_plugin; /* what switches the mechanism off (run --ablate); NULL: nothing */
} cc_kind_info;

/* The entry of `kind`; NULL when out of range. */
const cc_kind_info *cc_kind_info_of(cc_kind kind);

/* "speed_load, cil, division, boundary, substrate" (joined with `sep`) into
 * buf; returns buf. */
const char *cc_kind_list(char *buf, size_t size, const char *sep);

/* The kind's name ("speed_load", "cil", ...); NULL when out of range. */
const char *cc_kind_name(cc_kind kind);
/* The kind of a name; -1 when unknown. */
int cc_kind_from_name(const char *name);

#endif
