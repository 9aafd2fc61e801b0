/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Pending anchors of the elastic substrate (layer.h): each new adhesion's
 * place on the substrate as the last equilibrium left it. */
#include <math.h>

#include "layer_parts.h"
#include "plugin_guard.h"

/* Most iterations for a pending anchor (place_pending): they settle in
 * about four while the layer's strain |u'| stays well below 1, and not at
 * all when it reaches 1, beyond a linear layer. */
#define PENDING_ITERATIONS 100

/* Give every pending anchor its place: a + u(a) = s on the last field. */
int cc_layer_place_pending(cc_state *st, cc_layer_work *w, cc_error *err)
{
    size_t n = st->n, A = st->A, count = 0;
    if (cc_layer_reserve(w, n, cc_layer_attached_total(st)) != 0)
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
    /* Only the ones still open are evaluated again: the open ones are
     * kept first in guess, target, chord, prev_a, prev_g, each with its
     * index in open_q; a settled one's anchor goes to placed. */
    size_t open = count;
    for (size_t q = 0; q < count; q++) {
        w->open_q[q] = q;
        w->placed[q] = w->guess[q]; /* no field: a = s */
    }
    if (m == 0) open = 0;
    for (int it = 0; it < PENDING_ITERATIONS && open > 0; it++) {
        cc_layer_field_at(&st->layer, w, open, w->guess, w->shift);
        size_t still = 0;
        for (size_t p = 0; p < open; p++) {
            double a = w->guess[p], target = w->target[p], g = a + w->shift[p] - target;
            if (!isfinite(g))
                return cc_error_set(err,
                                    "equilibrium: %s gave a non-finite displacement at x = %g "
                                    "um (plugin search path: %s)",
                                    cc_layer_who(&st->layer), a, cc_plugin_guard_search_path());
            double size = fabs(target), tolerance = 1e-12 * (size > 1 ? size : 1);
            if (!(fabs(g) > tolerance)) { /* settled */
                w->placed[w->open_q[p]] = a;
                continue;
            }
            double next = a - g / w->chord[p]; /* Newton's step on the chord */
            if (it > 0 && g != w->prev_g[p]) {
                double slope = (g - w->prev_g[p]) / (a - w->prev_a[p]);
                if (slope > 0.5 && slope < 2) next = a - g / slope; /* the secant step */
            }
            w->open_q[still] = w->open_q[p];
            w->target[still] = target;
            w->chord[still] = w->chord[p];
            w->prev_a[still] = a;
            w->prev_g[still] = g;
            w->guess[still++] = next;
        }
        open = still;
    }
    if (open > 0)
        return cc_error_set(err,
                            "equilibrium: a new adhesion's anchor did not settle in %d "
                            "iterations: the substrate strains by 1 or more there, beyond a "
                            "linear layer",
                            PENDING_ITERATIONS);
    for (size_t q = 0; q < count; q++) {
        size_t a = w->pending[q];
        st->anchor[a] = w->placed[q];
        st->u[a] = st->s[a] - w->placed[q]; /* s = anchor + u stays the place it was given */
    }
    return 0;
}
