/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Synthetic output files with known answers for the analyze and plot tests:
 * a model loaded from YAML text (static plugin table) gives the file its
 * attributes and parameters; the test then writes frames and events it
 * made up through core/io/output_h5.h. */
#ifndef CC_SYNTH_H5_H
#define CC_SYNTH_H5_H

#include <check.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include <hdf5.h>

#include "model_load.h"
#include "output_h5.h"
#include "plugin_registry.h"

#define SYNTH_MAX_CELLS 16

/* One frame's cells, filled by the test; springs are derived. */
typedef struct synth_frame {
    long step;
    double time;
    size_t n;
    long id[SYNTH_MAX_CELLS];
    double x[SYNTH_MAX_CELLS], half_length[SYNTH_MAX_CELLS];
    int polarity[SYNTH_MAX_CELLS];
    double tension[SYNTH_MAX_CELLS], traction[SYNTH_MAX_CELLS], head_force[SYNTH_MAX_CELLS];
    /* the elastic substrate's; 0 (synth_row): a rigid substrate */
    double substrate_u[SYNTH_MAX_CELLS], strain_energy[SYNTH_MAX_CELLS];
} synth_frame;

typedef struct synth_file {
    cc_plugin_registry *reg;
    cc_model model;
    cc_h5 *h;
    long sample;
    double k_cc, l0;
} synth_file;

/* A unique path in the test's working folder. */
static inline void synth_path(char *buf, size_t size, const char *name)
{
    snprintf(buf, size, "synth-%s-%ld.h5", name, (long)getpid());
}

static inline void synth_open(synth_file *s, const char *path, const char *yaml)
{
    memset(s, 0, sizeof *s);
    s->reg = cc_registry_new(cc_static_plugins);
    cc_diag diag = {0};
    int rc = cc_model_load_text(&s->model, "<synthetic>", yaml, NULL, 0, s->reg, &diag);
    ck_assert_msg(rc == 0, "model: %s", cc_diag_text(&diag));
    cc_diag_free(&diag);
    s->k_cc = s->model.params.k_cc;
    s->l0 = s->model.params.l0;
    cc_error err = {{0}};
    s->h = cc_h5_create(path, &s->model, 1, &err);
    ck_assert_msg(s->h != NULL, "%s", err.message);
    s->sample = -1;
}

static inline void synth_begin(synth_file *s)
{
    cc_error err = {{0}};
    s->sample++;
    ck_assert_msg(cc_h5_begin_sample(s->h, s->sample, &err) == 0, "%s", err.message);
}

static inline void synth_frame_write(synth_file *s, const synth_frame *f)
{
    long parent[SYNTH_MAX_CELLS];
    int attached[SYNTH_MAX_CELLS];
    double spring[SYNTH_MAX_CELLS];
    for (size_t i = 0; i < f->n; i++) {
        parent[i] = -1;
        attached[i] = 18;
        if (i + 1 < f->n)
            spring[i] = s->k_cc * ((f->x[i + 1] - f->half_length[i + 1]) -
                                   (f->x[i] + f->half_length[i]) - s->l0);
    }
    cc_frame fr = {.step = f->step,
                   .time = f->time,
                   .n = f->n,
                   .id = f->id,
                   .parent = parent,
                   .x = f->x,
                   .half_length = f->half_length,
                   .polarity = f->polarity,
                   .tension = f->tension,
                   .traction = f->traction,
                   .head_force = f->head_force,
                   .attached = attached,
                   .substrate_u = f->substrate_u,
                   .strain_energy = f->strain_energy,
                   .n_springs = f->n ? f->n - 1 : 0,
                   .spring_tension = spring};
    cc_error err = {{0}};
    ck_assert_msg(cc_h5_frame(s->h, &fr, &err) == 0, "%s", err.message);
}

static inline void synth_event(synth_file *s, long step, double time, int kind, long cell)
{
    cc_event e = {.step = step, .time = time, .kind = kind, .cell = cell, .other = -1};
    cc_error err = {{0}};
    ck_assert_msg(cc_h5_event(s->h, &e, &err) == 0, "%s", err.message);
}

static inline void synth_end(synth_file *s)
{
    cc_sample_summary sum = {.sample = s->sample, .mean_cycle_time = NAN, .first_flip_time = NAN};
    cc_error err = {{0}};
    ck_assert_msg(cc_h5_end_sample(s->h, &sum, &err) == 0, "%s", err.message);
}

static inline void synth_close(synth_file *s)
{
    cc_error err = {{0}};
    ck_assert_msg(cc_h5_commit(s->h, &err) == 0, "%s", err.message);
    cc_model_free(&s->model);
    cc_registry_free(s->reg);
}

/* Remove cells/NAME from every sample of the file at path, as in a file
 * written before that column was recorded. */
static inline void synth_drop_column(const char *path, const char *name)
{
    hid_t f = H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
    ck_assert_msg(f >= 0, "cannot open %s", path);
    for (long k = 0;; k++) {
        char link[96];
        snprintf(link, sizeof link, "/samples/%06ld", k);
        if (H5Lexists(f, link, H5P_DEFAULT) <= 0) break;
        snprintf(link, sizeof link, "/samples/%06ld/cells/%s", k, name);
        ck_assert_msg(H5Ldelete(f, link, H5P_DEFAULT) >= 0, "cannot remove %s", link);
    }
    ck_assert_int_ge(H5Fclose(f), 0);
}

/* n cells of half-length 4 at midpoints x0 + spacing * i, all of polarity p. */
static inline void synth_row(synth_frame *f, long step, double time, size_t n, double x0,
                             double spacing, int p)
{
    memset(f, 0, sizeof *f);
    f->step = step;
    f->time = time;
    f->n = n;
    for (size_t i = 0; i < n; i++) {
        f->id[i] = (long)i;
        f->x[i] = x0 + spacing * (double)i;
        f->half_length[i] = 4;
        f->polarity[i] = p;
    }
}

#endif
