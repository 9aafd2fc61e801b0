/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The elastic substrate's kept point list (layer.h): the sorted points of
 * the last solve and their stiffness, updated where adhesions let go or
 * joined instead of collected and asked for again. */
#include <float.h>
#include <math.h>

#include "layer_parts.h"
#include "plugin_guard.h"

/* The error for the stiffness entries at point v (kinds.h's ranges). */
static int bad_stiffness(const cc_state *st, const cc_layer_work *w, size_t v, cc_error *err)
{
    return cc_error_set(err,
                        "equilibrium: %s: layer_stiffness gave diag[%zu] = %g, "
                        "off[%zu] = %g: expected a finite positive diagonal and finite "
                        "non-positive off-diagonal (plugin search path: %s)",
                        cc_layer_who(&st->layer), v, w->K_diag[v], v,
                        v + 1 < w->m_now ? w->K_off[v] : 0.0, cc_plugin_guard_search_path());
}

/* kinds.h's ranges: a finite positive diagonal, a finite non-positive
 * off-diagonal. */
static int good_diag(double d)
{
    return d > 0 && d <= DBL_MAX;
}
static int good_off(double o)
{
    return o <= 0 && o >= -DBL_MAX;
}

/* The stiffness entries diag[lo..hi] and off[lo..hi] (those with
 * v + 1 < m) as kinds.h asks for them. */
static int check_stiffness(const cc_state *st, const cc_layer_work *w, size_t lo, size_t hi,
                           cc_error *err)
{
    size_t m = w->m_now;
    for (size_t v = lo; v <= hi; v++)
        if (!good_diag(w->K_diag[v]) || (v + 1 < m && !good_off(w->K_off[v])))
            return bad_stiffness(st, w, v, err);
    return 0;
}

/* Exchange two arrays of the work (the list before and the list after). */
static void swap_doubles(double **a, double **b)
{
    double *t = *a;
    *a = *b;
    *b = t;
}

static void swap_sizes(size_t **a, size_t **b)
{
    size_t *t = *a;
    *a = *b;
    *b = t;
}

/* Remember what the kept list was made from: the cells' ids (a division
 * renumbers the slots; each adhesion's anchor is in adh_anchor). */
static void note_list(const cc_state *st, cc_layer_work *w)
{
    for (size_t j = 0; j < st->n; j++)
        w->list_id[j] = st->id[j];
    w->list_n = st->n;
    w->list_valid = 1;
}

/* Every point from the state, and the plugin's stiffness at all of them. */
int cc_layer_all_points(cc_state *st, cc_layer_work *w, cc_error *err)
{
    if (cc_layer_collect_points(st, w) != 0) return cc_error_set(err, "equilibrium: out of memory");
    cc_layer_stiffness_all(st, w);
    if (check_stiffness(st, w, 0, w->m_now - 1, err) != 0) return -1;
    for (size_t t = 0; t < w->n_adh; t++)
        w->adh_anchor[t] = st->anchor[w->adh[t]];
    note_list(st, w);
    return 0;
}

/* The points of the last solve, updated where adhesions let go and where
 * the pending ones (now placed) joined: the same sorted list, points and
 * stiffness collect_points and the plugin would give, the plugin asked
 * only about the points whose diag or off changed, on windows one point
 * wider (kinds.h: diag[v] depends only on a[v-1], a[v], a[v+1], off[v]
 * only on a[v], a[v+1]), all the windows in one call, one after the
 * other. Returns 1, 0 when the list must be rebuilt (none kept, the cells
 * renumbered, an anchor moved), or -1 with a message. */
