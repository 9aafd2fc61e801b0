/* Read-only views of the simulation state handed to plugins. Arrays are
 * indexed by cell position j = 0 .. n-1, left to right. A view is valid only
 * during the call it is passed to; a plugin MUST NOT keep its pointers. */
#ifndef CELLCLUTCH_VIEW_H
#define CELLCLUTCH_VIEW_H

#include <stddef.h>

typedef struct cc_cells_view {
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

#endif
