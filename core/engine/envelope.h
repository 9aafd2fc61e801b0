/* SPDX-License-Identifier: GPL-3.0-or-later */
/* An exact LDLᵀ solve of a sparse symmetric positive definite system
 * stored by its envelope: row r keeps its entries from column first[r] up
 * to the diagonal, and fill stays inside the envelope. The work of a row is
 * the overlap of its envelope with those of the rows it meets, so an
 * ordering in which each row reaches back only a little costs O(entries):
 * the elastic substrate's system (layer.c) of cells and substrate points
 * ordered along x. */
#ifndef CC_ENVELOPE_H
#define CC_ENVELOPE_H

#include <stddef.h>

typedef struct cc_envelope {
    size_t n, cap_rows, cap_entries;
    size_t *first; /* first column of row r's envelope, <= r */
    size_t *start; /* where row r's entries (columns first[r] .. r-1) begin in lower */
    double *lower; /* the strictly lower envelope; L after cc_envelope_factor */
    double *diag;  /* the diagonal; D after cc_envelope_factor */
} cc_envelope;

/* Give the matrix n rows with the envelope first[0..n-1] (first[r] <= r),
 * every entry zero. Returns 0, or -1 when out of memory. */
int cc_envelope_shape(cc_envelope *e, size_t n, const size_t *first);

/* The entry (r, c), c < r, inside the envelope (first[r] <= c). */
static inline double *cc_envelope_entry(cc_envelope *e, size_t r, size_t c)
{
    return e->lower + e->start[r] + (c - e->first[r]);
}

/* Factor in place into L D Lᵀ. Returns 0, or -1 when a pivot is not
 * positive and finite (the matrix is not positive definite). */
int cc_envelope_factor(cc_envelope *e);

/* Solve L D Lᵀ x = b in place (b becomes x). */
void cc_envelope_solve(const cc_envelope *e, double *b);

void cc_envelope_free(cc_envelope *e);

#endif
