/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The elastic substrate in the equilibrium (layer.h). */
#include "layer.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "layer_parts.h"
#include "plugin_guard.h"

void cc_layer_call(const cc_layer_slot *layer, int op)
{
    if (layer->calls) cc_plugin_enter(&layer->calls[op]);
}

/* "the substrate plugin 'NAME' (PATH)", for messages. */
const char *cc_layer_who(const cc_layer_slot *layer)
{
    return layer->calls && layer->calls[CC_LAYER_STIFFNESS].who
               ? layer->calls[CC_LAYER_STIFFNESS].who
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
    free(w->placed);
    free(w->open_q);
    free(w->new_point_old);
    free(w->a_old);
    free(w->K_diag_old);
    free(w->K_off_old);
    free(w->win_a);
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
    free(w->cell_pL);
    cc_layer_system_free(&w->sys);
    memset(w, 0, sizeof *w);
}

/* Room for n cells and `adhesions` attached adhesions in every array. */
int cc_layer_reserve(cc_layer_work *w, size_t n, size_t adhesions)
{
    size_t need = adhesions + 1;
    if (need > w->cap_adh) {
        size_t c = need * 2;
        double **d[] = {&w->a_now,   &w->u_now,      &w->K_diag,     &w->K_off,     &w->target,
                        &w->guess,   &w->shift,      &w->point,      &w->point_u,   &w->prev_a,
                        &w->prev_g,  &w->couple,     &w->point_diag, &w->point_rhs, &w->adh_anchor,
                        &w->a_old,   &w->K_diag_old, &w->K_off_old,  &w->win_a,     &w->win_diag,
                        &w->win_off, &w->new_anchor, &w->chord,      &w->placed};
        for (size_t i = 0; i < sizeof d / sizeof d[0]; i++) {
            double *q = realloc(*d[i], c * sizeof(double));
            if (!q) return -1;
            *d[i] = q;
        }
        size_t **z[] = {&w->adh,      &w->adh_point, &w->adh_cell,      &w->pending, &w->new_adh,
                        &w->new_cell, &w->old_of,    &w->new_point_old, &w->open_q};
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
        q = realloc(w->cell_pL, c * sizeof(double));
        if (!q) return -1;
        w->cell_pL = q;
        long *id = realloc(w->list_id, c * sizeof(long));
        if (!id) return -1;
        w->list_id = id;
        w->cap_cells = c;
    }
    return 0;
}

/* A flag per adhesion slot, all clear. */
int cc_layer_reserve_slots(cc_layer_work *w, size_t slots)
{
    if (slots <= w->cap_slots) return 0;
    unsigned char *f = calloc(slots * 2, 1);
    if (!f) return -1;
    free(w->is_pending);
    w->is_pending = f;
    w->cap_slots = slots * 2;
    return 0;
}

size_t cc_layer_attached_total(const cc_state *st)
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
void cc_layer_sort_slots(const double *anchor, size_t *slot, size_t n)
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
int cc_layer_collect_points(const cc_state *st, cc_layer_work *w)
{
    size_t n = st->n, A = st->A;
    if (cc_layer_reserve(w, n, cc_layer_attached_total(st)) != 0) return -1;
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
    cc_layer_sort_slots(st->anchor, w->adh, count);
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
    if (w->m_now > 0) {
        memcpy(w->point, w->a_now, w->m_now * sizeof *w->point);
        memcpy(w->point_u, w->u_now, w->m_now * sizeof *w->point_u);
    }
    w->m = w->m_now;
    w->field_valid = 1;
}

/* The field of the state: its points and the displacement there. */
static int rebuild_field(cc_state *st, cc_layer_work *w)
{
    w->list_valid = 0; /* collect_points writes over the kept list */
    if (cc_layer_collect_points(st, w) != 0) return -1;
    u_from_state(st, w);
    keep_field(w);
    return 0;
}

int cc_layer_field(cc_state *st, cc_layer_work *w)
{
    return w->field_valid ? 0 : rebuild_field(st, w);
}

/* The plugin's stiffness at the collected points: K_diag, K_off. */
void cc_layer_stiffness_all(const cc_state *st, cc_layer_work *w)
{
    cc_layer_call(&st->layer, CC_LAYER_STIFFNESS);
    st->layer.ops->layer_stiffness(st->layer.instance, w->m_now, w->a_now, w->K_diag, w->K_off);
    cc_plugin_leave();
}

/* Displacement of the last field at the n places x (0 with no point). */
void cc_layer_field_at(const cc_layer_slot *layer, const cc_layer_work *w, size_t n,
                       const double *x, double *out)
{
    if (w->m == 0) {
        for (size_t q = 0; q < n; q++)
            out[q] = 0;
        return;
    }
    cc_layer_call(layer, CC_LAYER_DISPLACEMENT);
    layer->ops->layer_displacement(layer->instance, w->m, w->point, w->point_u, n, x, out);
    cc_plugin_leave();
}

