/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Elimination along x of the cells' and points' system (layer_system.h).
 *
 * The front: the next point (its pivot P, right-hand side bp, and its
 * entries g towards the open cells) and the open cells, a window c0 ..
 * end-1 of cell indices (cells are eliminated in index order, so the
 * lowest open one is always next), their block C and right-hand sides bc,
 * kept in ring buffers indexed by c mod cap_window. Each holds the current
 * values: the original entries plus the updates of every elimination so
 * far. A row's original entries towards later rows are added just before
 * it is eliminated (a point: its cells; a cell: the next cell), the point
 * chain's as the next point takes over. */
#include "layer_system.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define NO_SLOT ((size_t)-1)

void cc_layer_system_free(cc_layer_system *w)
{
    free(w->key);
    free(w->window);
    free(w->bc);
    free(w->g);
    free(w->nonzero);
    free(w->sol);
    free(w->order);
    free(w->fill_begin);
    free(w->fill_unknown);
    free(w->z);
    free(w->fill_l);
    memset(w, 0, sizeof *w);
}

static int grow(void **p, size_t count, size_t size)
{
    void *q = realloc(*p, count * size);
    if (!q) return -1;
    *p = q;
    return 0;
}

static int reserve_unknowns(cc_layer_system *w, size_t unknowns)
{
    if (unknowns + 1 <= w->cap_unknowns) return 0;
    size_t c = 2 * (unknowns + 1);
    if (grow((void **)&w->key, c, sizeof(size_t)) || grow((void **)&w->sol, c, sizeof(double)) ||
        grow((void **)&w->order, c, sizeof(size_t)) ||
        grow((void **)&w->fill_begin, c, sizeof(size_t)) || grow((void **)&w->z, c, sizeof(double)))
        return -1;
    w->cap_unknowns = c;
    return 0;
}

static int reserve_fill(cc_layer_system *w, size_t entries)
{
    if (entries <= w->cap_fill) return 0;
    size_t c = 2 * entries;
    if (grow((void **)&w->fill_unknown, c, sizeof(size_t)) ||
        grow((void **)&w->fill_l, c, sizeof(double)))
        return -1;
    w->cap_fill = c;
    return 0;
}

typedef struct sweep {
    cc_layer_system *w;
    const double *diag, *rhs; /* the cells' original rows */
    size_t m;                 /* points */
    size_t c0, end;           /* the open cells */
    double P, bp;             /* the next point's pivot and right-hand side */
    size_t next_point;        /* the next point's index */
    size_t eliminated;        /* unknowns eliminated so far */
    size_t fill;              /* entries of L so far */
} sweep;

/* Room for a window of `cells` cells: a power of two, the open ones moved
 * to their places in the new ring. */
static int reserve_window(sweep *sw, size_t cells)
{
    cc_layer_system *w = sw->w;
    if (cells <= w->cap_window) return 0;
    size_t c = 8;
    while (c < cells)
        c *= 2;
    double *window = malloc(c * c * sizeof *window);
    double *bc = malloc(c * sizeof *bc), *g = malloc(c * sizeof *g);
    size_t *nz = malloc(c * sizeof *nz);
    if (!window || !bc || !g || !nz) {
        free(window);
        free(bc);
        free(g);
        free(nz);
        return -1;
    }
    size_t old_mask = w->cap_window - 1, mask = c - 1;
    for (size_t p = sw->c0; p < sw->end; p++) {
        for (size_t q = sw->c0; q < sw->end; q++)
            window[(p & mask) * c + (q & mask)] =
                w->window[(p & old_mask) * w->cap_window + (q & old_mask)];
        bc[p & mask] = w->bc[p & old_mask];
        g[p & mask] = w->g[p & old_mask];
    }
    free(w->window);
    free(w->bc);
    free(w->g);
    free(w->nonzero);
    w->window = window;
    w->bc = bc;
    w->g = g;
    w->nonzero = nz;
    w->cap_window = c;
    return 0;
}

