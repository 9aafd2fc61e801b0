/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What a frame records of an elastic substrate (record.h's anchors and
 * grid, models/MODEL.md §8.1): the anchors are exactly the attached
 * adhesions with a placed anchor, sorted, each with the displacement, the
 * force and the cell the state gives; on a uniform layer the grid's u and
 * the anchors' u are the superposition of the layer's response to a point
 * force, F e^(-|x - a|/lambda) / (2 sqrt(kappa E_h)), over the anchors'
 * forces (a linear layer's exact field, computed here independently of
 * the solver); the grid covers the cluster with the margin at x = k h; the
 * anchors' energy 1/2 sum u F is the cells' strain_energy summed; and a
 * rigid substrate, or output.observables without the cells, records
 * neither. */
#include <math.h>

#include "sim_util.h"
#include "test_util.h"

#define E_H   100.0 /* nN */
#define KAPPA 0.25  /* nN/um^2: lambda = 20 um, point stiffness 10 nN/um */

static const char *const elastic_sets[] = {
    "cells.count=6",
    "mechanisms.substrate.plugin=elastic_layer",
    "mechanisms.substrate.E_h=100",
    "mechanisms.substrate.kappa=0.25",
    "output.substrate_grid_spacing=0.75",
    "output.substrate_grid_margin=7",
};

/* The uniform layer's displacement at x under the frame's anchor forces. */
static double superposed(const cc_frame *f, double x)
{
    double lambda = sqrt(E_H / KAPPA), u = 0;
    for (size_t i = 0; i < f->n_anchors; i++)
        u += f->anchor_force[i] * exp(-fabs(x - f->anchor_x[i]) / lambda);
    return u / (2 * sqrt(KAPPA * E_H));
}

/* Every check of one frame against the state it was taken from. */
static void check_frame(const cc_sim *sim, const cc_frame *f, double h, double margin)
{
    const cc_state *st = &sim->st;
    size_t A = st->A, placed = 0;
    double force_scale = 0;
    for (size_t j = 0; j < st->n; j++)
        for (int k = 0; k < st->attached[j]; k++) {
            size_t a = j * A + st->order[j * A + k];
            if (isnan(st->anchor[a])) continue;
            placed++;
            force_scale = fmax(force_scale, fabs(cc_adhesion_force(st, j, a)));
        }
    ck_assert_uint_eq(f->n_anchors, placed);
    ck_assert_msg(placed > 0 && force_scale > 0.05, "step %ld: nothing pulls on the layer",
                  f->step);
    double energy = 0, cells_energy = 0;
    for (size_t i = 0; i < f->n_anchors; i++) {
        if (i) ck_assert(f->anchor_x[i] >= f->anchor_x[i - 1]);
        /* the adhesion this row is: its cell's row by id, an anchor there */
        size_t j = 0;
        while (j < st->n && st->id[j] != f->anchor_cell[i])
            j++;
        ck_assert_msg(j < st->n, "anchor row %zu: no cell of id %ld", i, f->anchor_cell[i]);
        int found = 0;
        for (int k = 0; k < st->attached[j] && !found; k++) {
            size_t a = j * A + st->order[j * A + k];
            found = st->anchor[a] == f->anchor_x[i] && st->u[a] == f->anchor_u[i] &&
                    -cc_adhesion_force(st, j, a) == f->anchor_force[i];
        }
        ck_assert_msg(found, "anchor row %zu is no attached adhesion of cell %ld", i,
                      f->anchor_cell[i]);
        double want = superposed(f, f->anchor_x[i]);
        ck_assert_msg(fabs(f->anchor_u[i] - want) <= 1e-9 * force_scale,
                      "step %ld, anchor %zu: u %.12g um, the layer's response %.12g", f->step, i,
                      f->anchor_u[i], want);
        energy += 0.5 * f->anchor_u[i] * f->anchor_force[i];
    }
    for (size_t j = 0; j < f->n; j++)
        cells_energy += f->strain_energy[j];
    ck_assert_msg(energy > 0 && fabs(energy - cells_energy) <= 1e-12 * energy,
                  "step %ld: the anchors' energy %.15g nN um, the cells' %.15g", f->step, energy,
                  cells_energy);
    /* the grid: x = k h from the rear edge less the margin to the front edge plus it */
    double lo = st->x[0] - st->L[0] - margin, hi = st->x[st->n - 1] + st->L[st->n - 1] + margin;
    ck_assert_uint_gt(f->n_grid, 2);
    ck_assert(f->grid_x[0] >= lo && f->grid_x[0] - h < lo);
    ck_assert(f->grid_x[f->n_grid - 1] <= hi && f->grid_x[f->n_grid - 1] + h > hi);
    for (size_t q = 0; q < f->n_grid; q++) {
        double k = f->grid_x[q] / h;
        ck_assert_msg(k == round(k), "grid point %zu at %.17g is no whole multiple of %g", q,
                      f->grid_x[q], h);
        if (q) ck_assert_double_eq_tol(f->grid_x[q] - f->grid_x[q - 1], h, 1e-9);
        double want = superposed(f, f->grid_x[q]);
        ck_assert_msg(fabs(f->grid_u[q] - want) <= 1e-9 * force_scale,
                      "step %ld, grid point %zu (x = %g): u %.12g um, the layer's response %.12g",
                      f->step, q, f->grid_x[q], f->grid_u[q], want);
    }
}