int cc_layer_solve(cc_state *st, cc_layer_work *w, const double *diag, const double *off,
                   const double *rhs, double *x, cc_error *err)
{
    size_t n = st->n;
    if (cc_layer_field(st, w) != 0) return cc_error_set(err, "equilibrium: out of memory");
    if (cc_layer_place_pending(st, w, err) != 0) return -1;
    int kept = cc_layer_keep_points(st, w, err);
    if (kept < 0) return -1;
    if (!kept && cc_layer_all_points(st, w, err) != 0) return -1;
    size_t m = w->m_now, count = w->n_adh;

    /* The system: the cells' rigid rows with each anchor for its place s,
     * the points' stiffness, and each adhesion's k between its cell and its
     * point with its rest offset a_i - p r_i L_j on both right-hand sides. */
    cc_layer_system *sys = &w->sys;
    if (cc_layer_system_reserve(sys, n, m) != CC_LAYER_SYSTEM_OK)
        return cc_error_set(err, "equilibrium: out of memory");
    /* Per point (the adhesions come sorted by point, each point has one):
     * its diagonal and right-hand side, its first adhesion, its one cell
     * (or several), the sum of its couplings; per cell 1 + its last point
     * (layer_system.h). */
    for (size_t c = 0; c < n; c++) {
        w->cell_rhs[c] = rhs[c];
        w->cell_pL[c] = st->p[c] * st->L[c];
        sys->key[c] = 0;
    }
    const size_t *adh = w->adh, *adh_cell = w->adh_cell, *adh_point = w->adh_point;
    const double *adh_anchor = w->adh_anchor, *k_of = st->k, *r = st->r, *s = st->s;
    const double *K_diag = w->K_diag, *pL = w->cell_pL;
    double *point_diag = w->point_diag, *point_rhs = w->point_rhs, *cell_rhs = w->cell_rhs,
           *couple = w->couple, *point_g = sys->point_g;
    size_t *point_t = sys->point_t, *point_cell = sys->point_cell, *key = sys->key;
    /* A cell's adhesions come mostly one after the other: its k, p L and
     * right-hand side stay in registers while they do (the same sums in
     * the same order). */
    const size_t NONE = (size_t)-1;
    size_t cur = NONE, last = NONE;
    double k = 0, pLc = 0, acc = 0;
    for (size_t t = 0; t < count; t++) {
        size_t a = adh[t], c = adh_cell[t], v = adh_point[t];
        if (c != cur) {
            if (cur != NONE) {
                cell_rhs[cur] = acc;
                key[cur] = last + 1;
            }
            cur = c;
            acc = cell_rhs[c];
            k = k_of[c];
            pLc = pL[c];
        }
        double anchor = adh_anchor[t]; /* st->anchor[a] */
        double rest = anchor - pLc * r[a];
        if (v != last) {
            point_diag[v] = K_diag[v] + k;
            point_rhs[v] = 0 - k * rest;
            point_t[v] = t;
            point_cell[v] = c;
            point_g[v] = -k;
            last = v;
        } else {
            point_diag[v] += k;
            point_rhs[v] -= k * rest;
            if (point_cell[v] != c) point_cell[v] = CC_LAYER_MIXED_CELLS;
            point_g[v] -= k;
        }
        acc -= k * (s[a] - anchor); /* the rigid row used s */
        couple[t] = -k;
    }
    if (cur != NONE) {
        cell_rhs[cur] = acc;
        key[cur] = last + 1;
    }
    int rc = cc_layer_system_solve_points(sys, n, diag, off, w->cell_rhs, m, w->point_diag,
                                          w->K_off, w->point_rhs, count, w->adh_point, w->adh_cell,
                                          w->couple, x, w->u_now);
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
    const size_t *adh = w->adh, *adh_point = w->adh_point;
    const double *u_now = w->u_now, *anchor = st->anchor;
    double *u_of = st->u, *s = st->s;
    for (size_t t = 0, n = w->n_adh; t < n; t++) {
        size_t a = adh[t];
        double u = u_now[adh_point[t]];
        u_of[a] = u;
        s[a] = anchor[a] + u;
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
    cc_layer_field_at(&st->layer, w, n, x, out);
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

const size_t *cc_layer_sorted_slots(const cc_state *st, const cc_layer_work *w, size_t *count)
{
    size_t placed = 0, A = st->A, n = w->n_adh;
    for (size_t j = 0; j < st->n; j++) {
        const unsigned *order = st->order + j * A;
        for (int k = 0; k < st->attached[j]; k++) {
            size_t a = j * A + order[k];
            placed += st->anchor[a] == st->anchor[a];
        }
    }
    if (!w->adh || n != placed) return NULL;
    /* each listed slot attached and placed, strictly in before()'s order
     * (so all distinct): the placed ones, sorted */
    const size_t *adh = w->adh;
    for (size_t t = 0; t < n; t++) {
        size_t a = adh[t];
        if (a >= st->n * A || !st->att[a] || st->anchor[a] != st->anchor[a]) return NULL;
        if (t > 0 && !before(st->anchor, adh[t - 1], a)) return NULL;
    }
    *count = n;
    return adh;
}

int cc_layer_balance(const cc_state *st, double *worst, double *scale)
{
    *worst = *scale = 0;
    cc_layer_work work = {0}, *w = &work;
    if (cc_layer_collect_points(st, w) != 0) {
        cc_layer_work_free(w);
        return -1;
    }
    size_t m = w->m_now;
    if (m == 0) {
        cc_layer_work_free(w);
        return 0;
    }
    u_from_state(st, w); /* every adhesion of a point must carry the same u */
    cc_layer_stiffness_all(st, w);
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
