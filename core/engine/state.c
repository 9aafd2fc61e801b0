/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Allocation and growth of the flat state arrays. */
#include "state.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int cc_state_reserve(cc_state *st, size_t n)
{
    if (n <= st->cap) return 0;
    size_t cap = st->cap ? st->cap : 4;
    while (cap < n)
        cap *= 2;
#define GROW(type, name)                                                                           \
    {                                                                                              \
        type *q = realloc(st->name, cap * sizeof(type));                                           \
        if (!q) return -1;                                                                         \
        st->name = q;                                                                              \
    }
    CC_STATE_CELL_ARRAYS(GROW)
#undef GROW
#define GROW_ADHESIONS(type, name)                                                                 \
    {                                                                                              \
        type *q = realloc(st->name, cap * st->A * sizeof(type));                                   \
        if (!q) return -1;                                                                         \
        st->name = q;                                                                              \
    }
    CC_STATE_ADHESION_ARRAYS(GROW_ADHESIONS)
#undef GROW_ADHESIONS
    st->cap = cap;
    return 0;
}

int cc_state_init(cc_state *st, size_t n, size_t A)
{
    memset(st, 0, sizeof *st);
    st->A = A;
    cc_boundary_shape_free(&st->boundary.shape);
    if (cc_state_reserve(st, n ? n : 1) != 0) {
        cc_state_free(st);
        return -1;
    }
    st->n = n;
    return 0;
}

void cc_state_free(cc_state *st)
{
#define FREE(type, name) free(st->name);
    CC_STATE_CELL_ARRAYS(FREE)
    CC_STATE_ADHESION_ARRAYS(FREE)
#undef FREE
    memset(st, 0, sizeof *st);
}

void cc_state_insert_gap(cc_state *st, size_t j)
{
    size_t tail = st->n - j;
#define SHIFT(type, name) memmove(st->name + j + 1, st->name + j, tail * sizeof(type));
    CC_STATE_CELL_ARRAYS(SHIFT)
#undef SHIFT
    size_t A = st->A;
#define SHIFT_ADHESIONS(type, name)                                                                \
    memmove(st->name + (j + 1) * A, st->name + j * A, tail * A * sizeof(type));
    CC_STATE_ADHESION_ARRAYS(SHIFT_ADHESIONS)
#undef SHIFT_ADHESIONS
    st->n++;
}

void cc_sums_recount(cc_state *st, size_t j)
{
    size_t A = st->A;
    const double *r = st->r + j * A, *s = st->s + j * A;
    const unsigned *order = st->order + j * A;
    double ref = st->x[j], S = 0, R = 0, FS = 0, FR = 0;
    int n = st->attached[j], nf = 0;
    for (int k = 0; k < n; k++) {
        unsigned i = order[k];
        double ds = s[i] - ref;
        S += ds;
        R += r[i];
        if (r[i] > 0) {
            FS += ds;
            FR += r[i];
            nf++;
        }
    }
    st->sum_ref[j] = ref;
    st->sum_s[j] = S;
    st->sum_r[j] = R;
    st->front_s[j] = FS;
    st->front_r[j] = FR;
    st->front_n[j] = nf;
}

void cc_sums_refresh(cc_state *st, size_t j)
{
    size_t A = st->A;
    const unsigned char *att = st->att + j * A;
    unsigned *order = st->order + j * A;
    int n = 0;
    size_t back = A; /* detached slots fill the order from its end */
    for (size_t i = 0; i < A; i++) {
        if (att[i])
            order[n++] = (unsigned)i;
        else
            order[--back] = (unsigned)i;
    }
    st->attached[j] = n;
    cc_sums_recount(st, j);
}

void cc_sums_refresh_all(cc_state *st)
{
    for (size_t j = 0; j < st->n; j++)
        cc_sums_refresh(st, j);
}

void cc_boundary_shape_free(cc_boundary_shape *shape)
{
    *shape = (cc_boundary_shape){.period = NAN,
                                 .closed = 0,
                                 .left = -HUGE_VAL,
                                 .right = HUGE_VAL,
                                 .protrude_left = -HUGE_VAL,
                                 .protrude_right = HUGE_VAL,
                                 .stiffness = 0};
}

cc_cells_view cc_state_view(const cc_state *st, long step, double time, double dt)
{
    cc_cells_view v = {
        .size = sizeof v,
        .n = st->n,
        .step = step,
        .time = time,
        .dt = dt,
        .x = st->x,
        .half_length = st->L,
        .polarity = st->p,
        .tension = st->tension,
        .head_force = st->head_force,
        .traction = st->traction,
        .attached = st->attached,
        .k = st->k,
        .F_d = st->F_d,
        .id = st->id,
    };
    return v;
}