START_TEST(test_anchors_and_grid_are_the_layers_field)
{
    cc_test_model tm;
    cc_test_model_load(&tm, "elastic_split_cluster", elastic_sets,
                       sizeof elastic_sets / sizeof elastic_sets[0]);
    cc_sim *sim = cc_test_sim(&tm, 5, 0, 0);
    double largest = 0;
    for (int frame = 0; frame < 6; frame++) {
        cc_test_run(sim, 97);
        cc_frame f;
        ck_assert_int_eq(cc_sim_frame(sim, &f), 0);
        check_frame(sim, &f, 0.75, 7);
        for (size_t q = 0; q < f.n_grid; q++)
            largest = fmax(largest, fabs(f.grid_u[q]));
    }
    ck_assert_msg(largest > 0.01, "the layer is hardly displaced (%g um)", largest);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

/* A model not made by the loader (grid settings 0) gets the defaults. */
START_TEST(test_grid_defaults)
{
    cc_test_model tm;
    cc_test_model_load(&tm, "elastic_split_cluster", elastic_sets, 4);
    ck_assert_double_eq(tm.model.grid_spacing, CC_GRID_SPACING_DEFAULT);
    ck_assert_double_eq(tm.model.grid_margin, CC_GRID_MARGIN_DEFAULT);
    tm.model.grid_spacing = tm.model.grid_margin = 0;
    cc_sim *sim = cc_test_sim(&tm, 5, 0, 0);
    cc_test_run(sim, 50);
    cc_frame f;
    ck_assert_int_eq(cc_sim_frame(sim, &f), 0);
    check_frame(sim, &f, CC_GRID_SPACING_DEFAULT, CC_GRID_MARGIN_DEFAULT);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}
END_TEST

static void assert_not_recorded(const char *model, const char *const *sets, size_t n)
{
    cc_test_model tm;
    cc_test_model_load(&tm, model, sets, n);
    cc_sim *sim = cc_test_sim(&tm, 5, 0, 0);
    cc_test_run(sim, 30);
    cc_frame f;
    ck_assert_int_eq(cc_sim_frame(sim, &f), 0);
    ck_assert_uint_eq(f.n_anchors, 0);
    ck_assert_uint_eq(f.n_grid, 0);
    ck_assert_ptr_null(f.anchor_x);
    ck_assert_ptr_null(f.grid_u);
    ck_assert_uint_gt(f.n, 0);
    cc_sim_free(sim);
    cc_test_model_free(&tm);
}

START_TEST(test_rigid_or_unasked_records_none)
{
    assert_not_recorded("cluster50_random", NULL, 0);
    const char *sets[] = {elastic_sets[0], elastic_sets[1], "output.observables=[springs, events]"};
    assert_not_recorded("elastic_split_cluster", sets, 3);
}
END_TEST

static Suite *substrate_record_suite(void)
{
    Suite *s = suite_create("substrate record");
    TCase *tc = tcase_create("frames");
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, test_anchors_and_grid_are_the_layers_field);
    tcase_add_test(tc, test_grid_defaults);
    tcase_add_test(tc, test_rigid_or_unasked_records_none);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(substrate_record_suite)
