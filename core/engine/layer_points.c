/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The elastic substrate's kept point list (layer.h): the sorted points of
 * the last solve and their stiffness, updated where adhesions let go or
 * joined instead of collected and asked for again. */
#include <float.h>
#include <math.h>

#include "layer_parts.h"
#include "plugin_guard.h"

/* The stiffness entries diag[lo..hi] and off[lo..hi] (those with
 * v + 1 < m) as kinds.h asks for them. */
static int check_stiffness(const cc_state *st, const cc_layer_work *w, size_t lo, size_t hi,
                           cc_error *err)
{
    size_t m = w->m_now;
    const double *K_diag = w->K_diag, *K_off = w->K_off;
    for (size_t v = lo; v <= hi; v++)
        if (!(K_diag[v] > 0 && K_diag[v] <= DBL_MAX) ||
            (v + 1 < m && !(K_off[v] <= 0 && K_off[v] >= -DBL_MAX)))
            return cc_error_set(err,
                                "equilibrium: %s: layer_stiffness gave diag[%zu] = %g, "
                                "off[%zu] = %g: expected a finite positive diagonal and finite "
                                "non-positive off-diagonal (plugin search path: %s)",
                                cc_layer_who(&st->layer), v, w->K_diag[v], v,
                                v + 1 < m ? w->K_off[v] : 0.0, cc_plugin_guard_search_path());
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
 * only on a[v], a[v+1]). Returns 1, 0 when the list must be rebuilt (none
 * kept, the cells renumbered, an anchor moved), or -1 with a message. */
