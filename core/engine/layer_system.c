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

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void cc_layer_system_free(cc_layer_system *w)
{
    free(w->key);
    free(w->window);
    free(w->bc);
    free(w->g);
    free(w->point_z);
    free(w->point_lp);
    free(w->cell_z);
    free(w->cell_lp);
    free(w->fill_l);
    free(w->point_first);
    free(w->point_count);
    free(w->point_fill);
    free(w->cell_count);
    free(w->cell_fill);
    free(w->point_cell);
    free(w->point_t);
    free(w->general);
    free(w->point_g);
    free(w->point_l);
    memset(w, 0, sizeof *w);
}

static int grow(void **p, size_t count, size_t size)
{
    void *q = realloc(*p, count * size);
    if (!q) return -1;
    *p = q;
    return 0;
}

static int reserve(cc_layer_system *w, size_t n, size_t m)
{
    if (m > w->cap_points) {
        size_t c = 2 * m;
        if (grow((void **)&w->point_z, c, sizeof(double)) ||
            grow((void **)&w->point_lp, c, sizeof(double)) ||
            grow((void **)&w->point_first, c, sizeof(size_t)) ||
            grow((void **)&w->point_count, c, sizeof(size_t)) ||
            grow((void **)&w->point_fill, c, sizeof(size_t)) ||
            grow((void **)&w->point_cell, c, sizeof(size_t)) ||
            grow((void **)&w->point_t, c, sizeof(size_t)) ||
            grow((void **)&w->general, c, sizeof(size_t)) ||
            grow((void **)&w->point_g, c, sizeof(double)) ||
            grow((void **)&w->point_l, c, sizeof(double)))
            return -1;
        w->cap_points = c;
    }
    if (n + 1 > w->cap_cells) {
        size_t c = 2 * (n + 1);
        if (grow((void **)&w->key, c, sizeof(size_t)) ||
            grow((void **)&w->cell_z, c, sizeof(double)) ||
            grow((void **)&w->cell_lp, c, sizeof(double)) ||
            grow((void **)&w->cell_count, c, sizeof(size_t)) ||
            grow((void **)&w->cell_fill, c, sizeof(size_t)))
            return -1;
        w->cap_cells = c;
    }
    return 0;
}

static int reserve_fill(cc_layer_system *w, size_t entries)
{
    if (entries <= w->cap_fill) return 0;
    size_t c = 2 * entries;
    if (grow((void **)&w->fill_l, c, sizeof(double))) return -1;
    w->cap_fill = c;
    return 0;
}

/* The sweep's state: the open cells c0 .. end-1, the next point's pivot P
 * and right-hand side bp, and the entries of L so far. */
typedef struct sweep {
    cc_layer_system *w;
    const double *diag, *rhs; /* the cells' original rows */
    size_t c0, end;
    double P, bp;
    size_t fill;
} sweep;

