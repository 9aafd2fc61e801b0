/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The elastic substrate in the equilibrium (layer.h). */
#include "layer.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "plugin_guard.h"

enum { STIFFNESS, DISPLACEMENT };

/* Most iterations for a pending anchor (place_pending): they settle in
 * about four while the layer's strain |u'| stays well below 1, and not at
 * all when it reaches 1, beyond a linear layer. */
#define PENDING_ITERATIONS 100

static void call(const cc_layer_slot *layer, int op)
{
    if (layer->calls) cc_plugin_enter(&layer->calls[op]);
}

/* "the substrate plugin 'NAME' (PATH)", for messages. */
static const char *plugin_who(const cc_layer_slot *layer)
{
    return layer->calls && layer->calls[STIFFNESS].who ? layer->calls[STIFFNESS].who
                                                       : "the substrate plugin";
}

void cc_layer_work_free(cc_layer_work *w)
{
    if (!w) return;
    free(w->point);
    free(w->point_u);
    free(w->a_now);
    free(w->u_now);
    free(w->K_diag);
    free(w->K_off);
    free(w->adh);
    free(w->adh_point);
    free(w->adh_cell);
    free(w->pending);
    free(w->target);
    free(w->guess);
    free(w->shift);
    free(w->prev_a);
    free(w->prev_g);
    free(w->adh_anchor);
    free(w->new_anchor);
    free(w->chord);
    free(w->new_point_old);
    free(w->a_old);
    free(w->K_diag_old);
    free(w->K_off_old);
    free(w->win_diag);
    free(w->win_off);
    free(w->new_adh);
    free(w->new_cell);
    free(w->old_of);
    free(w->is_pending);
    free(w->list_id);
    free(w->point_diag);
    free(w->point_rhs);
    free(w->couple);
    free(w->cell_rhs);
    cc_layer_system_free(&w->sys);
    memset(w, 0, sizeof *w);
}

/* Room for n cells and `adhesions` attached adhesions in every array. */
static int reserve(cc_layer_work *w, size_t n, size_t adhesions)
{
    size_t need = adhesions + 1;
    if (need > w->cap_adh) {
        size_t c = need * 2;
        double **d[] = {&w->a_now,      &w->u_now,     &w->K_diag,     &w->K_off,
                        &w->target,     &w->guess,     &w->shift,      &w->point,
                        &w->point_u,    &w->prev_a,    &w->prev_g,     &w->couple,
                        &w->point_diag, &w->point_rhs, &w->adh_anchor, &w->a_old,
                        &w->K_diag_old, &w->K_off_old, &w->win_diag,   &w->win_off,
                        &w->new_anchor, &w->chord};
        for (size_t i = 0; i < sizeof d / sizeof d[0]; i++) {
            double *q = realloc(*d[i], c * sizeof(double));
            if (!q) return -1;
            *d[i] = q;
        }
        size_t **z[] = {&w->adh,     &w->adh_point, &w->adh_cell, &w->pending,
                        &w->new_adh, &w->new_cell,  &w->old_of,   &w->new_point_old};
        for (size_t i = 0; i < sizeof z / sizeof z[0]; i++) {
            size_t *q = realloc(*z[i], c * sizeof(size_t));
            if (!q) return -1;
            *z[i] = q;
        }
        w->cap_adh = c;
    }
    if (n + 1 > w->cap_cells) {
        size_t c = (n + 1) * 2;
        double *q = realloc(w->cell_rhs, c * sizeof(double));
        if (!q) return -1;
        w->cell_rhs = q;
        long *id = realloc(w->list_id, c * sizeof(long));
        if (!id) return -1;
        w->list_id = id;
        w->cap_cells = c;
    }
    return 0;
}

/* A flag per adhesion slot, all clear. */
static int reserve_slots(cc_layer_work *w, size_t slots)
{
    if (slots <= w->cap_slots) return 0;
    unsigned char *f = calloc(slots * 2, 1);
    if (!f) return -1;
    free(w->is_pending);
    w->is_pending = f;
    w->cap_slots = slots * 2;
    return 0;
}