int cc_layer_keep_points(cc_state *st, cc_layer_work *w, cc_error *err)
{
    size_t n = st->n, A = st->A;
    if (!w->list_valid || w->list_n != n || w->n_adh == 0) return 0;
    for (size_t j = 0; j < n; j++)
        if (w->list_id[j] != st->id[j]) return 0;
    size_t total = cc_layer_attached_total(st);
    if (cc_layer_reserve(w, n, total) != 0 || cc_layer_reserve_slots(w, n * A) != 0)
        return cc_error_set(err, "equilibrium: out of memory");
    /* the pending ones (placed now), sorted; the kept ones stay in order,
     * each with its anchor and its old point */
    size_t np = w->n_pending, *fresh = w->pending;
    for (size_t q = 0; q < np; q++)
        w->is_pending[fresh[q]] = 1;
    cc_layer_sort_slots(st->anchor, fresh, np);
    size_t kept = 0;
    const unsigned char *att = st->att, *is_pending = w->is_pending;
    const double *anchor = st->anchor;
    for (size_t t = 0; t < w->n_adh; t++) {
        size_t a = w->adh[t];
        double at = w->adh_anchor[t];
        if (att[a] && !is_pending[a] && anchor[a] == at) {
            w->adh[kept] = a;
            w->adh_cell[kept] = w->adh_cell[t];
            w->adh_anchor[kept] = at;
            w->old_of[kept++] = w->adh_point[t]; /* scratch: the kept one's old point */
        }
    }
    for (size_t q = 0; q < np; q++)
        w->is_pending[fresh[q]] = 0;
    if (kept + np != total) return 0;
    /* The points before, aside; merge the kept and the pending ones into
     * the new list, making the points as collect_points does, each with
     * its old index when it starts with a kept adhesion at an old point's
     * place (NONE: a new point). */
    swap_doubles(&w->a_old, &w->a_now);
    swap_doubles(&w->K_diag_old, &w->K_diag);
    swap_doubles(&w->K_off_old, &w->K_off);
    const size_t NONE = (size_t)-1;
    size_t m_old = w->m_now, m = 0, t = 0, q = 0, r = 0;
    const size_t *old_point_of_kept = w->old_of, *kept_adh = w->adh, *kept_cell = w->adh_cell;
    const double *kept_anchor = w->adh_anchor, *a_old = w->a_old;
    double *a_now = w->a_now, *new_anchor = w->new_anchor, last = -HUGE_VAL;
    size_t *old_of = w->new_point_old, *new_adh = w->new_adh, *new_cell = w->new_cell;
    size_t *adh_point = w->adh_point;
    for (;; q++) {
        /* the next pending one (none: past every kept one), and the kept
         * ones before it in the order of before(): by anchor, ties by slot */
        double fa = q < np ? anchor[fresh[q]] : HUGE_VAL;
        size_t fs = q < np ? fresh[q] : (size_t)-1;
        for (; t < kept; t++) {
            double at = kept_anchor[t];
            size_t a = kept_adh[t];
            if (!(at < fa || (at == fa && a < fs))) break;
            if (at - last > CC_SUBSTRATE_MERGE_DISTANCE) { /* a new point */
                size_t o = old_point_of_kept[t];
                last = a_now[m] = at;
                old_of[m++] = a_old[o] == at ? o : NONE;
            }
            new_adh[r] = a;
            new_cell[r] = kept_cell[t];
            new_anchor[r] = at;
            adh_point[r++] = m - 1;
        }
        if (q == np) break;
        if (fa - last > CC_SUBSTRATE_MERGE_DISTANCE) {
            last = a_now[m] = fa;
            old_of[m++] = NONE;
        }
        new_adh[r] = fs;
        new_cell[r] = fs / A;
        new_anchor[r] = fa;
        adh_point[r++] = m - 1;
    }
    swap_sizes(&w->adh, &w->new_adh);
    swap_sizes(&w->adh_cell, &w->new_cell);
    swap_doubles(&w->adh_anchor, &w->new_anchor);
    w->n_adh = r;
    w->m_now = m;
    /* kept entries from the old stiffness (a point whose neighbours are
     * its old ones keeps its diag and the off towards its right); the
     * changed ones from windows, which cover every changed off too */
    /* Point v keeps its old entries when it is an old point o with its
     * old neighbours on both sides: left (point v - 1 is o - 1, or v and o
     * are both first) and right (point v + 1 is o + 1, or both are last);
     * point v's right is point v + 1's left. */
    const double *K_diag_old = w->K_diag_old, *K_off_old = w->K_off_old;
    double *K_diag = w->K_diag, *K_off = w->K_off;
    size_t v = 0;
    int left = old_of[0] == 0;
    while (v < m) {
        size_t o = old_of[v];
        int right = o != NONE && (v + 1 < m ? old_of[v + 1] == o + 1 : o + 1 == m_old);
        if (left && right) {
            K_diag[v] = K_diag_old[o];
            if (v + 1 < m) K_off[v] = K_off_old[o];
            v++;
            continue;
        }
        size_t lo = v;
        for (;;) { /* the run of changed diagonals lo..v-1 */
            left = right;
            if (++v == m) break;
            o = old_of[v];
            right = o != NONE && (v + 1 < m ? old_of[v + 1] == o + 1 : o + 1 == m_old);
            if (left && right) break;
        }
        size_t hi = v - 1, wl = lo ? lo - 1 : 0, wh = hi + 1 < m ? hi + 1 : hi;
        size_t width = wh - wl + 1;
        cc_layer_call(&st->layer, CC_LAYER_STIFFNESS);
        st->layer.ops->layer_stiffness(st->layer.instance, width, w->a_now + wl, w->win_diag,
                                       w->win_off);
        cc_plugin_leave();
        for (size_t k = lo; k <= hi; k++)
            w->K_diag[k] = w->win_diag[k - wl];
        for (size_t k = wl; k < wh; k++)
            w->K_off[k] = w->win_off[k - wl];
        if (check_stiffness(st, w, lo, hi, err) != 0) return -1;
        if (wl < lo && check_stiffness(st, w, wl, wl, err) != 0) return -1; /* its off */
    }
    note_list(st, w);
    return 1;
}