int cc_layer_keep_points(cc_state *st, cc_layer_work *w, cc_error *err)
{
    size_t n = st->n, A = st->A;
    if (!w->list_valid || w->list_n != n || w->n_adh == 0) return 0;
    for (size_t j = 0; j < n; j++)
        if (w->list_id[j] != st->id[j]) return 0;
    size_t total = cc_layer_attached_total(st);
    if (cc_layer_reserve(w, n, total) != 0 || cc_layer_reserve_slots(w, n * A) != 0)
        return cc_error_set(err, "equilibrium: out of memory");
    size_t np = w->n_pending, *fresh = w->pending;
    for (size_t q = 0; q < np; q++)
        w->is_pending[fresh[q]] = 1;
    cc_layer_sort_slots(st->anchor, fresh, np);
    /* The points before, aside. One pass over the last list: each adhesion
     * still attached at its anchor (not pending again) is kept, the
     * pending ones (sorted) merged in before it in the order of before():
     * by anchor, ties by slot; the points made as collect_points does,
     * each with its old index when it starts with a kept adhesion at an
     * old point's place (NONE: a new point). */
    swap_doubles(&w->a_old, &w->a_now);
    swap_doubles(&w->K_diag_old, &w->K_diag);
    swap_doubles(&w->K_off_old, &w->K_off);
    const size_t NONE = (size_t)-1;
    const unsigned char *att = st->att, *is_pending = w->is_pending;
    const double *anchor = st->anchor, *a_old = w->a_old, *old_anchor = w->adh_anchor;
    const size_t *old_adh = w->adh, *old_cell = w->adh_cell, *old_point = w->adh_point;
    double *a_now = w->a_now, *new_anchor = w->new_anchor, last = -HUGE_VAL;
    size_t *old_of = w->new_point_old, *new_adh = w->new_adh, *new_cell = w->new_cell,
           *new_point = w->old_of;
    size_t m_old = w->m_now, n_old = w->n_adh, m = 0, q = 0, r = 0;
    double fa = np ? anchor[fresh[0]] : HUGE_VAL; /* the next pending one */
    size_t fs = np ? fresh[0] : NONE;
#define EMIT_PENDING()                                                                             \
    do {                                                                                           \
        if (fa - last > CC_SUBSTRATE_MERGE_DISTANCE) {                                             \
            last = a_now[m] = fa;                                                                  \
            old_of[m++] = NONE;                                                                    \
        }                                                                                          \
        new_adh[r] = fs;                                                                           \
        new_cell[r] = fs / A;                                                                      \
        new_anchor[r] = fa;                                                                        \
        new_point[r++] = m - 1;                                                                    \
        q++;                                                                                       \
        fa = q < np ? anchor[fresh[q]] : HUGE_VAL;                                                 \
        fs = q < np ? fresh[q] : NONE;                                                             \
    } while (0)
    for (size_t t = 0; t < n_old; t++) {
        size_t a = old_adh[t];
        double at = old_anchor[t];
        if (!att[a] || is_pending[a] || anchor[a] != at) continue; /* let go, or moved */
        if (!(at < fa)) /* (NaN-free: fa is an anchor or HUGE_VAL) */
            while (fa < at || (fa == at && fs < a))
                EMIT_PENDING();
        if (at - last > CC_SUBSTRATE_MERGE_DISTANCE) { /* a new point */
            size_t o = old_point[t];
            last = a_now[m] = at;
            old_of[m++] = a_old[o] == at ? o : NONE;
        }
        new_adh[r] = a;
        new_cell[r] = old_cell[t];
        new_anchor[r] = at;
        new_point[r++] = m - 1;
    }
    while (q < np)
        EMIT_PENDING();
#undef EMIT_PENDING
    for (size_t k = 0; k < np; k++)
        w->is_pending[fresh[k]] = 0;
    if (r != total || m == 0) return 0;
    swap_sizes(&w->adh, &w->new_adh);
    swap_sizes(&w->adh_cell, &w->new_cell);
    swap_sizes(&w->adh_point, &w->old_of);
    swap_doubles(&w->adh_anchor, &w->new_anchor);
    w->n_adh = r;
    w->m_now = m;
    /* Point v keeps its old entries (its diag and the off towards its
     * right) when it is an old point o with its old neighbours on both
     * sides: left (point v - 1 is o - 1, or v and o are both first) and
     * right (point v + 1 is o + 1, or both are last); point v's right is
     * point v + 1's left. The others' entries come from windows one point
     * wider than each run of them, touching windows joined (their entries
     * away from the cut ends are the whole list's), listed as win_lo ..
     * win_hi and asked for in one call, one after the other in win_a. */
    const double *K_diag_old = w->K_diag_old, *K_off_old = w->K_off_old;
    double *K_diag = w->K_diag, *K_off = w->K_off, *win_a = w->win_a;
    size_t *win_lo = w->new_adh, *win_hi = w->new_cell; /* scratch now */
    size_t n_win = 0, len = 0;
    int left = old_of[0] == 0;
    for (size_t v = 0; v < m; v++) {
        size_t o = old_of[v];
        int right = o != NONE && (v + 1 < m ? old_of[v + 1] == o + 1 : o + 1 == m_old);
        if (left && right) {
            K_diag[v] = K_diag_old[o];
            if (v + 1 < m) K_off[v] = K_off_old[o];
        } else { /* point v changed: window v - 1 .. v + 1 */
            size_t wl = v ? v - 1 : 0, wh = v + 1 < m ? v + 1 : v;
            if (n_win > 0 && wl <= win_hi[n_win - 1] + 1) {
                win_hi[n_win - 1] = wh;
            } else {
                win_lo[n_win] = wl;
                win_hi[n_win++] = wh;
            }
        }
        left = right;
    }
    for (size_t k = 0; k < n_win; k++)
        for (size_t v = win_lo[k]; v <= win_hi[k]; v++)
            win_a[len++] = a_now[v];
    if (len == 0) {
        note_list(st, w);
        return 1;
    }
    cc_layer_call(&st->layer, CC_LAYER_STIFFNESS);
    st->layer.ops->layer_stiffness(st->layer.instance, len, win_a, w->win_diag, w->win_off);
    cc_plugin_leave();
    const double *win_diag = w->win_diag, *win_off = w->win_off;
    for (size_t k = 0, at = 0; k < n_win; k++) {
        size_t wl = win_lo[k], wh = win_hi[k];
        /* diag inside the window and at the list's own ends; off up to wh */
        size_t dl = wl > 0 ? wl + 1 : wl, dh = wh + 1 < m ? wh - 1 : wh;
        for (size_t v = wl; v <= wh; v++, at++) {
            if (v >= dl && v <= dh) {
                double d = win_diag[at];
                K_diag[v] = d;
                if (!good_diag(d)) return bad_stiffness(st, w, v, err);
            }
            if (v < wh) {
                double o = win_off[at];
                K_off[v] = o;
                if (!good_off(o)) return bad_stiffness(st, w, v, err);
            }
        }
    }
    note_list(st, w);
    return 1;
}