static size_t attached_total(const cc_state *st)
{
    size_t total = 0;
    for (size_t j = 0; j < st->n; j++)
        total += (size_t)st->attached[j];
    return total;
}

/* Sort adhesion slots by anchor, ties by slot: a total order, so that the
 * field rebuilt from a restored state is the one the run had. */
static int before(const double *anchor, size_t a, size_t b)
{
    return anchor[a] < anchor[b] || (anchor[a] == anchor[b] && a < b);
}

/* Insertion sort: the cells come left to right with their anchors nearly
 * sorted, and neighbours' anchors overlap only a little, so the cost is
 * the count plus the few inversions, O(n) in practice. */
static void sort_slots(const double *anchor, size_t *slot, size_t n)
{
    for (size_t i = 1; i < n; i++) {
        size_t v = slot[i], k = i;
        while (k > 0 && before(anchor, v, slot[k - 1])) {
            slot[k] = slot[k - 1];
            k--;
        }
        slot[k] = v;
    }
}

/* The attached adhesions with an anchor, sorted, and their points (merged
 * within CC_SUBSTRATE_MERGE_DISTANCE): w->adh, w->adh_point, w->a_now,
 * w->m_now. */
static int collect_points(const cc_state *st, cc_layer_work *w)
{
    size_t n = st->n, A = st->A;
    if (reserve(w, n, attached_total(st)) != 0) return -1;
    size_t count = 0;
    /* A cell's slots were placed in the order of their ratios, so in slot
     * order (or its reverse) its anchors come nearly sorted. */
    for (size_t j = 0; j < n; j++) {
        const unsigned char *att = st->att + j * A;
        const double *anchor = st->anchor + j * A;
        size_t begin = count;
        for (size_t i = 0; i < A; i++)
            if (att[i] && anchor[i] == anchor[i]) w->adh[count++] = j * A + i;
        if (count - begin > 1 && st->anchor[w->adh[begin]] > st->anchor[w->adh[count - 1]])
            for (size_t lo = begin, hi = count - 1; lo < hi; lo++, hi--) {
                size_t t = w->adh[lo];
                w->adh[lo] = w->adh[hi];
                w->adh[hi] = t;
            }
    }
    w->n_adh = count;
    sort_slots(st->anchor, w->adh, count);
    /* Each adhesion's cell, slot / A, without a division per adhesion. */
    double inv_A = 1.0 / (double)A;
    for (size_t t = 0; t < count; t++) {
        size_t slot = w->adh[t], c = (size_t)((double)slot * inv_A);
        if (c * A > slot)
            c--;
        else if ((c + 1) * A <= slot)
            c++;
        w->adh_cell[t] = c;
    }
    size_t m = 0;
    for (size_t t = 0; t < count; t++) {
        double a = st->anchor[w->adh[t]];
        if (m == 0 || a - w->a_now[m - 1] > CC_SUBSTRATE_MERGE_DISTANCE) w->a_now[m++] = a;
        w->adh_point[t] = m - 1;
    }
    w->m_now = m;
    return 0;
}

/* u_now at each collected point from the state: its first adhesion's u. */
static void u_from_state(const cc_state *st, cc_layer_work *w)
{
    for (size_t t = w->n_adh; t-- > 0;)
        w->u_now[w->adh_point[t]] = st->u[w->adh[t]];
}

/* The collected points and u_now become the field new adhesions are placed on. */
static void keep_field(cc_layer_work *w)
{
    for (size_t v = 0; v < w->m_now; v++) {
        w->point[v] = w->a_now[v];
        w->point_u[v] = w->u_now[v];
    }
    w->m = w->m_now;
    w->field_valid = 1;
}

/* The field of the state: its points and the displacement there. */
static int rebuild_field(cc_state *st, cc_layer_work *w)
{
    w->list_valid = 0; /* collect_points writes over the kept list */
    if (collect_points(st, w) != 0) return -1;
    u_from_state(st, w);
    keep_field(w);
    return 0;
}

int cc_layer_field(cc_state *st, cc_layer_work *w)
{
    return w->field_valid ? 0 : rebuild_field(st, w);
}

