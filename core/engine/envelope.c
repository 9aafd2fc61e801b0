/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Envelope LDLᵀ (envelope.h), row by row (Crout): for row r and each
 * column c of its envelope, W_rc = A_rc - sum_m W_rm L_cm over the columns
 * m both rows reach, L_rc = W_rc / D_c, and D_r = A_rr - sum_c W_rc L_rc. */
#include "envelope.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int cc_envelope_shape(cc_envelope *e, size_t n, const size_t *first)
{
    if (n > e->cap_rows) {
        size_t cap = n * 2;
        size_t *f = realloc(e->first, cap * sizeof *f);
        if (!f) return -1;
        e->first = f;
        size_t *s = realloc(e->start, cap * sizeof *s);
        if (!s) return -1;
        e->start = s;
        double *d = realloc(e->diag, cap * sizeof *d);
        if (!d) return -1;
        e->diag = d;
        e->cap_rows = cap;
    }
    size_t entries = 0;
    for (size_t r = 0; r < n; r++) {
        e->first[r] = first[r];
        e->start[r] = entries;
        entries += r - first[r];
    }
    if (entries > e->cap_entries) {
        size_t cap = entries * 2;
        double *q = realloc(e->lower, cap * sizeof *q);
        if (!q) return -1;
        e->lower = q;
        e->cap_entries = cap;
    }
    e->n = n;
    if (entries) memset(e->lower, 0, entries * sizeof *e->lower);
    memset(e->diag, 0, n * sizeof *e->diag);
    return 0;
}

int cc_envelope_factor(cc_envelope *e)
{
    for (size_t r = 0; r < e->n; r++) {
        size_t fr = e->first[r];
        double *row = e->lower + e->start[r];
        /* W_rc for the columns of the row's envelope, left to right. */
        for (size_t c = fr; c < r; c++) {
            size_t fc = e->first[c], m0 = fr > fc ? fr : fc;
            const double *row_c = e->lower + e->start[c];
            double w = row[c - fr];
            for (size_t m = m0; m < c; m++)
                w -= row[m - fr] * row_c[m - fc];
            row[c - fr] = w;
        }
        double d = e->diag[r];
        for (size_t c = fr; c < r; c++) {
            double l = row[c - fr] / e->diag[c];
            d -= row[c - fr] * l;
            row[c - fr] = l;
        }
        if (!(d > 0 && isfinite(d))) return -1;
        e->diag[r] = d;
    }
    return 0;
}

void cc_envelope_solve(const cc_envelope *e, double *b)
{
    size_t n = e->n;
    for (size_t r = 0; r < n; r++) { /* L y = b */
        const double *row = e->lower + e->start[r];
        double y = b[r];
        for (size_t c = e->first[r]; c < r; c++)
            y -= row[c - e->first[r]] * b[c];
        b[r] = y;
    }
    for (size_t r = 0; r < n; r++) /* D z = y */
        b[r] /= e->diag[r];
    for (size_t r = n; r-- > 0;) { /* Lᵀ x = z */
        const double *row = e->lower + e->start[r];
        double x = b[r];
        for (size_t c = e->first[r]; c < r; c++)
            b[c] -= row[c - e->first[r]] * x;
    }
}

void cc_envelope_free(cc_envelope *e)
{
    free(e->first);
    free(e->start);
    free(e->lower);
    free(e->diag);
    memset(e, 0, sizeof *e);
}