/* Open the cells up to `end` (exclusive) with their original rows. */
static int open_cells(sweep *sw, size_t end)
{
    if (end <= sw->end) return 0;
    if (reserve_window(sw, end - sw->c0) != 0) return -1;
    cc_layer_system *w = sw->w;
    size_t cap = w->cap_window, mask = cap - 1;
    double *C = w->window;
    for (; sw->end < end; sw->end++) {
        size_t c = sw->end, i = c & mask;
        for (size_t q = sw->c0; q < c; q++)
            C[i * cap + (q & mask)] = C[(q & mask) * cap + i] = 0;
        C[i * cap + i] = sw->diag[c];
        w->bc[i] = sw->rhs[c];
        w->g[i] = 0;
    }
    return 0;
}

/* Note unknown q eliminated with y/D = z; its entries of L follow. */
static int begin_column(sweep *sw, size_t q, double z)
{
    cc_layer_system *w = sw->w;
    if (reserve_fill(w, sw->fill + (sw->end - sw->c0) + 1) != 0) return -1;
    size_t e = sw->eliminated++;
    w->order[e] = q;
    w->z[e] = z;
    w->fill_begin[e] = sw->fill;
    return 0;
}

static void add_fill(sweep *sw, size_t q, double l)
{
    sw->w->fill_unknown[sw->fill] = q;
    sw->w->fill_l[sw->fill++] = l;
}

/* Eliminate cell c0 (the next point is sw->P when have_point). */
static int eliminate_cell(sweep *sw, const double *off, size_t n, int have_point)
{
    cc_layer_system *w = sw->w;
    size_t j = sw->c0;
    if (open_cells(sw, j + 2 <= n ? j + 2 : n) != 0) return CC_LAYER_SYSTEM_NO_MEMORY;
    size_t cap = w->cap_window, mask = cap - 1, m = sw->m;
    double *C = w->window, *g = w->g, *bc = w->bc;
    size_t i = j & mask;
    double *prow = C + i * cap;
    if (j + 1 < n) {
        size_t k = (j + 1) & mask;
        prow[k] += off[j];
        C[k * cap + i] += off[j];
    }
    double d = prow[i];
    if (!(d > 0 && isfinite(d))) return CC_LAYER_SYSTEM_INDEFINITE;
    double z = bc[i] / d;
    if (begin_column(sw, m + j, z) != 0) return CC_LAYER_SYSTEM_NO_MEMORY;
    double gp = have_point ? g[i] : 0, lp = gp / d;
    if (gp != 0) {
        add_fill(sw, sw->next_point, lp);
        sw->P -= lp * gp;
        sw->bp -= gp * z;
    }
    size_t *nz = w->nonzero, reach = 0;
    for (size_t c = j + 1; c < sw->end; c++)
        if (prow[c & mask] != 0) nz[reach++] = c;
    for (size_t a = 0; a < reach; a++) {
        size_t ci = nz[a] & mask;
        double ac = prow[ci], l = ac / d;
        add_fill(sw, m + nz[a], l);
        bc[ci] -= ac * z;
        g[ci] -= l * gp;
        double *row = C + ci * cap;
        for (size_t b = 0; b < a; b++) {
            size_t cj = nz[b] & mask;
            double t = l * prow[cj];
            row[cj] -= t;
            C[cj * cap + ci] -= t;
        }
        row[ci] -= l * ac;
    }
    g[i] = 0;
    sw->c0++;
    return CC_LAYER_SYSTEM_OK;
}

