/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The elastic substrate's linear system (layer.h), solved exactly.
 *
 * Unknowns: n cells and m substrate points. The cells' rows couple each
 * cell to the next (diag, off: the rigid system of equilibrium.c), the
 * points' rows each point to the next (point_diag, point_off), and a list
 * of couplings, sorted by point, joins a cell and a point (entries of one
 * pair add up: a cell with several adhesions on one point).
 *
 * Order: the points along x, each cell right after the last point it is
 * coupled to and never before the cell on its left. Eliminated in that
 * order (LDLᵀ, no pivoting: the system is symmetric positive definite),
 * the rows still open at any moment are the next point and the cells that
 * reach over it: a small dense front, updated in O(f²) for f open cells.
 * Along a cluster whose cells' anchors overlap their neighbours' only a
 * little, f is almost always 1 (the points of one cell go through a tight
 * loop) and a solve costs O(couplings). */
#ifndef CC_LAYER_SYSTEM_H
#define CC_LAYER_SYSTEM_H

#include <stddef.h>

typedef struct cc_layer_system {
    size_t cap_points, cap_cells, cap_window, cap_fill;
    size_t *key;    /* per cell: the point it goes before (m: after all) */
    double *window; /* the open cells' block, cap_window x cap_window (a ring) */
    double *bc, *g; /* the open cells' right-hand sides and entries towards the next point */
    /* The columns of L and y/D of the eliminated rows. Point v: z, its
     * entry towards point v + 1 (lp), and those towards the cells
     * first .. first + count - 1 at fill_l[fill ..]. Cell j: z, its entry
     * towards point key[j] (lp; none when key[j] = m), and those towards
     * the cells j + 1 .. j + count at fill_l[fill ..]. */
    double *point_z, *point_lp, *cell_z, *cell_lp, *fill_l;
    size_t *point_first, *point_count, *point_fill, *cell_count, *cell_fill;
    /* Per point: the one cell it couples to (or none, or several: the
     * general step), the sum of its couplings, its first coupling; the
     * entry towards the one open cell of a point eliminated beside it
     * alone (point_l), and the points eliminated in the general step,
     * in order (general, n_general of them). */
    size_t *point_cell, *point_t, *general;
    double *point_g, *point_l;
    size_t n_general;
} cc_layer_system;

enum { CC_LAYER_SYSTEM_OK = 0, CC_LAYER_SYSTEM_NO_MEMORY = -1, CC_LAYER_SYSTEM_INDEFINITE = -2 };

/* Solve for the cells' x[0..n-1] and the points' u[0..m-1]. The
 * couplings: `count` entries, couple_point non-decreasing, each < m, each
 * couple_cell < n. Returns CC_LAYER_SYSTEM_OK, _NO_MEMORY, or _INDEFINITE
 * when a pivot is not positive and finite. */
int cc_layer_system_solve(cc_layer_system *w, size_t n, const double *diag, const double *off,
                          const double *rhs, size_t m, const double *point_diag,
                          const double *point_off, const double *point_rhs, size_t count,
                          const size_t *couple_point, const size_t *couple_cell,
                          const double *couple_value, double *x, double *u);

/* The same, with the couplings also given per point: after
 * cc_layer_system_reserve(w, n, m), the caller has set, for every point v,
 * point_t[v] (its first coupling), point_cell[v] (the one cell it couples
 * to, CC_LAYER_NO_CELL or CC_LAYER_MIXED_CELLS), point_g[v] (the sum of its
 * couplings, in their order), and for every cell j key[j] (1 + its last
 * point, 0 with none). */
#define CC_LAYER_NO_CELL     ((size_t)-1)
#define CC_LAYER_MIXED_CELLS ((size_t)-2)
int cc_layer_system_reserve(cc_layer_system *w, size_t n, size_t m);
int cc_layer_system_solve_points(cc_layer_system *w, size_t n, const double *diag,
                                 const double *off, const double *rhs, size_t m,
                                 const double *point_diag, const double *point_off,
                                 const double *point_rhs, size_t count, const size_t *couple_point,
                                 const size_t *couple_cell, const double *couple_value, double *x,
                                 double *u);

void cc_layer_system_free(cc_layer_system *w);

#endif
