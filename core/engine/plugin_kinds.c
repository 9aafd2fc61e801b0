/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The table of plugin kinds (core/engine/plugin_kinds.h). */
#include "plugin_kinds.h"

#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "cellclutch/kinds.h"

static const cc_kind_info kinds[CC_KIND_COUNT] = {
    {CC_KIND_SPEED_LOAD, "speed_load",
     "Contraction speed of the half-length from the midpoint tension, f(T) (Eq 1-2).",
     "linear_clutch", CC_SPEED_LOAD_OPS_SIZE_V2_0, sizeof(cc_speed_load_ops), "speed_load.c",
     offsetof(cc_speed_load_ops, speed), "speed", NULL},
    {CC_KIND_CIL, "cil",
     "Contact inhibition of locomotion: the head factor g(F_h) (Eq 6) and the relocation "
     "rate that repolarises colliding cells (Eq 7).",
     "relocate", CC_CIL_OPS_SIZE_V2_0, sizeof(cc_cil_ops), "cil.c", 0, NULL, "none"},
    {CC_KIND_DIVISION, "division", "Which cells divide, at what rate (models/MODEL.md §6 stage 5).",
     "none", CC_DIVISION_OPS_SIZE_V2_0, sizeof(cc_division_ops), "division.c", 0, NULL, "none"},
    {CC_KIND_BOUNDARY, "boundary",
     "What the ends of the cluster meet: walls, a ring, nothing (models/MODEL.md §7).", "free",
     sizeof(cc_boundary_ops), sizeof(cc_boundary_ops), "boundary.c", 0, NULL, "free"},
    {CC_KIND_SUBSTRATE, "substrate",
     "Per-cell adhesion stiffness k and detachment force F_d from the position (models/MODEL.md "
     "§8).",
     "uniform", CC_SUBSTRATE_OPS_SIZE_V2_0, sizeof(cc_substrate_ops), "substrate.c",
     offsetof(cc_substrate_ops, evaluate), "evaluate", "uniform"},
};

const cc_kind_info *cc_kind_info_of(cc_kind kind)
{
    return (int)kind >= 0 && kind < CC_KIND_COUNT ? &kinds[kind] : NULL;
}

const char *cc_kind_list(char *buf, size_t size, const char *sep)
{
    size_t len = 0;
    if (size) buf[0] = '\0';
    for (int k = 0; k < CC_KIND_COUNT && len < size; k++) {
        int n = snprintf(buf + len, size - len, "%s%s", k ? sep : "", kinds[k].name);
        if (n < 0) break;
        len += (size_t)n;
    }
    return buf;
}

const char *cc_kind_name(cc_kind kind)
{
    const cc_kind_info *k = cc_kind_info_of(kind);
    return k ? k->name : NULL;
}

int cc_kind_from_name(const char *name)
{
    for (int k = 0; name && k < CC_KIND_COUNT; k++)
        if (strcmp(name, cc_kind_info_of((cc_kind)k)->name) == 0) return k;
    return -1;
}