/* A pivot D > 0 and finite. */
static int good_pivot(double d)
{
    return d > 0 && d <= DBL_MAX;
}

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
    if (!window || !bc || !g) {
        free(window);
        free(bc);
        free(g);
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
    w->window = window;
    w->bc = bc;
    w->g = g;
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

/* Eliminate cell c0, with the next point v (P, g) when v < m. */
static int eliminate_cell(sweep *sw, const double *off, size_t n, size_t m, size_t v)
{
    cc_layer_system *w = sw->w;
    size_t j = sw->c0;
    if (open_cells(sw, j + 2 <= n ? j + 2 : n) != 0) return CC_LAYER_SYSTEM_NO_MEMORY;
    if (reserve_fill(w, sw->fill + (sw->end - j)) != 0) return CC_LAYER_SYSTEM_NO_MEMORY;
    size_t cap = w->cap_window, mask = cap - 1, end = sw->end, fill = sw->fill;
    double *C = w->window, *g = w->g, *bc = w->bc, *fill_l = w->fill_l;
    size_t i = j & mask;
    double *prow = C + i * cap;
    if (j + 1 < n) {
        size_t k = (j + 1) & mask;
        prow[k] += off[j];
        C[k * cap + i] += off[j];
    }
    double d = prow[i];
    if (!good_pivot(d)) return CC_LAYER_SYSTEM_INDEFINITE;
    double z = bc[i] / d, gp = v < m ? g[i] : 0, lp = gp / d;
    w->cell_z[j] = z;
    w->cell_lp[j] = lp;
    w->cell_fill[j] = fill;
    w->cell_count[j] = end - j - 1;
    sw->P -= lp * gp;
    sw->bp -= gp * z;
    for (size_t c = j + 1; c < end; c++) {
        size_t ci = c & mask;
        double ac = prow[ci], l = ac / d;
        fill_l[fill++] = l;
        if (ac == 0) continue;
        bc[ci] -= ac * z;
        g[ci] -= l * gp;
        double *row = C + ci * cap;
        for (size_t c2 = j + 1; c2 < c; c2++) { /* the lower half, mirrored */
            size_t cj = c2 & mask;
            double t = l * prow[cj];
            row[cj] -= t;
            C[cj * cap + ci] -= t;
        }
        row[ci] -= l * ac;
    }
    g[i] = 0;
    sw->fill = fill;
    sw->c0++;
    return CC_LAYER_SYSTEM_OK;
}

/* The common path's state: the next point's pivot and right-hand side,
 * the open cell's pivot, right-hand side and entry towards the next point,
 * and where it stopped. */
typedef struct common_step {
    double P, bp, Cd, bc, g;
    size_t v;
} common_step;

/* One open cell c0, and the points from v on (never the last: its
 * point_cell says so) that couple to it alone, straight through with the
 * entries in registers; each point keeps z, its entry towards the next
 * point (lp) and towards the cell (l). Stops at the first other point;
 * 1 when a pivot is not positive and finite, else 0. */
static int common_path(common_step *run, size_t v, size_t c0, const size_t *point_cell,
                       const double *point_g, const double *point_diag, const double *point_off,
                       const double *point_rhs, double *pz, double *plp, double *pl)
{
    double P = run->P, bp = run->bp, Cd = run->Cd, bc = run->bc, g = run->g;
    int bad = 0;
    do {
        g += point_g[v];
        if (!good_pivot(P)) {
            bad = 1;
            break;
        }
        double inv = 1 / P, z = bp * inv, koff = point_off[v], lp = koff * inv, l = g * inv;
        pz[v] = z;
        plp[v] = lp;
        pl[v] = l;
        bc -= g * z;
        Cd -= l * g;
        g = -lp * g;
        P = point_diag[v + 1] - lp * koff;
        bp = point_rhs[v + 1] - koff * z;
        v++;
    } while (point_cell[v] == c0);
    *run = (common_step){.P = P, .bp = bp, .Cd = Cd, .bc = bc, .g = g, .v = v};
    return bad;
}

int cc_layer_system_reserve(cc_layer_system *w, size_t n, size_t m)
{
    return reserve(w, n, m) == 0 ? CC_LAYER_SYSTEM_OK : CC_LAYER_SYSTEM_NO_MEMORY;
}

int cc_layer_system_solve(cc_layer_system *w, size_t n, const double *diag, const double *off,
                          const double *rhs, size_t m, const double *point_diag,
                          const double *point_off, const double *point_rhs, size_t count,
                          const size_t *couple_point, const size_t *couple_cell,
                          const double *couple_value, double *x, double *u)
{
    if (reserve(w, n, m) != 0) return CC_LAYER_SYSTEM_NO_MEMORY;
    size_t *key = w->key, *point_cell = w->point_cell, *point_t = w->point_t;
    double *point_g = w->point_g;
    for (size_t j = 0; j < n; j++)
        key[j] = 0;
    size_t last = (size_t)-1; /* the point of the coupling before */
    for (size_t t = 0; t < count; t++) {
        size_t v = couple_point[t], c = couple_cell[t];
        if (v != last) { /* point v's first coupling */
            for (size_t e = last + 1; e < v; e++)
                point_cell[e] = CC_LAYER_NO_CELL; /* the points in between couple to none */
            point_t[v] = t;
            point_cell[v] = c;
            point_g[v] = couple_value[t];
            last = v;
        } else {
            if (point_cell[v] != c) point_cell[v] = CC_LAYER_MIXED_CELLS;
            point_g[v] += couple_value[t];
        }
        key[c] = v + 1;
    }
    for (size_t e = last + 1; e < m; e++)
        point_cell[e] = CC_LAYER_NO_CELL;
    return cc_layer_system_solve_points(w, n, diag, off, rhs, m, point_diag, point_off, point_rhs,
                                        count, couple_point, couple_cell, couple_value, x, u);
}

int cc_layer_system_solve_points(cc_layer_system *w, size_t n, const double *diag,
                                 const double *off, const double *rhs, size_t m,
                                 const double *point_diag, const double *point_off,
                                 const double *point_rhs, size_t count, const size_t *couple_point,
                                 const size_t *couple_cell, const double *couple_value, double *x,
                                 double *u)
{
    /* Each cell goes before point key[j]: right after its last point, never
     * before the cell on its left (a cell with no point: right after it). */
    size_t *key = w->key, *point_cell = w->point_cell, *point_t = w->point_t;
    const double *point_g = w->point_g;
    if (m > 0) point_cell[m - 1] = CC_LAYER_MIXED_CELLS; /* the last point: the general step */
    for (size_t j = 1; j < n; j++)
        if (key[j] < key[j - 1]) key[j] = key[j - 1];
    key[n] = m + 1; /* a sentinel: no cell goes after point m */
    sweep sw = {.w = w, .diag = diag, .rhs = rhs};
    if (reserve_window(&sw, 4) != 0) return CC_LAYER_SYSTEM_NO_MEMORY;
    /* The sweep's hot state in locals, written back to sw around the rare
     * steps that open or eliminate cells. */
    size_t c0 = 0, end = 0, fill = 0, n_general = 0;
    size_t cap = w->cap_window, mask = cap - 1;
    double *C = w->window, *g = w->g, *bc = w->bc, *fill_l = w->fill_l;
    double *pz = w->point_z, *plp = w->point_lp, *pl = w->point_l;
    double P = m ? point_diag[0] : 0, bp = m ? point_rhs[0] : 0;
#define SYNC_OUT() (sw.c0 = c0, sw.end = end, sw.fill = fill, sw.P = P, sw.bp = bp)
#define SYNC_IN()                                                                                  \
    (c0 = sw.c0, end = sw.end, fill = sw.fill, P = sw.P, bp = sw.bp, cap = w->cap_window,          \
     mask = cap - 1, C = w->window, g = w->g, bc = w->bc, fill_l = w->fill_l)
    for (size_t v = 0; v <= m; v++) {
        while (key[c0] == v) {
            size_t j = c0;
            if (end == j || end > j + 2 || j + 1 >= n ||
                fill + 1 > w->cap_fill) { /* the general step */
                SYNC_OUT();
                int rc = eliminate_cell(&sw, off, n, m, v);
                if (rc != CC_LAYER_SYSTEM_OK) return rc;
                SYNC_IN();
                continue;
            }
            /* Cell j with at most cell j + 1 open after it (opened here
             * when it is not): eliminate_cell's arithmetic, written out. */
            size_t i = j & mask, k = (j + 1) & mask;
            if (end == j + 1) {
                C[k * cap + i] = C[i * cap + k] = 0;
                C[k * cap + k] = diag[j + 1];
                bc[k] = rhs[j + 1];
                g[k] = 0;
                end = j + 2;
            }
            C[i * cap + k] += off[j];
            C[k * cap + i] += off[j];
            double d = C[i * cap + i];
            if (!good_pivot(d)) return CC_LAYER_SYSTEM_INDEFINITE;
            double z = bc[i] / d, gp = v < m ? g[i] : 0, lp = gp / d;
            w->cell_z[j] = z;
            w->cell_lp[j] = lp;
            w->cell_fill[j] = fill;
            w->cell_count[j] = 1;
            P -= lp * gp;
            bp -= gp * z;
            double ac = C[i * cap + k], l = ac / d;
            fill_l[fill++] = l;
            if (ac != 0) {
                bc[k] -= ac * z;
                g[k] -= l * gp;
                C[k * cap + k] -= l * ac;
            }
            g[i] = 0;
            c0++;
        }
        if (v == m) break;
        if (end - c0 == 1 && point_cell[v] == c0) {
            /* the common path: one open cell, points of it alone */
            size_t i = c0 & mask;
            common_step run = {.P = P, .bp = bp, .Cd = C[i * cap + i], .bc = bc[i], .g = g[i]};
            int bad = common_path(&run, v, c0, point_cell, point_g, point_diag, point_off,
                                  point_rhs, pz, plp, pl);
            v = run.v;
            P = run.P;
            bp = run.bp;
            C[i * cap + i] = run.Cd;
            bc[i] = run.bc;
            g[i] = run.g;
            if (bad) return CC_LAYER_SYSTEM_INDEFINITE;
            v--;
            continue;
        }
        for (size_t t = point_t[v]; t < count && couple_point[t] == v; t++) { /* point v's cells */
            size_t c = couple_cell[t];
            if (c >= end) {
                SYNC_OUT();
                if (open_cells(&sw, c + 1) != 0) return CC_LAYER_SYSTEM_NO_MEMORY;
                SYNC_IN();
            }
            g[c & mask] += couple_value[t];
        }
        /* Eliminate point v: the open cells it reaches are updated, and
         * point v + 1 (if any) becomes the next point. */
        if (fill + (end - c0) > w->cap_fill) {
            if (reserve_fill(w, fill + (end - c0)) != 0) return CC_LAYER_SYSTEM_NO_MEMORY;
            fill_l = w->fill_l;
        }
        if (!good_pivot(P)) return CC_LAYER_SYSTEM_INDEFINITE;
        int next = v + 1 < m;
        double inv = 1 / P, z = bp * inv, koff = next ? point_off[v] : 0, lp = koff * inv;
        pz[v] = z;
        plp[v] = lp;
        w->point_first[v] = c0;
        w->point_count[v] = end - c0;
        w->point_fill[v] = fill;
        w->general[n_general++] = v;
        for (size_t c = c0; c < end; c++) {
            size_t i = c & mask;
            double gi = g[i], l = gi * inv;
            fill_l[fill++] = l;
            if (gi == 0) continue;
            double *row = C + i * cap;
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
        P = next ? point_diag[v + 1] - lp * koff : 0;
        bp = next ? point_rhs[v + 1] - koff * z : 0;
    }
#undef SYNC_OUT
#undef SYNC_IN
    w->n_general = n_general;
    /* Lᵀ x = z in the reverse order: cell j - 1 after the points before
     * which it was eliminated, key[j - 1] .. on. Each point of the common
     * path reaches only the lowest cell not yet eliminated at it, j. */
    const size_t *general = w->general;
    size_t q = n_general, hi = m; /* the points hi .. m - 1 are done */
    size_t next_general = q ? general[q - 1] : (size_t)-1;
    double un = 0; /* u[hi]; the last point's entry towards it is 0 */
    for (size_t j = n + 1; j-- > 0;) {
        size_t lo = j ? key[j - 1] : 0;
        if (lo > hi) lo = hi;
        double xj = j < n ? x[j] : 0;
        for (size_t v = hi; v-- > lo;) {
            double val = pz[v] - plp[v] * un;
            if (v == next_general) {
                q--;
                next_general = q ? general[q - 1] : (size_t)-1;
                const double *l = fill_l + w->point_fill[v], *xs = x + w->point_first[v];
                for (size_t k = 0, kn = w->point_count[v]; k < kn; k++)
                    val -= l[k] * xs[k];
            } else {
                val -= pl[v] * xj;
            }
            u[v] = un = val;
        }
        hi = lo;
        if (j == 0) break;
        size_t c = j - 1;
        double val = w->cell_z[c];
        if (lo < m) val -= w->cell_lp[c] * u[lo];
        const double *l = fill_l + w->cell_fill[c], *xs = x + c + 1;
        for (size_t k = 0, kn = w->cell_count[c]; k < kn; k++)
            val -= l[k] * xs[k];
        x[c] = val;
    }
    return CC_LAYER_SYSTEM_OK;
}
