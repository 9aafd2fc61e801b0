/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Read-only views of the simulation state handed to plugins. Arrays are
 * indexed by cell position j = 0 .. n-1, left to right. A view is valid only
 * during the call it is passed to; a plugin MUST NOT keep its pointers.
 * ABI 2: the view starts with its size; fields are only appended, and a
 * plugin reads a field only when `size` covers it. */
#ifndef CELLCLUTCH_VIEW_H
#define CELLCLUTCH_VIEW_H

#include <stddef.h>

typedef struct cc_cells_view {
    size_t size;               /* sizeof(cc_cells_view) as the host was built */
    size_t n;                  /* number of cells */
    long step;                 /* current step, counting from 0 */
    double time;               /* time at the start of the current step, min */
    double dt;                 /* time step, min */
    const double *x;           /* midpoints, µm */
    const double *half_length; /* L_j, µm */
    const int *polarity;       /* +1 front on the right, -1 front on the left */
    const double *tension;     /* midpoint tension T_j (Eq 5), nN, > 0 tensile */
    const double *head_force;  /* F_h,j (Eq 6), nN, > 0 pulls the front forward */
    const double *traction;    /* sum of adhesion forces on the cell, nN */
    const int *attached;       /* number of attached adhesions */
    const double *k;           /* cell-substrate stiffness where the cell is */
    const double *F_d;         /* detachment force where the cell is */
    const long *id;            /* stable cell ids */
} cc_cells_view;

/* The size of the first ABI-2 view. */
#define CC_CELLS_VIEW_SIZE_V2_0 (offsetof(cc_cells_view, id) + sizeof(const long *))

#endif