/* The plugin's stiffness at the collected points: K_diag, K_off. */
static void stiffness(const cc_state *st, cc_layer_work *w)
{
    call(&st->layer, STIFFNESS);
    st->layer.ops->layer_stiffness(st->layer.instance, w->m_now, w->a_now, w->K_diag, w->K_off);
    cc_plugin_leave();
}

/* Displacement of the last field at the n places x (0 with no point). */
static void field_at(const cc_layer_slot *layer, const cc_layer_work *w, size_t n, const double *x,
                     double *out)
{
    if (w->m == 0) {
        for (size_t q = 0; q < n; q++)
            out[q] = 0;
        return;
    }
    call(layer, DISPLACEMENT);
    layer->ops->layer_displacement(layer->instance, w->m, w->point, w->point_u, n, x, out);
    cc_plugin_leave();
}

/* Give every pending anchor its place: a + u(a) = s on the last field. */
static int place_pending(cc_state *st, cc_layer_work *w, cc_error *err)
{
    size_t n = st->n, A = st->A, count = 0;
    if (reserve(w, n, attached_total(st)) != 0)
        return cc_error_set(err, "equilibrium: out of memory");
    for (size_t j = 0; j < n; j++) {
        const unsigned *order = st->order + j * A;
        for (int k = 0; k < st->attached[j]; k++) {
            size_t a = j * A + order[k];
            if (st->anchor[a] != st->anchor[a]) w->pending[count++] = a;
        }
    }
    w->n_pending = count;
    if (count == 0) return 0;
    /* Solve g(a) = a + u(a) - s = 0 for each. The first guess takes the
     * field as straight between the two points of the last field around s
     * (chord slope c): a_0 solves a + u(a) = s on that chord; the first
     * step is Newton's with slope 1 + c, then secant steps. Beyond the outer
     * points, a_0 = s and fixed-point first step. They settle in about
     * three evaluations of the field (fixed-point steps alone shrink the
     * error only by |u'| each). */
    const double *pa = w->point, *pu = w->point_u;
    size_t m = w->m;
    for (size_t q = 0; q < count; q++) {
        double place = st->s[w->pending[q]], guess = place, slope = 1;
        size_t lo = 0, hi = m; /* the first point right of place */
        while (lo < hi) {
            size_t mid = lo + (hi - lo) / 2;
            if (pa[mid] > place)
                hi = mid;
            else
                lo = mid + 1;
        }
        if (lo > 0 && lo < m) {
            double c = (pu[lo] - pu[lo - 1]) / (pa[lo] - pa[lo - 1]);
            if (c > -0.5 && c < 1) {
                guess = (place - pu[lo - 1] + c * pa[lo - 1]) / (1 + c);
                slope = 1 + c;
            }
        }
        w->target[q] = place;
        w->guess[q] = guess;
        w->chord[q] = slope;
    }
    int settled = m == 0;
    for (int it = 0; it < PENDING_ITERATIONS && !settled; it++) {
        field_at(&st->layer, w, count, w->guess, w->shift);
        settled = 1;
        for (size_t q = 0; q < count; q++) {
            double a = w->guess[q], g = a + w->shift[q] - w->target[q];
            if (!isfinite(g))
                return cc_error_set(err,
                                    "equilibrium: %s gave a non-finite displacement at x = %g "
                                    "um (plugin search path: %s)",
                                    plugin_who(&st->layer), a, cc_plugin_guard_search_path());
            double size = fabs(w->target[q]), tolerance = 1e-12 * (size > 1 ? size : 1);
            double next = a - g / w->chord[q]; /* Newton's step on the chord */
            if (it > 0 && g != w->prev_g[q]) {
                double slope = (g - w->prev_g[q]) / (a - w->prev_a[q]);
                if (slope > 0.5 && slope < 2) next = a - g / slope; /* the secant step */
            }
            if (fabs(g) > tolerance) settled = 0;
            w->prev_a[q] = a;
            w->prev_g[q] = g;
            w->guess[q] = fabs(g) > tolerance ? next : a;
        }
    }
    if (!settled)
        return cc_error_set(err,
                            "equilibrium: a new adhesion's anchor did not settle in %d "
                            "iterations: the substrate strains by 1 or more there, beyond a "
                            "linear layer",
                            PENDING_ITERATIONS);
    for (size_t q = 0; q < count; q++) {
        size_t a = w->pending[q];
        st->anchor[a] = w->guess[q];
        st->u[a] = w->target[q] - w->guess[q]; /* s = anchor + u stays the place it was given */
    }
    return 0;
}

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
                                plugin_who(&st->layer), v, w->K_diag[v], v,
                                v + 1 < m ? w->K_off[v] : 0.0, cc_plugin_guard_search_path());
    return 0;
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
static int all_points(cc_state *st, cc_layer_work *w, cc_error *err)
{
    if (collect_points(st, w) != 0) return cc_error_set(err, "equilibrium: out of memory");
    stiffness(st, w);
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
static int keep_points(cc_state *st, cc_layer_work *w, cc_error *err)
{
    size_t n = st->n, A = st->A;
    if (!w->list_valid || w->list_n != n || w->n_adh == 0) return 0;
    for (size_t j = 0; j < n; j++)
        if (w->list_id[j] != st->id[j]) return 0;
    size_t total = attached_total(st);
    if (reserve(w, n, total) != 0 || reserve_slots(w, n * A) != 0)
        return cc_error_set(err, "equilibrium: out of memory");
    /* the pending ones (placed now), sorted; the kept ones stay in order,
     * each with its anchor and its old point */
    size_t np = w->n_pending, *fresh = w->pending;
    for (size_t q = 0; q < np; q++)
        w->is_pending[fresh[q]] = 1;
    sort_slots(st->anchor, fresh, np);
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
    double *d = w->a_old;
    w->a_old = w->a_now;
    w->a_now = d;
    d = w->K_diag_old;
    w->K_diag_old = w->K_diag;
    w->K_diag = d;
    d = w->K_off_old;
    w->K_off_old = w->K_off;
    w->K_off = d;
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
    size_t *swap = w->adh;
    w->adh = w->new_adh;
    w->new_adh = swap;
    swap = w->adh_cell;
    w->adh_cell = w->new_cell;
    w->new_cell = swap;
    d = w->adh_anchor;
    w->adh_anchor = w->new_anchor;
    w->new_anchor = d;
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
        call(&st->layer, STIFFNESS);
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

int cc_layer_solve(cc_state *st, cc_layer_work *w, const double *diag, const double *off,
                   const double *rhs, double *x, cc_error *err)
{
    size_t n = st->n;
    if (cc_layer_field(st, w) != 0) return cc_error_set(err, "equilibrium: out of memory");
    if (place_pending(st, w, err) != 0) return -1;
    int kept = keep_points(st, w, err);
    if (kept < 0) return -1;
    if (!kept && all_points(st, w, err) != 0) return -1;
    size_t m = w->m_now, count = w->n_adh;

    /* The system: the cells' rigid rows with each anchor for its place s,
     * the points' stiffness, and each adhesion's k between its cell and its
     * point with its rest offset a_i - p r_i L_j on both right-hand sides. */
    for (size_t c = 0; c < n; c++)
        w->cell_rhs[c] = rhs[c];
    for (size_t v = 0; v < m; v++) {
        w->point_diag[v] = w->K_diag[v];
        w->point_rhs[v] = 0;
    }
    const size_t *adh = w->adh, *adh_cell = w->adh_cell, *adh_point = w->adh_point;
    const double *adh_anchor = w->adh_anchor, *k_of = st->k, *L = st->L, *r = st->r, *s = st->s;
    const int *p = st->p;
    double *point_diag = w->point_diag, *point_rhs = w->point_rhs, *cell_rhs = w->cell_rhs,
           *couple = w->couple;
    for (size_t t = 0; t < count; t++) {
        size_t a = adh[t], c = adh_cell[t], v = adh_point[t];
        double k = k_of[c], anchor = adh_anchor[t]; /* st->anchor[a] */
        double rest = anchor - p[c] * L[c] * r[a];
        point_diag[v] += k;
        point_rhs[v] -= k * rest;
        cell_rhs[c] -= k * (s[a] - anchor); /* the rigid row used s */
        couple[t] = -k;
    }
    int rc = cc_layer_system_solve(&w->sys, n, diag, off, w->cell_rhs, m, w->point_diag, w->K_off,
                                   w->point_rhs, count, w->adh_point, w->adh_cell, w->couple, x,
                                   w->u_now);
    if (rc == CC_LAYER_SYSTEM_NO_MEMORY) return cc_error_set(err, "equilibrium: out of memory");
    if (rc != CC_LAYER_SYSTEM_OK)
        return cc_error_set(err,
                            "equilibrium: the system of %zu cells and %zu substrate points "
                            "is not positive definite",
                            n, m);
    return 0;
}

void cc_layer_accept(cc_state *st, cc_layer_work *w)
{
    for (size_t t = 0; t < w->n_adh; t++) {
        size_t a = w->adh[t];
        double u = w->u_now[w->adh_point[t]];
        st->u[a] = u;
        st->s[a] = st->anchor[a] + u;
    }
    keep_field(w);
    for (size_t j = 0; j < st->n; j++)
        cc_sums_recount(st, j);
}

void cc_layer_at_rest(cc_layer_work *w)
{
    w->m = 0;
    w->list_valid = 0;
    w->field_valid = 1;
}

void cc_layer_forget_field(cc_layer_work *w)
{
    w->field_valid = 0;
    w->list_valid = 0;
}

int cc_layer_displacement_at(cc_state *st, cc_layer_work *w, size_t n, const double *x, double *out)
{
    if (cc_layer_field(st, w) != 0) return -1;
    field_at(&st->layer, w, n, x, out);
    return 0;
}

int cc_layer_cell_columns(cc_state *st, cc_layer_work *w, double *substrate_u,
                          double *strain_energy)
{
    size_t n = st->n, A = st->A;
    if (cc_layer_displacement_at(st, w, n, st->x, substrate_u) != 0) return -1;
    for (size_t j = 0; j < n; j++) {
        const unsigned *order = st->order + j * A;
        double energy = 0;
        for (int k = 0; k < st->attached[j]; k++) {
            size_t a = j * A + order[k];
            if (st->anchor[a] != st->anchor[a]) continue; /* pending: no force */
            energy -= 0.5 * st->u[a] * cc_adhesion_force(st, j, a);
        }
        strain_energy[j] = energy;
    }
    return 0;
}

int cc_layer_balance(const cc_state *st, double *worst, double *scale)
{
    *worst = *scale = 0;
    cc_layer_work work = {0}, *w = &work;
    if (collect_points(st, w) != 0) {
        cc_layer_work_free(w);
        return -1;
    }
    size_t m = w->m_now;
    if (m == 0) {
        cc_layer_work_free(w);
        return 0;
    }
    u_from_state(st, w); /* every adhesion of a point must carry the same u */
    stiffness(st, w);
    double *net = w->guess, *big = w->shift; /* scratch */
    for (size_t v = 0; v < m; v++) {
        double terms[3] = {w->K_diag[v] * w->u_now[v], v ? w->K_off[v - 1] * w->u_now[v - 1] : 0,
                           v + 1 < m ? w->K_off[v] * w->u_now[v + 1] : 0};
        net[v] = terms[0] + terms[1] + terms[2];
        big[v] = fmax(fabs(terms[0]), fmax(fabs(terms[1]), fabs(terms[2])));
    }
    for (size_t t = 0; t < w->n_adh; t++) {
        size_t a = w->adh[t], j = w->adh_cell[t], v = w->adh_point[t];
        double f = cc_adhesion_force(st, j, a);
        net[v] += f;
        big[v] = fmax(big[v], fabs(f));
        double mismatch = fabs(st->u[a] - w->u_now[v]) + fabs(st->s[a] - st->anchor[a] - st->u[a]);
        if (mismatch * st->k[j] > *worst) *worst = mismatch * st->k[j];
    }
    for (size_t v = 0; v < m; v++) {
        if (fabs(net[v]) > *worst) *worst = fabs(net[v]);
        if (big[v] > *scale) *scale = big[v];
    }
    cc_layer_work_free(w);
    return 0;
}