int cc_layer_system_solve(cc_layer_system *w, size_t n, const double *diag, const double *off,
                          const double *rhs, size_t m, const double *point_diag,
                          const double *point_off, const double *point_rhs, size_t count,
                          const size_t *couple_point, const size_t *couple_cell,
                          const double *couple_value, double *x, double *u)
{
    size_t unknowns = m + n;
    if (reserve_unknowns(w, unknowns) != 0) return CC_LAYER_SYSTEM_NO_MEMORY;
    /* Each cell goes before point key[j]: right after its last point, never
     * before the cell on its left (a cell with no point: right after it). */
    size_t *key = w->key;
    for (size_t j = 0; j < n; j++)
        key[j] = 0;
    for (size_t t = 0; t < count; t++)
        if (couple_point[t] + 1 > key[couple_cell[t]]) key[couple_cell[t]] = couple_point[t] + 1;
    for (size_t j = 1; j < n; j++)
        if (key[j] < key[j - 1]) key[j] = key[j - 1];
    sweep sw = {.w = w, .diag = diag, .rhs = rhs, .m = m};
    if (reserve_window(&sw, 4) != 0) return CC_LAYER_SYSTEM_NO_MEMORY;
    if (m > 0) {
        sw.P = point_diag[0];
        sw.bp = point_rhs[0];
    }
    size_t t = 0;
    for (size_t v = 0; v <= m; v++) {
        sw.next_point = v;
        while (sw.c0 < n && key[sw.c0] == v) {
            int rc = eliminate_cell(&sw, off, n, v < m);
            if (rc != CC_LAYER_SYSTEM_OK) return rc;
        }
        if (v == m) break;
        for (; t < count && couple_point[t] == v; t++) { /* point v's cells */
            size_t c = couple_cell[t];
            if (c >= sw.end && open_cells(&sw, c + 1) != 0) return CC_LAYER_SYSTEM_NO_MEMORY;
            w->g[c & (w->cap_window - 1)] += couple_value[t];
        }
        /* Eliminate point v: the open cells it reaches are updated, and
         * point v + 1 (if any) becomes the next point. */
        double d = sw.P;
        if (!(d > 0 && isfinite(d))) return CC_LAYER_SYSTEM_INDEFINITE;
        if (begin_column(&sw, v, sw.bp / d) != 0) return CC_LAYER_SYSTEM_NO_MEMORY;
        size_t cap = w->cap_window, mask = cap - 1, c0 = sw.c0, end = sw.end, fill = sw.fill;
        double *C = w->window, *g = w->g, *bc = w->bc, *fill_l = w->fill_l;
        size_t *fill_unknown = w->fill_unknown;
        double z = sw.bp / d, koff = v + 1 < m ? point_off[v] : 0, lp = koff / d;
        if (v + 1 < m) {
            fill_unknown[fill] = v + 1;
            fill_l[fill++] = lp;
        }
        for (size_t c = c0; c < end; c++) {
            size_t i = c & mask;
            double gi = g[i];
            if (gi == 0) continue;
            double l = gi / d, *row = C + i * cap;
            fill_unknown[fill] = m + c;
            fill_l[fill++] = l;
            bc[i] -= gi * z;
            for (size_t c2 = c0; c2 < c; c2++) { /* the lower half, mirrored */
                size_t j = c2 & mask;
                double tj = l * g[j];
                row[j] -= tj;
                C[j * cap + i] -= tj;
            }
            row[i] -= l * gi;
        }
        for (size_t c = c0; c < end; c++) /* point v + 1's entries: the fill */
            g[c & mask] *= -lp;
        sw.fill = fill;
        sw.P = v + 1 < m ? point_diag[v + 1] - lp * koff : 0;
        sw.bp = v + 1 < m ? point_rhs[v + 1] - koff * z : 0;
    }
    /* Lᵀ x = z, from the last eliminated back. */
    w->fill_begin[sw.eliminated] = sw.fill;
    double *sol = w->sol;
    for (size_t e = sw.eliminated; e-- > 0;) {
        double v = w->z[e];
        for (size_t k = w->fill_begin[e]; k < w->fill_begin[e + 1]; k++)
            v -= w->fill_l[k] * sol[w->fill_unknown[k]];
        sol[w->order[e]] = v;
    }
    for (size_t v = 0; v < m; v++)
        u[v] = sol[v];
    for (size_t c = 0; c < n; c++)
        x[c] = sol[m + c];
    return CC_LAYER_SYSTEM_OK;
}
