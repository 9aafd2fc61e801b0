/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of the HDF5 output (output_h5.h) and the JSON summary
 * (summary_json.h): everything written reads back exactly with the plain
 * HDF5 C API, files appear only on commit, misuse is refused, and the
 * summary's statistics match values computed here by hand. */
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <hdf5.h>

#include "cellclutch/cellclutch.h"
#include "h5_read.h"
#include "h5_util.h"
#include "json_writer.h"
#include "model_load.h"
#include "output_h5.h"
#include "paths.h"
#include "plugin_registry.h"
#include "run.h"
#include "summary_json.h"
#include "temp_file.h"
#include "test_util.h"

/* ---- a hand-made model ------------------------------------------------------ */

typedef struct toy_config {
    double gain;  /* REAL */
    long count;   /* INT */
    double limit; /* OPTIONAL REAL, left unset */
    long cap;     /* OPTIONAL INT, left unset */
    int enabled;  /* BOOL */
} toy_config;

static const cc_param_spec toy_params[] = {
    {"gain", CC_PARAM_REAL, offsetof(toy_config, gain), 1.5, 0, HUGE_VAL, 0, "nN", "a gain"},
    {"count", CC_PARAM_INT, offsetof(toy_config, count), 3, 0, 100, 0, "", "a count"},
    {"limit", CC_PARAM_REAL, offsetof(toy_config, limit), 0, 0, HUGE_VAL, CC_PARAM_OPTIONAL, "um",
     "an optional limit"},
    {"cap", CC_PARAM_INT, offsetof(toy_config, cap), 0, 0, 100, CC_PARAM_OPTIONAL, "",
     "an optional cap"},
    {"enabled", CC_PARAM_BOOL, offsetof(toy_config, enabled), 1, 0, 1, 0, "", "a switch"},
};

static const cc_plugin_descriptor toy_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_CIL,
    .name = "toy_cil",
    .summary = "a plugin that exists only in this test",
    .params = toy_params,
    .n_params = sizeof toy_params / sizeof toy_params[0],
    .config_size = sizeof(toy_config),
};

static const cc_plugin_descriptor bare_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SPEED_LOAD,
    .name = "bare",
    .summary = "no parameters",
};

static toy_config toy = {
    .gain = 2.25, .count = 7, .limit = NAN, .cap = CC_PARAM_UNSET_INT, .enabled = 1};

static const char model_text[] = "name: toy\n"
                                 "params: {L0: 12.5, N_back: 4}\n"
                                 "note: \"quoted\" and 'single' and a tab\there\n";

static cc_model make_model(void)
{
    cc_model m;
    memset(&m, 0, sizeof m);
    m.source = (char *)"models/toy.yaml";
    m.text = (char *)model_text;
    m.sets = (char *)"params.dt=0.005\nmechanisms.division.plugin=none";
    m.name = (char *)"toy \"model\"";
    m.params.L0 = 12.5;
    m.params.v_f = 1.0 / 3.0;
    m.params.T_s = 4;
    m.params.N_back = 4;
    m.params.N_front = 5;
    m.params.k_cc = 1e-300;
    m.n_cells = 3;
    m.mechanism[CC_KIND_CIL].descriptor = &toy_descriptor;
    m.mechanism[CC_KIND_CIL].path = "(built in)";
    m.mechanism[CC_KIND_CIL].config = &toy;
    m.mechanism[CC_KIND_SPEED_LOAD].descriptor = &bare_descriptor;
    m.mechanism[CC_KIND_SPEED_LOAD].path = "/some/where/bare.so";
    m.steps = 1000;
    m.dt = 0.01;
    m.seed = 42;
    m.samples = 2;
    m.probability = CC_PROBABILITY_EXACT;
    m.integrator = CC_INTEGRATOR_MIDSTEP;
    m.record_every = 10;
    m.observables = CC_OBS_ALL;
    return m;
}

/* A fresh folder for this test's files. */
static char *scratch_dir(void)
{
    char *dir = strdup("/tmp/check_output_XXXXXX");
    ck_assert_ptr_nonnull(mkdtemp(dir));
    return dir;
}

static char *join(const char *dir, const char *name)
{
    size_t n = strlen(dir) + strlen(name) + 2;
    char *p = malloc(n);
    snprintf(p, n, "%s/%s", dir, name);
    return p;
}

static int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

/* The temporary files ("NAME.XXXXXX.tmp") in dir: how many, and the path
 * of the last one found (malloc'd). */
static int temps_found(const char *dir, char **last)
{
    DIR *d = opendir(dir);
    ck_assert_ptr_nonnull(d);
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        size_t len = strlen(e->d_name);
        if (len > 4 && !strcmp(e->d_name + len - 4, ".tmp")) {
            n++;
            if (last) {
                free(*last);
                *last = join(dir, e->d_name);
            }
        }
    }
    closedir(d);
    return n;
}

static int temps_in(const char *dir)
{
    return temps_found(dir, NULL);
}

static char *find_temp(const char *dir)
{
    char *last = NULL;
    temps_found(dir, &last);
    return last;
}

/* ---- synthetic frames ------------------------------------------------------ */

/* Value of a per-cell field for (sample, frame, cell): distinct everywhere and
 * not exactly representable in few digits, so a lossy write would show. */
static double cell_value(long sample, long frame, long cell, int field)
{
    return (double)sample * 1000.0 + (double)frame + (double)cell / 7.0 + (double)field / 3.0;
}

/* Cells in frame f of the round-trip samples: 3, then 4 after a division. */
static size_t cells_in_frame(long f)
{
    return f < 2 ? 3 : 4;
}

#define MAXC 64

typedef struct frame_store {
    long id[MAXC], parent[MAXC];
    double x[MAXC], half[MAXC], tension[MAXC], traction[MAXC], head[MAXC], spring[MAXC];
    double substrate_u[MAXC], strain_energy[MAXC];
    int polarity[MAXC], attached[MAXC];
    cc_frame frame;
} frame_store;

static void fill_frame(frame_store *s, long sample, long f, size_t n, size_t n_springs)
{
    for (size_t j = 0; j < n; j++) {
        s->id[j] = (long)j < 3 ? (long)j : 100 + (long)j;
        s->parent[j] = (long)j < 3 ? -1 : 1;
        s->x[j] = cell_value(sample, f, (long)j, 0);
        s->half[j] = cell_value(sample, f, (long)j, 1);
        s->tension[j] = -cell_value(sample, f, (long)j, 2);
        s->traction[j] = cell_value(sample, f, (long)j, 3);
        s->head[j] = cell_value(sample, f, (long)j, 4);
        s->polarity[j] = ((j + (size_t)f) % 2) ? 1 : -1;
        s->attached[j] = (int)((j * 3 + (size_t)f) % 10);
        s->substrate_u[j] = cell_value(sample, f, (long)j, 6);
        s->strain_energy[j] = cell_value(sample, f, (long)j, 7);
    }
    for (size_t j = 0; j < n_springs; j++)
        s->spring[j] = cell_value(sample, f, (long)j, 5);
    s->frame = (cc_frame){.step = f * 10,
                          .time = (double)f * 0.1,
                          .n = n,
                          .id = s->id,
                          .parent = s->parent,
                          .x = s->x,
                          .half_length = s->half,
                          .polarity = s->polarity,
                          .tension = s->tension,
                          .traction = s->traction,
                          .head_force = s->head,
                          .attached = s->attached,
                          .substrate_u = s->substrate_u,
                          .strain_energy = s->strain_energy,
                          .n_springs = n_springs,
                          .spring_tension = s->spring};
}

static cc_sample_summary summary_of(long sample)
{
    return (cc_sample_summary){.sample = sample,
                               .steps = 40,
                               .time_final = 0.4,
                               .cells_initial = 3,
                               .cells_final = 4,
                               .com_initial = 1.0 / 3.0,
                               .com_final = 2.0 + sample,
                               .protrusions = 5 + sample,
                               .mean_cycle_time = sample == 0 ? NAN : 0.71,
                               .flips = 1,
                               .first_flip_time = 0.2,
                               .divisions = 1};
}

#define N_FRAMES 5
#define N_EVENTS 3

static cc_event event_of(long sample, int i)
{
    static const int kinds[N_EVENTS] = {CC_EVENT_PROTRUSION, CC_EVENT_FLIP, CC_EVENT_DIVISION};
    static const long others[N_EVENTS] = {-1, 1, 103};
    return (cc_event){.step = 10 * i + 5 + sample,
                      .time = 0.1 * i + 0.05,
                      .kind = kinds[i],
                      .cell = i == 2 ? 1 : (long)i,
                      .other = others[i]};
}

static void write_sample(cc_h5 *h, long sample)
{
    cc_error err = {{0}};
    frame_store s;
    ck_assert_int_eq(cc_h5_begin_sample(h, sample, &err), 0);
    for (long f = 0; f < N_FRAMES; f++) {
        size_t n = cells_in_frame(f);
        fill_frame(&s, sample, f, n, n - 1);
        ck_assert_msg(cc_h5_frame(h, &s.frame, &err) == 0, "%s", err.message);
        if (f < N_EVENTS) {
            cc_event e = event_of(sample, (int)f);
            ck_assert_int_eq(cc_h5_event(h, &e, &err), 0);
        }
    }
    cc_sample_summary sum = summary_of(sample);
    ck_assert_msg(cc_h5_end_sample(h, &sum, &err) == 0, "%s", err.message);
}

/* ---- reading back ------------------------------------------------------------ */

static void *read_all(hid_t file, const char *path, hid_t mem_type, size_t elem, hsize_t *n)
{
    hid_t d = H5Dopen2(file, path, H5P_DEFAULT);
    ck_assert_msg(d >= 0, "dataset %s missing", path);
    hid_t sp = H5Dget_space(d);
    ck_assert_int_eq(H5Sget_simple_extent_ndims(sp), 1);
    H5Sget_simple_extent_dims(sp, n, NULL);
    void *buf = malloc(*n * elem + 1);
    ck_assert(H5Dread(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) >= 0);
    H5Sclose(sp);
    H5Dclose(d);
    return buf;
}

static int64_t *read_i64(hid_t f, const char *p, hsize_t *n)
{
    return read_all(f, p, H5T_NATIVE_INT64, 8, n);
}
static double *read_f64(hid_t f, const char *p, hsize_t *n)
{
    return read_all(f, p, H5T_NATIVE_DOUBLE, 8, n);
}

/* The stored file type of a dataset: class, size and signedness. */
/* The float64 dataset at path holds exactly want[0..rows). */
static void assert_f64_dataset(hid_t file, const char *path, const double *want, size_t rows)
{
    hsize_t n;
    double *x = read_f64(file, path, &n);
    ck_assert_uint_eq(n, rows);
    ck_assert_msg(memcmp(x, want, rows * sizeof *x) == 0, "%s differs", path);
    free(x);
}

static void assert_dataset_type(hid_t file, const char *path, H5T_class_t cls, size_t size)
{
    hid_t d = H5Dopen2(file, path, H5P_DEFAULT);
    ck_assert(d >= 0);
    hid_t t = H5Dget_type(d);
    ck_assert_int_eq(H5Tget_class(t), cls);
    ck_assert_uint_eq(H5Tget_size(t), size);
    H5Tclose(t);
    H5Dclose(d);
}

static char *attr_string(hid_t loc, const char *obj, const char *name)
{
    hid_t a = H5Aopen_by_name(loc, obj, name, H5P_DEFAULT, H5P_DEFAULT);
    ck_assert_msg(a >= 0, "attribute %s of %s missing", name, obj);
    hid_t t = H5Aget_type(a);
    ck_assert_int_eq(H5Tget_class(t), H5T_STRING);
    ck_assert(H5Tis_variable_str(t) > 0);
    char *v = NULL;
    ck_assert(H5Aread(a, t, &v) >= 0);
    char *copy = strdup(v);
    H5free_memory(v);
    H5Tclose(t);
    H5Aclose(a);
    return copy;
}

static void assert_attr_string(hid_t loc, const char *obj, const char *name, const char *want)
{
    char *got = attr_string(loc, obj, name);
    ck_assert_str_eq(got, want);
    free(got);
}

static double attr_double(hid_t loc, const char *obj, const char *name)
{
    double v = -12345;
    hid_t a = H5Aopen_by_name(loc, obj, name, H5P_DEFAULT, H5P_DEFAULT);
    ck_assert_msg(a >= 0, "attribute %s of %s missing", name, obj);
    hid_t t = H5Aget_type(a);
    ck_assert_int_eq(H5Tget_class(t), H5T_FLOAT);
    H5Tclose(t);
    ck_assert(H5Aread(a, H5T_NATIVE_DOUBLE, &v) >= 0);
    H5Aclose(a);
    return v;
}

/* An integer attribute, with its stored size checked. */
static long long attr_int(hid_t loc, const char *obj, const char *name, size_t size)
{
    long long v = -12345;
    hid_t a = H5Aopen_by_name(loc, obj, name, H5P_DEFAULT, H5P_DEFAULT);
    ck_assert_msg(a >= 0, "attribute %s of %s missing", name, obj);
    hid_t t = H5Aget_type(a);
    ck_assert_int_eq(H5Tget_class(t), H5T_INTEGER);
    ck_assert_uint_eq(H5Tget_size(t), size);
    H5Tclose(t);
    ck_assert(H5Aread(a, H5T_NATIVE_LLONG, &v) >= 0);
    H5Aclose(a);
    return v;
}

static int attr_exists(hid_t loc, const char *obj, const char *name)
{
    return H5Aexists_by_name(loc, obj, name, H5P_DEFAULT) > 0;
}

static void check_sample(hid_t file, long sample)
{
    char p[128];
    hsize_t n;
#define P(rel) (snprintf(p, sizeof p, "/samples/%06ld/%s", sample, rel), p)

    /* Frames and offsets. */
    int64_t *step = read_i64(file, P("frames/step"), &n);
    ck_assert_uint_eq(n, N_FRAMES);
    double *time = read_f64(file, P("frames/time"), &n);
    ck_assert_uint_eq(n, N_FRAMES);
    int64_t *coff = read_i64(file, P("frames/cell_offset"), &n);
    ck_assert_uint_eq(n, N_FRAMES + 1);
    int64_t *soff = read_i64(file, P("frames/spring_offset"), &n);
    ck_assert_uint_eq(n, N_FRAMES + 1);
    ck_assert_int_eq(coff[0], 0);
    ck_assert_int_eq(soff[0], 0);
    for (long f = 0; f < N_FRAMES; f++) {
        ck_assert_int_eq(step[f], f * 10);
        ck_assert(time[f] == (double)f * 0.1);
        ck_assert_int_eq(coff[f + 1] - coff[f], (long)cells_in_frame(f));
        ck_assert_int_eq(soff[f + 1] - soff[f], (long)cells_in_frame(f) - 1);
    }
    ck_assert_int_eq(coff[N_FRAMES], 3 + 3 + 4 + 4 + 4);

    /* Per-cell rows. */
    hsize_t rows = (hsize_t)coff[N_FRAMES];
    int64_t *id = read_i64(file, P("cells/id"), &n);
    ck_assert_uint_eq(n, rows);
    int64_t *parent = read_i64(file, P("cells/parent"), &n);
    ck_assert_uint_eq(n, rows);
    const char *fields[7] = {
        "cells/x",          "cells/half_length", "cells/tension",      "cells/traction",
        "cells/head_force", "cells/substrate_u", "cells/strain_energy"};
    double *val[7];
    for (int k = 0; k < 7; k++) {
        val[k] = read_f64(file, P(fields[k]), &n);
        ck_assert_uint_eq(n, rows);
    }
    int8_t *pol = read_all(file, P("cells/polarity"), H5T_NATIVE_INT8, 1, &n);
    ck_assert_uint_eq(n, rows);
    int32_t *att = read_all(file, P("cells/attached"), H5T_NATIVE_INT32, 4, &n);
    ck_assert_uint_eq(n, rows);
    double *spring = read_f64(file, P("springs/tension"), &n);
    ck_assert_uint_eq(n, (hsize_t)soff[N_FRAMES]);
    for (long f = 0; f < N_FRAMES; f++) {
        frame_store s;
        size_t nc = cells_in_frame(f);
        fill_frame(&s, sample, f, nc, nc - 1);
        for (size_t j = 0; j < nc; j++) {
            int64_t r = coff[f] + (int64_t)j;
            ck_assert_int_eq(id[r], s.id[j]);
            ck_assert_int_eq(parent[r], s.parent[j]);
            ck_assert(val[0][r] == s.x[j]);
            ck_assert(val[1][r] == s.half[j]);
            ck_assert(val[2][r] == s.tension[j]);
            ck_assert(val[3][r] == s.traction[j]);
            ck_assert(val[4][r] == s.head[j]);
            ck_assert(val[5][r] == s.substrate_u[j]);
            ck_assert(val[6][r] == s.strain_energy[j]);
            ck_assert_int_eq(pol[r], s.polarity[j]);
            ck_assert_int_eq(att[r], s.attached[j]);
        }
        for (size_t j = 0; j + 1 < nc; j++)
            ck_assert(spring[soff[f] + (int64_t)j] == s.spring[j]);
    }

    /* Events. */
    int64_t *es = read_i64(file, P("events/step"), &n);
    ck_assert_uint_eq(n, N_EVENTS);
    double *et = read_f64(file, P("events/time"), &n);
    int32_t *ek = read_all(file, P("events/kind"), H5T_NATIVE_INT32, 4, &n);
    int64_t *ec = read_i64(file, P("events/cell"), &n);
    int64_t *eo = read_i64(file, P("events/other"), &n);
    ck_assert_uint_eq(n, N_EVENTS);
    for (int i = 0; i < N_EVENTS; i++) {
        cc_event e = event_of(sample, i);
        ck_assert_int_eq(es[i], e.step);
        ck_assert(et[i] == e.time);
        ck_assert_int_eq(ek[i], e.kind);
        ck_assert_int_eq(ec[i], e.cell);
        ck_assert_int_eq(eo[i], e.other);
    }
    assert_attr_string(file, P("events/kind"), "names",
                       "protrusion,flip,division,wall_release,ring_closure");

    /* Stored types and units. */
    assert_dataset_type(file, P("cells/polarity"), H5T_INTEGER, 1);
    assert_dataset_type(file, P("cells/attached"), H5T_INTEGER, 4);
    assert_dataset_type(file, P("cells/id"), H5T_INTEGER, 8);
    assert_dataset_type(file, P("cells/x"), H5T_FLOAT, 8);
    assert_dataset_type(file, P("events/kind"), H5T_INTEGER, 4);
    assert_attr_string(file, P("cells/x"), "unit", "um");
    assert_attr_string(file, P("cells/half_length"), "unit", "um");
    assert_attr_string(file, P("cells/tension"), "unit", "nN");
    assert_attr_string(file, P("cells/traction"), "unit", "nN");
    assert_attr_string(file, P("cells/head_force"), "unit", "nN");
    assert_attr_string(file, P("springs/tension"), "unit", "nN");
    assert_attr_string(file, P("frames/time"), "unit", "min");
    assert_attr_string(file, P("events/time"), "unit", "min");
    ck_assert(!attr_exists(file, P("cells/id"), "unit"));

    /* Summary attributes. */
    snprintf(p, sizeof p, "/samples/%06ld", sample);
    cc_sample_summary want = summary_of(sample);
    ck_assert_int_eq(attr_int(file, p, "sample", 8), sample);
    ck_assert_int_eq(attr_int(file, p, "steps", 8), want.steps);
    ck_assert_int_eq(attr_int(file, p, "cells_final", 8), 4);
    ck_assert_int_eq(attr_int(file, p, "protrusions", 8), want.protrusions);
    ck_assert(attr_double(file, p, "com_initial") == want.com_initial);
    ck_assert(attr_double(file, p, "com_final") == want.com_final);
    if (sample == 0)
        ck_assert(isnan(attr_double(file, p, "mean_cycle_time")));
    else
        ck_assert(attr_double(file, p, "mean_cycle_time") == 0.71);
    ck_assert(attr_double(file, p, "first_flip_time") == 0.2);
    ck_assert_int_eq(attr_int(file, p, "divisions", 8), 1);
#undef P
    free(step), free(time), free(coff), free(soff), free(id), free(parent), free(pol), free(att),
        free(spring), free(es), free(et), free(ek), free(ec), free(eo);
    for (int k = 0; k < 7; k++)
        free(val[k]);
}

START_TEST(test_roundtrip)
{
    char *dir = scratch_dir();
    char *path = join(dir, "out.h5");
    cc_model m = make_model();
    cc_error err = {{0}};
    cc_h5 *h = cc_h5_create(path, &m, 123456789012345ULL, &err);
    ck_assert_msg(h != NULL, "%s", err.message);
    ck_assert_int_eq(temps_in(dir), 1);
    ck_assert(!exists(path));
    /* Out of index order on purpose. */
    write_sample(h, 1);
    write_sample(h, 0);
    ck_assert(!exists(path));
    ck_assert_msg(cc_h5_commit(h, &err) == 0, "%s", err.message);
    ck_assert(exists(path));
    ck_assert_int_eq(temps_in(dir), 0);

    hid_t file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    ck_assert(file >= 0);
    assert_attr_string(file, "/", "creator", "cellclutch");
    assert_attr_string(file, "/", "version", CELLCLUTCH_VERSION);
    assert_attr_string(file, "/", "model_name", "toy \"model\"");
    assert_attr_string(file, "/", "model_source", "models/toy.yaml");
    assert_attr_string(file, "/", "model_text", model_text);
    assert_attr_string(file, "/", "model_sets", m.sets);
    assert_attr_string(file, "/", "detach_probability", "exact");
    assert_attr_string(file, "/", "integrator", "midstep");
    {
        uint64_t seed = 0;
        hid_t a = H5Aopen(file, "seed", H5P_DEFAULT);
        hid_t t = H5Aget_type(a);
        ck_assert_int_eq(H5Tget_sign(t), H5T_SGN_NONE);
        ck_assert_uint_eq(H5Tget_size(t), 8);
        H5Aread(a, H5T_NATIVE_UINT64, &seed);
        ck_assert_uint_eq(seed, 123456789012345ULL);
        H5Tclose(t);
        H5Aclose(a);
    }
    ck_assert_int_eq(attr_int(file, "/", "samples", 8), 2);
    ck_assert_int_eq(attr_int(file, "/", "complete", 4), 1);
    ck_assert(attr_double(file, "/", "dt") == 0.01);
    ck_assert_int_eq(attr_int(file, "/", "steps", 8), 1000);
    ck_assert_int_eq(attr_int(file, "/", "record_every", 8), 10);

    ck_assert(attr_double(file, "/parameters", "L0") == 12.5);
    ck_assert(attr_double(file, "/parameters", "v_f") == 1.0 / 3.0);
    ck_assert(attr_double(file, "/parameters", "k_cc") == 1e-300);
    ck_assert_int_eq(attr_int(file, "/parameters", "N_back", 4), 4);
    ck_assert_int_eq(attr_int(file, "/parameters", "N_front", 4), 5);
    ck_assert(attr_exists(file, "/parameters", "F_hs"));
    ck_assert(!attr_exists(file, "/parameters", "F_CIL")); /* a cil plugin's parameter now */

    const char *cil = "/parameters/mechanisms/cil";
    assert_attr_string(file, cil, "plugin", "toy_cil");
    assert_attr_string(file, cil, "path", "(built in)");
    ck_assert(attr_double(file, cil, "gain") == 2.25);
    ck_assert_int_eq(attr_int(file, cil, "count", 8), 7);
    ck_assert(isnan(attr_double(file, cil, "limit")));
    ck_assert(!attr_exists(file, cil, "cap"));
    ck_assert_int_eq(attr_int(file, cil, "enabled", 4), 1);
    assert_attr_string(file, "/parameters/mechanisms/speed_load", "plugin", "bare");
    assert_attr_string(file, "/parameters/mechanisms/speed_load", "path", "/some/where/bare.so");
    ck_assert(H5Lexists(file, "/parameters/mechanisms/division", H5P_DEFAULT) == 0);

    check_sample(file, 0);
    check_sample(file, 1);

    /* Datasets are chunked and extendible, compressed when the library can. */
    hid_t d = H5Dopen2(file, "/samples/000000/cells/x", H5P_DEFAULT);
    hid_t sp = H5Dget_space(d);
    hsize_t dims, maxdims;
    H5Sget_simple_extent_dims(sp, &dims, &maxdims);
    ck_assert(maxdims == H5S_UNLIMITED);
    hid_t dcpl = H5Dget_create_plist(d);
    ck_assert_int_eq(H5Pget_layout(dcpl), H5D_CHUNKED);
    if (cc_h5u_compression_available()) {
        ck_assert_int_eq(H5Pget_nfilters(dcpl), 2);
        unsigned flags, cd[4];
        size_t ncd = 4;
        ck_assert_int_eq(H5Pget_filter2(dcpl, 0, &flags, &ncd, cd, 0, NULL, NULL),
                         H5Z_FILTER_SHUFFLE);
        ncd = 4;
        ck_assert_int_eq(H5Pget_filter2(dcpl, 1, &flags, &ncd, cd, 0, NULL, NULL),
                         H5Z_FILTER_DEFLATE);
        ck_assert_uint_eq(cd[0], 1);
    }
    H5Pclose(dcpl);
    H5Sclose(sp);
    H5Dclose(d);
    H5Fclose(file);

    unlink(path);
    rmdir(dir);
    free(path);
    free(dir);
}
END_TEST

/* The recorded columns come from record.h's lists alone: the writer makes
 * one dataset per listed column, in its group, with the listed unit and
 * stored type and no other; the reader hands each back with the values of
 * the frames written. */
static size_t store_size(const char *store)
{
    return !strcmp(store, "I8") ? 1 : !strcmp(store, "I32") ? 4 : 8;
}

static void assert_column(hid_t file, const char *group, const char *name, const char *store,
                          const char *unit)
{
    char path[128];
    snprintf(path, sizeof path, "/samples/000000/%s/%s", group, name);
    hid_t d = H5Dopen2(file, path, H5P_DEFAULT);
    ck_assert_msg(d >= 0, "%s: no dataset for a listed column", path);
    hid_t t = H5Dget_type(d);
    ck_assert_msg(H5Tget_class(t) == (!strcmp(store, "F64") ? H5T_FLOAT : H5T_INTEGER),
                  "%s: stored as another class than %s", path, store);
    ck_assert_msg(H5Tget_size(t) == store_size(store), "%s: %zu bytes a value, %s listed", path,
                  H5Tget_size(t), store);
    H5Tclose(t);
    htri_t has_unit = H5Aexists(d, "unit");
    ck_assert_msg(has_unit == (unit != NULL), "%s: unit attribute %s", path,
                  unit ? "missing" : "where none is listed");
    H5Dclose(d);
    if (unit) assert_attr_string(file, path, "unit", unit);
}

static hsize_t links_in(hid_t file, const char *path)
{
    H5G_info_t gi;
    ck_assert(H5Gget_info_by_name(file, path, &gi, H5P_DEFAULT) >= 0);
    return gi.nlinks;
}

START_TEST(test_columns_from_the_list)
{
    char *dir = scratch_dir();
    char *path = join(dir, "columns.h5");
    cc_model m = make_model();
    cc_error err = {{0}};
    cc_h5 *h = cc_h5_create(path, &m, 1, &err);
    ck_assert_msg(h != NULL, "%s", err.message);
    ck_assert_int_eq(cc_h5_begin_sample(h, 0, &err), 0);
    frame_store s;
    enum { FRAMES = 2, CELLS = 3 };
    for (long f = 0; f < FRAMES; f++) {
        fill_frame(&s, 0, f, CELLS, CELLS - 1);
        ck_assert_msg(cc_h5_frame(h, &s.frame, &err) == 0, "%s", err.message);
    }
    cc_sample_summary sum = summary_of(0);
    sum.steps = 10;
    ck_assert_msg(cc_h5_end_sample(h, &sum, &err) == 0, "%s", err.message);
    ck_assert_msg(cc_h5_commit(h, &err) == 0, "%s", err.message);

    hid_t file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    ck_assert(file >= 0);
#define ASSERT_CELLS(field, name, type, store, unit)                                               \
    assert_column(file, "cells", name, #store, unit);
#define ASSERT_SPRINGS(field, name, type, store, unit)                                             \
    assert_column(file, "springs", name, #store, unit);
    CC_RECORD_CELL_COLUMNS(ASSERT_CELLS)
    CC_RECORD_SPRING_COLUMNS(ASSERT_SPRINGS)
#undef ASSERT_CELLS
#undef ASSERT_SPRINGS
    ck_assert_uint_eq(links_in(file, "/samples/000000/cells"), CC_CELL_COLUMN_COUNT);
    ck_assert_uint_eq(links_in(file, "/samples/000000/springs"), CC_SPRING_COLUMN_COUNT);
    H5Fclose(file);

    cc_h5r *r = cc_h5r_open(path, &err);
    ck_assert_msg(r != NULL, "%s", err.message);
    cc_h5r_sample got;
    ck_assert_msg(cc_h5r_read_sample(r, 0, &got, &err) == 0, "%s", err.message);
    ck_assert_uint_eq(got.n_rows, FRAMES * CELLS);
    ck_assert_uint_eq(got.n_spring_rows, FRAMES * (CELLS - 1));
    for (long f = 0; f < FRAMES; f++) {
        fill_frame(&s, 0, f, CELLS, CELLS - 1);
#define SAME_CELLS(field, name, type, store, unit)                                                 \
    ck_assert_ptr_nonnull(got.field);                                                              \
    for (size_t j = 0; j < CELLS; j++)                                                             \
        ck_assert_msg((double)got.field[(size_t)f * CELLS + j] == (double)s.frame.field[j],        \
                      "cells/%s: frame %ld row %zu differs", name, f, j);
#define SAME_SPRINGS(field, name, type, store, unit)                                               \
    ck_assert_ptr_nonnull(got.field);                                                              \
    for (size_t j = 0; j + 1 < CELLS; j++)                                                         \
        ck_assert_msg((double)got.field[(size_t)f * (CELLS - 1) + j] == (double)s.frame.field[j],  \
                      "springs/%s: frame %ld row %zu differs", name, f, j);
        CC_RECORD_CELL_COLUMNS(SAME_CELLS)
        CC_RECORD_SPRING_COLUMNS(SAME_SPRINGS)
#undef SAME_CELLS
#undef SAME_SPRINGS
    }
    cc_h5r_sample_free(&got);
    cc_h5r_close(r);
    unlink(path);
    rmdir(dir);
    free(path);
    free(dir);
}
END_TEST

START_TEST(test_abort_leaves_nothing)
{
    char *dir = scratch_dir();
    char *path = join(dir, "out.h5");
    cc_model m = make_model();
    cc_error err = {{0}};
    cc_h5 *h = cc_h5_create(path, &m, 1, &err);
    ck_assert_ptr_nonnull(h);
    ck_assert_int_eq(cc_h5_begin_sample(h, 0, &err), 0);
    frame_store s;
    fill_frame(&s, 0, 0, 3, 2);
    ck_assert_int_eq(cc_h5_frame(h, &s.frame, &err), 0);
    ck_assert_int_eq(temps_in(dir), 1);
    cc_h5_abort(h);
    ck_assert_int_eq(temps_in(dir), 0);
    ck_assert(!exists(path));
    ck_assert_int_eq(rmdir(dir), 0); /* empty: nothing else was left either */
    free(path);
    free(dir);
}
END_TEST

/* A run stopped by a signal: the samples so far under the final name,
 * complete = 0, interrupted = 1, the signal and where each sample stopped;
 * h5_read refuses it unless asked for incomplete files. */
START_TEST(test_interrupted_file)
{
    char *dir = scratch_dir();
    char *path = join(dir, "out.h5");
    cc_model m = make_model();
    cc_error err = {{0}};
    cc_h5 *h = cc_h5_create(path, &m, 1, &err);
    ck_assert_ptr_nonnull(h);
    write_sample(h, 0);
    write_sample(h, 1);
    cc_sample_summary written[2] = {{.sample = 0, .steps = 40}, {.sample = 1, .steps = 17}};
    ck_assert_msg(cc_h5_commit_interrupted(h, 2, written, 2, &err) == 0, "%s", err.message);
    ck_assert_int_eq(temps_in(dir), 0);
    ck_assert(exists(path));
    hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    ck_assert(f >= 0);
    ck_assert_int_eq(attr_int(f, "/", "complete", 4), 0);
    ck_assert_int_eq(attr_int(f, "/", "interrupted", 4), 1);
    ck_assert_int_eq(attr_int(f, "/", "signal", 4), 2);
    ck_assert_int_eq(attr_int(f, "/", "samples", 8), 2);
    hid_t a = H5Aopen_by_name(f, "/", "stopped_at_step", H5P_DEFAULT, H5P_DEFAULT);
    ck_assert(a >= 0);
    hid_t sp = H5Aget_space(a);
    ck_assert_int_eq(H5Sget_simple_extent_npoints(sp), 2);
    long long got[2] = {0, 0};
    ck_assert(H5Aread(a, H5T_NATIVE_LLONG, got) >= 0);
    ck_assert_int_eq(got[0], 40);
    ck_assert_int_eq(got[1], 17);
    H5Sclose(sp);
    H5Aclose(a);
    check_sample(f, 1);
    H5Fclose(f);
    ck_assert_ptr_null(cc_h5r_open(path, &err));
    ck_assert_msg(strstr(err.message, "stopped by signal 2"), "%s", err.message);
    cc_h5r *r = cc_h5r_open_ex(path, 1, &err);
    ck_assert_msg(r != NULL, "%s", err.message);
    ck_assert_int_eq(cc_h5r_get_info(r)->interrupted, 1);
    ck_assert_int_eq(cc_h5r_get_info(r)->complete, 0);
    ck_assert_int_eq(cc_h5r_get_info(r)->samples, 2);
    cc_h5r_close(r);
    unlink(path);
    rmdir(dir);
    free(path);
    free(dir);
}
END_TEST

START_TEST(test_create_in_missing_folder)
{
    char *dir = scratch_dir();
    char *missing = join(dir, "no_such_folder");
    char *path = join(missing, "out.h5");
    cc_model m = make_model();
    cc_error err = {{0}};
    cc_h5 *h = cc_h5_create(path, &m, 1, &err);
    ck_assert_ptr_null(h);
    ck_assert_msg(strstr(err.message, missing) != NULL, "message: %s", err.message);
    ck_assert_msg(strstr(err.message, strerror(ENOENT)) != NULL, "message: %s", err.message);
    ck_assert(!exists(missing));

    /* A plain file where the folder should be. */
    char *file = join(dir, "plain");
    FILE *f = fopen(file, "w");
    fclose(f);
    char *under = join(file, "out.h5");
    memset(&err, 0, sizeof err);
    ck_assert_ptr_null(cc_h5_create(under, &m, 1, &err));
    ck_assert_msg(strstr(err.message, file) != NULL, "message: %s", err.message);

    /* A folder without write permission (meaningless for root). */
    if (geteuid() != 0) {
        char *ro = join(dir, "ro");
        ck_assert_int_eq(mkdir(ro, 0555), 0);
        char *inro = join(ro, "out.h5");
        memset(&err, 0, sizeof err);
        ck_assert_ptr_null(cc_h5_create(inro, &m, 1, &err));
        ck_assert_msg(strstr(err.message, ro) != NULL, "message: %s", err.message);
        ck_assert_msg(strstr(err.message, strerror(EACCES)) != NULL, "message: %s", err.message);
        rmdir(ro);
        free(inro);
        free(ro);
    }
    unlink(file);
    rmdir(dir);
    free(under);
    free(file);
    free(path);
    free(missing);
    free(dir);
}
END_TEST

START_TEST(test_misuse_is_refused)
{
    char *dir = scratch_dir();
    char *path = join(dir, "out.h5");
    cc_model m = make_model();
    cc_error err = {{0}};
    frame_store s;
    fill_frame(&s, 0, 0, 3, 2);
    cc_event e = event_of(0, 0);
    cc_sample_summary sum = summary_of(0);

    cc_h5 *h = cc_h5_create(path, &m, 1, &err);
    ck_assert_ptr_nonnull(h);
    /* Outside a sample. */
    ck_assert_int_ne(cc_h5_frame(h, &s.frame, &err), 0);
    ck_assert_ptr_nonnull(strstr(err.message, "outside a sample"));
    ck_assert_int_ne(cc_h5_event(h, &e, &err), 0);
    ck_assert_int_ne(cc_h5_end_sample(h, &sum, &err), 0);
    ck_assert_int_ne(cc_h5_begin_sample(h, -1, &err), 0);

    ck_assert_int_eq(cc_h5_begin_sample(h, 0, &err), 0);
    /* One sample at a time. */
    ck_assert_int_ne(cc_h5_begin_sample(h, 1, &err), 0);
    ck_assert_ptr_nonnull(strstr(err.message, "still open"));
    /* Inconsistent frames. */
    cc_frame bad = s.frame;
    bad.x = NULL;
    ck_assert_int_ne(cc_h5_frame(h, &bad, &err), 0);
    bad = s.frame;
    bad.n_springs = 4;
    ck_assert_int_ne(cc_h5_frame(h, &bad, &err), 0);
    ck_assert_int_ne(cc_h5_frame(h, NULL, &err), 0);
    ck_assert_int_eq(cc_h5_frame(h, &s.frame, &err), 0);
    /* The summary must be of the open sample. */
    cc_sample_summary other = summary_of(5);
    ck_assert_int_ne(cc_h5_end_sample(h, &other, &err), 0);
    ck_assert_int_eq(cc_h5_end_sample(h, &sum, &err), 0);
    /* An index already written. */
    ck_assert_int_ne(cc_h5_begin_sample(h, 0, &err), 0);
    ck_assert_ptr_nonnull(strstr(err.message, "already written"));
    ck_assert_int_eq(cc_h5_begin_sample(h, 1, &err), 0);
    /* Commit with a sample open fails, and leaves no file at either name. */
    ck_assert_int_ne(cc_h5_commit(h, &err), 0);
    ck_assert_ptr_nonnull(strstr(err.message, "still open"));
    ck_assert(!exists(path));
    ck_assert_int_eq(temps_in(dir), 0);

    /* After a commit the handle is gone: every call on it is refused. */
    h = cc_h5_create(path, &m, 1, &err);
    ck_assert_ptr_nonnull(h);
    ck_assert_int_eq(cc_h5_commit(h, &err), 0);
    h = NULL;
    ck_assert_int_ne(cc_h5_frame(h, &s.frame, &err), 0);
    ck_assert_ptr_nonnull(strstr(err.message, "no open output"));
    ck_assert_int_ne(cc_h5_event(h, &e, &err), 0);
    ck_assert_int_ne(cc_h5_begin_sample(h, 0, &err), 0);
    ck_assert_int_ne(cc_h5_end_sample(h, &sum, &err), 0);
    ck_assert_int_ne(cc_h5_commit(h, &err), 0);
    cc_h5_abort(h);
    /* The committed file has no samples. */
    hid_t file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    ck_assert(file >= 0);
    ck_assert_int_eq(attr_int(file, "/", "samples", 8), 0);
    H5Fclose(file);

    unlink(path);
    rmdir(dir);
    free(path);
    free(dir);
}
END_TEST

/* An HDF5 call that fails (an attribute with an empty name) is reported with
 * the object it concerned, and the half-made file is removed. */
static const cc_param_spec nameless_params[] = {
    {"", CC_PARAM_REAL, 0, 1, 0, HUGE_VAL, 0, "", "no name"},
};
static const cc_plugin_descriptor nameless_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_DIVISION,
    .name = "nameless",
    .summary = "a parameter without a name",
    .params = nameless_params,
    .n_params = 1,
    .config_size = sizeof(double),
};

START_TEST(test_hdf5_failure_reported)
{
    char *dir = scratch_dir();
    char *path = join(dir, "out.h5");
    cc_model m = make_model();
    double value = 1;
    m.mechanism[CC_KIND_DIVISION].descriptor = &nameless_descriptor;
    m.mechanism[CC_KIND_DIVISION].path = "(built in)";
    m.mechanism[CC_KIND_DIVISION].config = &value;
    cc_error err = {{0}};
    ck_assert_ptr_null(cc_h5_create(path, &m, 1, &err));
    ck_assert_msg(strstr(err.message, "/parameters/mechanisms/division") != NULL, "message: %s",
                  err.message);
    ck_assert_int_eq(rmdir(dir), 0); /* nothing left behind */
    free(path);
    free(dir);
}
END_TEST

/* More frames than one block: rows are written while the sample runs, and
 * every row arrives. */
#define BIG_FRAMES 10000
#define BIG_CELLS  50

START_TEST(test_block_flushing)
{
    char *dir = scratch_dir();
    char *path = join(dir, "big.h5");
    cc_model m = make_model();
    m.observables = CC_OBS_CELLS | CC_OBS_SPRINGS; /* no events: their group is absent */
    cc_error err = {{0}};
    cc_h5 *h = cc_h5_create(path, &m, 7, &err);
    ck_assert_ptr_nonnull(h);
    ck_assert_int_eq(cc_h5_begin_sample(h, 3, &err), 0);
    frame_store s;
    for (long f = 0; f < BIG_FRAMES; f++) {
        fill_frame(&s, 3, f, BIG_CELLS, BIG_CELLS - 1);
        ck_assert(cc_h5_frame(h, &s.frame, &err) == 0);
    }
    cc_event e = event_of(3, 0);
    ck_assert_int_eq(cc_h5_event(h, &e, &err), 0); /* accepted and dropped */

    /* Mid-sample, the file already holds all but at most one block of x. */
    {
        char *tmp = find_temp(dir);
        ck_assert_ptr_nonnull(tmp);
        hid_t file = H5Fopen(tmp, H5F_ACC_RDONLY, H5P_DEFAULT);
        free(tmp);
        ck_assert(file >= 0);
        hid_t d = H5Dopen2(file, "/samples/000003/cells/x", H5P_DEFAULT);
        ck_assert(d >= 0);
        hid_t sp = H5Dget_space(d);
        hsize_t dims;
        H5Sget_simple_extent_dims(sp, &dims, NULL);
        hsize_t block = CC_H5U_BLOCK_BYTES / sizeof(double);
        ck_assert_uint_lt(dims, (hsize_t)BIG_FRAMES * BIG_CELLS);
        ck_assert_uint_ge(dims + block, (hsize_t)BIG_FRAMES * BIG_CELLS);
        ck_assert_uint_eq(dims % block, 0);
        H5Sclose(sp);
        H5Dclose(d);
        H5Fclose(file);
    }

    cc_sample_summary sum = summary_of(3);
    ck_assert_int_eq(cc_h5_end_sample(h, &sum, &err), 0);
    ck_assert_msg(cc_h5_commit(h, &err) == 0, "%s", err.message);

    hid_t file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    ck_assert(file >= 0);
    hsize_t n;
    int64_t *step = read_i64(file, "/samples/000003/frames/step", &n);
    ck_assert_uint_eq(n, BIG_FRAMES);
    int64_t *coff = read_i64(file, "/samples/000003/frames/cell_offset", &n);
    ck_assert_uint_eq(n, BIG_FRAMES + 1);
    int64_t *soff = read_i64(file, "/samples/000003/frames/spring_offset", &n);
    ck_assert_uint_eq(n, BIG_FRAMES + 1);
    double *x = read_f64(file, "/samples/000003/cells/x", &n);
    ck_assert_uint_eq(n, (hsize_t)BIG_FRAMES * BIG_CELLS);
    int8_t *pol = read_all(file, "/samples/000003/cells/polarity", H5T_NATIVE_INT8, 1, &n);
    ck_assert_uint_eq(n, (hsize_t)BIG_FRAMES * BIG_CELLS);
    double *spring = read_f64(file, "/samples/000003/springs/tension", &n);
    ck_assert_uint_eq(n, (hsize_t)BIG_FRAMES * (BIG_CELLS - 1));
    ck_assert_int_eq(coff[BIG_FRAMES], (int64_t)BIG_FRAMES * BIG_CELLS);
    ck_assert_int_eq(soff[BIG_FRAMES], (int64_t)BIG_FRAMES * (BIG_CELLS - 1));
    const long probe[] = {0, 1, 163, 164, 4999, 9999};
    for (size_t i = 0; i < sizeof probe / sizeof probe[0]; i++) {
        long f = probe[i];
        ck_assert_int_eq(step[f], f * 10);
        ck_assert_int_eq(coff[f], (int64_t)f * BIG_CELLS);
        for (long j = 0; j < BIG_CELLS; j += 7) {
            ck_assert(x[f * BIG_CELLS + j] == cell_value(3, f, j, 0));
            ck_assert_int_eq(pol[f * BIG_CELLS + j], ((j + f) % 2) ? 1 : -1);
        }
        ck_assert(spring[f * (BIG_CELLS - 1) + 48] == cell_value(3, f, 48, 5));
    }
    ck_assert(H5Lexists(file, "/samples/000003/events", H5P_DEFAULT) == 0);
    H5Fclose(file);
    free(step), free(coff), free(soff), free(x), free(pol), free(spring);
    unlink(path);
    rmdir(dir);
    free(path);
    free(dir);
}
END_TEST

/* ---- summary JSON -------------------------------------------------------------- */

/* The text of the object after `"key": ` (from its '{' to the matching '}'). */
static char *object_of(const char *json, const char *key)
{
    char pat[64];
    snprintf(pat, sizeof pat, "\"%s\": {", key);
    const char *start = strstr(json, pat);
    ck_assert_msg(start != NULL, "no object %s", key);
    start = strchr(start, '{');
    const char *end = strchr(start, '}');
    ck_assert_ptr_nonnull(end);
    return strndup(start, (size_t)(end - start + 1));
}

/* The number after `"key": ` in obj; NAN when the value is null. */
static double number_of(const char *obj, const char *key)
{
    char pat[64];
    snprintf(pat, sizeof pat, "\"%s\": ", key);
    const char *p = strstr(obj, pat);
    ck_assert_msg(p != NULL, "no key %s in %s", key, obj);
    p += strlen(pat);
    if (!strncmp(p, "null", 4)) return NAN;
    char *end;
    double v = strtod(p, &end);
    ck_assert_msg(end != p, "no number for %s", key);
    return v;
}

static void assert_close(double got, double want)
{
    ck_assert_msg(fabs(got - want) <= 1e-12 * fmax(1.0, fabs(want)), "got %.17g want %.17g", got,
                  want);
}

START_TEST(test_summary_json)
{
    char *dir = scratch_dir();
    char *path = join(dir, "summary.json");
    cc_model m = make_model();
    m.source = (char *)"dir\\with \"quotes\"\n.yaml";
    cc_sample_summary s[3] = {
        {.sample = 0,
         .steps = 20000,
         .time_final = 200.0,
         .cells_initial = 50,
         .cells_final = 50,
         .com_initial = 0.0,
         .com_final = 1.5,
         .protrusions = 1234,
         .mean_cycle_time = 0.71,
         .flips = 12,
         .first_flip_time = 1.05,
         .divisions = 0},
        {.sample = 1,
         .steps = 20000,
         .time_final = 200.0,
         .cells_initial = 50,
         .cells_final = 52,
         .com_initial = 1.0,
         .com_final = -2.0,
         .protrusions = 1000,
         .mean_cycle_time = NAN,
         .flips = 0,
         .first_flip_time = NAN,
         .divisions = 2},
        {.sample = 2,
         .steps = 20000,
         .time_final = 200.0,
         .cells_initial = 50,
         .cells_final = 57,
         .com_initial = -0.5,
         .com_final = 4.0,
         .protrusions = 1099,
         .mean_cycle_time = 0.8,
         .flips = 3,
         .first_flip_time = 2.5,
         .divisions = 7},
    };
    cc_error err = {{0}};
    ck_assert_msg(cc_summary_write(path, &m, 99, 1.25, s, 3, &err) == 0, "%s", err.message);
    ck_assert_int_eq(temps_in(dir), 0);
    char *json = cc_test_slurp(path);

    ck_assert_ptr_nonnull(strstr(json, "\"cellclutch_version\": \"" CELLCLUTCH_VERSION "\""));
    ck_assert_ptr_nonnull(strstr(json, "\"model\": \"toy \\\"model\\\"\""));
    ck_assert_ptr_nonnull(strstr(json, "\"source\": \"dir\\\\with \\\"quotes\\\"\\n.yaml\""));
    ck_assert_ptr_nonnull(strstr(json, "\"params.dt=0.005\""));
    ck_assert_ptr_nonnull(strstr(json, "\"mechanisms.division.plugin=none\""));
    ck_assert_ptr_nonnull(strstr(json, "\"seed\": 99,"));
    ck_assert_ptr_nonnull(strstr(json, "\"wall_seconds\": 1.25,"));
    ck_assert_ptr_nonnull(strstr(json, "\"n_samples\": 3,"));
    ck_assert_ptr_nonnull(strstr(json, "\"protrusions\": 1234,"));
    ck_assert_ptr_nonnull(strstr(json, "\"first_flip_time\": 1.05,"));
    ck_assert_ptr_nonnull(strstr(json, "\"first_flip_time\": null,"));
    ck_assert_ptr_nonnull(strstr(json, "\"mean_cycle_time\": null,"));
    ck_assert_ptr_nonnull(strstr(json, "\"com_shift\": -3,"));
    ck_assert_ptr_null(strstr(json, " nan")); /* as a value; "provenance" holds the letters */
    ck_assert_ptr_null(strstr(json, "-nan"));
    ck_assert_ptr_null(strstr(json, "NaN"));

    /* Hand-computed mean and sem. */
    char *mean = object_of(json, "mean");
    char *sem = object_of(json, "sem");
    char *count = object_of(json, "n");
    /* com_shift: 1.5, -3.0, 4.5 */
    double shift_mean = 1.0;
    double shift_sem = sqrt(((0.25 + 16.0 + 12.25) / 2.0) / 3.0);
    assert_close(number_of(mean, "com_shift"), shift_mean);
    assert_close(number_of(sem, "com_shift"), shift_sem);
    assert_close(number_of(mean, "mean_speed"), shift_mean / 200.0);
    /* cells_final: 50, 52, 57 -> mean 53, deviations -3, -1, 4 */
    assert_close(number_of(mean, "cells_final"), 53.0);
    assert_close(number_of(sem, "cells_final"), sqrt((9.0 + 1.0 + 16.0) / 2.0 / 3.0));
    /* protrusions: 1234, 1000, 1099 -> 1111 */
    assert_close(number_of(mean, "protrusions"), 1111.0);
    assert_close(number_of(sem, "protrusions"),
                 sqrt((123.0 * 123.0 + 111.0 * 111.0 + 12.0 * 12.0) / 2.0 / 3.0));
    /* mean_cycle_time over the two samples that have one: 0.71, 0.8 */
    assert_close(number_of(mean, "mean_cycle_time"), 0.755);
    assert_close(number_of(sem, "mean_cycle_time"), sqrt(2 * 0.045 * 0.045 / 1.0 / 2.0));
    /* flips: 12, 0, 3 -> 5 */
    assert_close(number_of(mean, "flips"), 5.0);
    assert_close(number_of(sem, "flips"), sqrt((49.0 + 25.0 + 4.0) / 2.0 / 3.0));
    /* first_flip_time: 1.05, 2.5 */
    assert_close(number_of(mean, "first_flip_time"), 1.775);
    assert_close(number_of(sem, "first_flip_time"), sqrt(2 * 0.725 * 0.725 / 1.0 / 2.0));
    /* divisions: 0, 2, 7 -> 3 */
    assert_close(number_of(mean, "divisions"), 3.0);
    assert_close(number_of(sem, "divisions"), sqrt((9.0 + 1.0 + 16.0) / 2.0 / 3.0));
    /* The test helper agrees with the formula used above. */
    assert_close(number_of(sem, "divisions"), cc_test_sem(9.0, 53.0, 3));
    ck_assert(number_of(count, "com_shift") == 3);
    ck_assert(number_of(count, "mean_cycle_time") == 2);
    ck_assert(number_of(count, "first_flip_time") == 2);
    free(mean), free(sem), free(count), free(json);

    /* One sample with no flip: its mean is null, and so is every sem. */
    s[1].sample = 0;
    ck_assert_int_eq(cc_summary_write(path, &m, 99, 0.5, &s[1], 1, &err), 0);
    json = cc_test_slurp(path);
    mean = object_of(json, "mean");
    sem = object_of(json, "sem");
    ck_assert(isnan(number_of(mean, "first_flip_time")));
    ck_assert(number_of(mean, "com_shift") == -3.0);
    ck_assert(isnan(number_of(sem, "com_shift")));
    free(mean), free(sem), free(json);

    /* A missing folder is named in the message. */
    char *missing = join(dir, "nope");
    char *bad = join(missing, "s.json");
    ck_assert_int_ne(cc_summary_write(bad, &m, 1, 0, s, 3, &err), 0);
    ck_assert_ptr_nonnull(strstr(err.message, missing));

    unlink(path);
    ck_assert_int_eq(rmdir(dir), 0);
    free(bad), free(missing), free(path), free(dir);
}
END_TEST

START_TEST(test_json_numbers_round_trip)
{
    const double values[] = {0.1,
                             1.0 / 3.0,
                             200.0,
                             -0.0,
                             1e-300,
                             6.02214076e23,
                             0.71,
                             4.9406564584124654e-324,
                             1.7976931348623157e308};
    char buf[40];
    for (size_t i = 0; i < sizeof values / sizeof values[0]; i++) {
        cc_json_format_double(buf, sizeof buf, values[i]);
        ck_assert_msg(strtod(buf, NULL) == values[i], "%s", buf);
    }
    cc_json_format_double(buf, sizeof buf, 0.1);
    ck_assert_str_eq(buf, "0.1"); /* the shortest form, not 0.10000000000000001 */
    cc_json_format_double(buf, sizeof buf, NAN);
    ck_assert_str_eq(buf, "null");
    cc_json_format_double(buf, sizeof buf, -HUGE_VAL);
    ck_assert_str_eq(buf, "null");

    /* Control characters are escaped; nesting misuse is reported. */
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    cc_json j;
    cc_json_init(&j, f);
    cc_json_begin_array(&j);
    cc_json_string(&j, "a\x01z\x7f");
    cc_json_end_array(&j);
    ck_assert(!cc_json_failed(&j));
    cc_json_end_array(&j);
    ck_assert(cc_json_failed(&j));
    fclose(f);
    ck_assert_ptr_nonnull(strstr(text, "\"a\\u0001z\\u007f\""));
    free(text);
}
END_TEST

/* ---- output targets and colliding paths -------------------------------------- */

/* cc_output_target_check's verdict on path: 0, or -1 with the message
 * containing `want`. */
static void assert_target(const char *path, const char *want)
{
    cc_error err = {{0}};
    int rc = cc_output_target_check("output", path, &err);
    if (!want) {
        ck_assert_msg(rc == 0, "%s refused: %s", path, err.message);
        return;
    }
    ck_assert_msg(rc == -1, "%s accepted; expected: %s", path, want);
    ck_assert_msg(strstr(err.message, want) != NULL, "%s: message '%s' lacks '%s'", path,
                  err.message, want);
}

START_TEST(test_output_targets)
{
    char *dir = scratch_dir();
    char *fifo = join(dir, "fifo"), *sock = join(dir, "sock"), *to_null = join(dir, "to_null");
    char *dangling = join(dir, "dangling"), *file = join(dir, "file"), *to_file = join(dir, "lnk");
    char *fresh = join(dir, "fresh.h5"), *dot = join(dir, ".."), *slash = join(dir, "sub/");
    ck_assert_int_eq(mkfifo(fifo, 0644), 0);
    int sfd = socket(AF_UNIX, SOCK_STREAM, 0);
    struct sockaddr_un addr = {.sun_family = AF_UNIX};
    ck_assert(strlen(sock) < sizeof addr.sun_path);
    strcpy(addr.sun_path, sock);
    ck_assert_int_eq(bind(sfd, (struct sockaddr *)&addr, sizeof addr), 0);
    ck_assert_int_eq(symlink("/dev/null", to_null), 0);
    ck_assert_int_eq(symlink("nowhere", dangling), 0);
    fclose(fopen(file, "w"));
    ck_assert_int_eq(symlink("file", to_file), 0);

    assert_target("/dev/null", "it is a character device");
    assert_target(fifo, "it is a FIFO");
    assert_target(sock, "it is a socket");
    assert_target(to_null, "it is a character device");
    assert_target(dangling, "a symbolic link to nothing");
    assert_target(dir, "it is a folder");
    assert_target(dot, "it names a folder");
    assert_target(slash, "it names a folder");
    assert_target("", "the path is empty");
    assert_target("/dev/shm/cellclutch-check.h5", "it is under /dev");
    assert_target("/dev", "it is a folder");
    assert_target(file, NULL);
    assert_target(to_file, NULL);
    assert_target(fresh, NULL);
    ck_assert(!exists(fresh)); /* checking creates nothing */
    ck_assert(!exists("/dev/shm/cellclutch-check.h5"));

    /* writable checks create a temporary and remove it */
    cc_error err = {{0}};
    ck_assert_int_eq(cc_temp_check_writable("output", fresh, &err), 0);
    ck_assert_int_eq(temps_in(dir), 0);
    ck_assert(!exists(fresh));

    const char *all[] = {fifo, sock, to_null, dangling, file, to_file};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        unlink(all[i]);
    close(sfd);
    rmdir(dir);
    free(fifo), free(sock), free(to_null), free(dangling), free(file), free(to_file);
    free(fresh), free(dot), free(slash), free(dir);
}
END_TEST

/* cc_paths_distinct on an output `a` and another path `b` (an output, or
 * the model file when b_input): whether they were found to collide. */
static int collide(const char *a, const char *b, int b_input)
{
    cc_named_path paths[] = {{"output", a, 1}, {b_input ? "model file" : "summary", b, !b_input}};
    cc_error err = {{0}};
    int rc = cc_paths_distinct(paths, 2, &err);
    if (rc != 0) {
        ck_assert_msg(strstr(err.message, "is the same file as") != NULL, "message: %s",
                      err.message);
        ck_assert_msg(strstr(err.message, a) && strstr(err.message, b), "message: %s", err.message);
    }
    return rc != 0;
}

START_TEST(test_colliding_paths)
{
    char *dir = scratch_dir();
    char *sub = join(dir, "sub"), *x = join(dir, "x.h5"), *y = join(dir, "y.h5");
    char *hard = join(dir, "hard.h5"), *soft = join(dir, "soft.h5");
    char *via_sub = join(dir, "sub/../x.h5"), *via_dot = join(dir, "./x.h5");
    char *model = join(dir, "m.yaml"), *new_a = join(dir, "new.h5");
    char *new_b = join(dir, "sub/../new.h5");
    ck_assert_int_eq(mkdir(sub, 0755), 0);
    fclose(fopen(x, "w"));
    fclose(fopen(model, "w"));
    ck_assert_int_eq(link(x, hard), 0);
    ck_assert_int_eq(symlink("x.h5", soft), 0);

    ck_assert(collide(x, x, 0));
    ck_assert(collide(x, via_dot, 0));
    ck_assert(collide(x, via_sub, 0));
    ck_assert(collide(x, hard, 0));
    ck_assert(collide(soft, x, 0));
    ck_assert(collide(model, model, 1));
    ck_assert(collide(new_a, new_b, 0)); /* neither exists yet */
    ck_assert(!collide(x, y, 0));
    ck_assert(!collide(new_a, x, 0));
    ck_assert(!collide(x, model, 1));

    /* NULL paths are not in use; two inputs may be one file */
    cc_named_path some[] = {{"model file", model, 0}, {"output", NULL, 1}, {"plugin", model, 0}};
    cc_error err = {{0}};
    ck_assert_int_eq(cc_paths_distinct(some, 3, &err), 0);

    unlink(soft), unlink(hard), unlink(x), unlink(model), rmdir(sub), rmdir(dir);
    free(sub), free(x), free(y), free(hard), free(soft), free(via_sub), free(via_dot);
    free(model), free(new_a), free(new_b), free(dir);
}
END_TEST

/* ---- an interrupted sample's last frame --------------------------------------- */

static void interrupt_now(int sig)
{
    (void)sig;
    kill(getpid(), SIGINT); /* as Ctrl-C would, caught by the run's handler */
}

/* Run `threads` x `samples` of a long model to `path`, interrupted by
 * SIGINT after a fraction of a second; the run must report it. */
static void run_interrupted(const char *path, int threads, long samples, const char *checkpoint)
{
    cc_plugin_registry *reg = cc_registry_new(cc_static_plugins);
    cc_model m;
    cc_diag d = {0};
    ck_assert_int_eq(cc_model_load_text(&m, "stop.yaml",
                                        "cells: {count: 10}\nrun: {steps: 100000000}\n"
                                        "output: {every: 997}\n",
                                        NULL, 0, reg, &d),
                     0);
    cc_diag_free(&d);
    cc_run_options o = {.output_path = path,
                        .seed = 1,
                        .samples = samples,
                        .threads = threads,
                        .checkpoint_every = checkpoint ? 1000000000L : 0,
                        .checkpoint_path = checkpoint};
    signal(SIGALRM, interrupt_now);
    struct itimerval soon = {.it_value = {.tv_sec = 0, .tv_usec = 300000}};
    ck_assert_int_eq(setitimer(ITIMER_REAL, &soon, NULL), 0);
    cc_run_result result;
    cc_error err = {{0}};
    int rc = cc_run(&m, &o, &result, &err);
    ck_assert_msg(rc == CC_RUN_INTERRUPTED, "rc %d: %s", rc, err.message);
    ck_assert_int_eq(result.signal, SIGINT);
    ck_assert_int_ge(result.n_samples, 1);
    free(result.samples);
    cc_model_free(&m);
    cc_registry_free(reg);
}

/* Every sample written: its steps attribute, its entry of stopped_at_step
 * and its last frame's step are the same number, a step the loop did not
 * record on its own (the stop came between two recorded frames). */
static void assert_last_frames_say_steps(const char *path)
{
    hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    ck_assert_int_ge(f, 0);
    long long n = attr_int(f, ".", "samples", 8);
    hsize_t n_stopped;
    int64_t *stopped = NULL;
    {
        hid_t a = H5Aopen_by_name(f, ".", "stopped_at_step", H5P_DEFAULT, H5P_DEFAULT);
        ck_assert_int_ge(a, 0);
        hid_t sp = H5Aget_space(a);
        n_stopped = (hsize_t)H5Sget_simple_extent_npoints(sp);
        stopped = malloc(n_stopped * sizeof *stopped);
        ck_assert(H5Aread(a, H5T_NATIVE_INT64, stopped) >= 0);
        H5Sclose(sp);
        H5Aclose(a);
    }
    ck_assert_uint_eq(n_stopped, (hsize_t)n);
    int off_grid = 0;
    for (long long s = 0; s < n; s++) {
        char group[64], dset[96];
        snprintf(group, sizeof group, "samples/%06lld", s);
        snprintf(dset, sizeof dset, "%s/frames/step", group);
        long long steps = attr_int(f, group, "steps", 8);
        hsize_t n_frames;
        int64_t *frame_step = read_i64(f, dset, &n_frames);
        ck_assert_uint_ge(n_frames, 2);
        ck_assert_msg(frame_step[n_frames - 1] == steps,
                      "sample %lld: steps = %lld but its last frame is step %lld", s, steps,
                      (long long)frame_step[n_frames - 1]);
        ck_assert_int_eq(stopped[s], steps);
        ck_assert_int_lt(frame_step[n_frames - 2], steps); /* no frame twice */
        if (steps < 100000000 && steps % 997 != 0) off_grid = 1;
        free(frame_step);
    }
    /* SIGINT stopped at least one sample between recorded frames (the
     * chance that every one stopped on a multiple of 997 is negligible) */
    ck_assert(off_grid);
    free(stopped);
    H5Fclose(f);
}

START_TEST(test_interrupted_last_frame)
{
    char *dir = scratch_dir();
    char *serial = join(dir, "serial.h5"), *parallel = join(dir, "parallel.h5");
    char *checkpointed = join(dir, "checkpointed.h5"), *ck = join(dir, "checkpointed.h5.ckpt");
    run_interrupted(serial, 1, 3, NULL);
    assert_last_frames_say_steps(serial);
    run_interrupted(parallel, 2, 4, NULL);
    assert_last_frames_say_steps(parallel);
    run_interrupted(checkpointed, 1, 3, ck); /* a checkpoint of the stop, too */
    assert_last_frames_say_steps(checkpointed);
    ck_assert(exists(ck));
    ck_assert_int_eq(temps_in(dir), 0);
    unlink(serial), unlink(parallel), unlink(checkpointed), unlink(ck), rmdir(dir);
    free(serial), free(parallel), free(checkpointed), free(ck), free(dir);
}
END_TEST

/* Chunks the writer packs itself (shuffle and deflate by libdeflate, the
 * noise planes stored) read back through HDF5's own filters bit for bit:
 * random doubles (whose low bytes are stored), structured integers, a
 * short column and one of several chunks and a partial one, at every
 * setting. */
static uint64_t lcg(uint64_t *state)
{
    *state = *state * 6364136223846793005ULL + 1442695040888963407ULL;
    return *state >> 11;
}

START_TEST(test_packed_chunks_read_back)
{
    char *dir = scratch_dir();
    char *path = join(dir, "packed.h5");
    const struct {
        int level, by_planes;
        double noise;
    } settings[] = {{0, 0, 1.0 / 64}, {1, 0, 1.0 / 64}, {1, 1, 1.0 / 64},
                    {1, 1, 1.0 / 8},  {6, 0, 1.0 / 64}, {12, 0, 1.0 / 64}};
    enum { ROWS = 3 * (CC_H5U_BLOCK_BYTES / 8) + 123 };
    double *noise = malloc(ROWS * sizeof *noise), *steps = malloc(ROWS * sizeof *steps);
    long *ids = malloc(ROWS * sizeof *ids);
    int *small = malloc(ROWS * sizeof *small);
    uint64_t state = 1;
    for (size_t i = 0; i < ROWS; i++) {
        /* a random mantissa: its six low bytes are noise */
        uint64_t bits = (uint64_t)(1023 + i % 4) << 52 | (lcg(&state) & ((1ULL << 52) - 1));
        memcpy(&noise[i], &bits, sizeof bits);
        steps[i] = (double)i * 0.25;
        ids[i] = (long)(i % 50) - (i % 7 == 0 ? 60 : 0);
        small[i] = (int)(lcg(&state) % 9) - 1;
    }
    for (size_t k = 0; k < sizeof settings / sizeof settings[0]; k++) {
        if (settings[k].level > 0 && !cc_h5u_compression_available()) continue;
        cc_error err = {{0}};
        cc_h5u_packer packer;
        ck_assert_int_eq(cc_h5u_packer_init(&packer, settings[k].level, settings[k].by_planes,
                                            settings[k].noise, &err),
                         0);
        hid_t file = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
        ck_assert(file >= 0);
        cc_h5u_column c[8];
        memset(c, 0, sizeof c);
        const char *names[8] = {"noise", "steps", "ids", "i8", "i32", "short", "zeros", "late"};
        const cc_h5u_type types[8] = {CC_H5U_F64, CC_H5U_F64, CC_H5U_I64, CC_H5U_I8,
                                      CC_H5U_I32, CC_H5U_F64, CC_H5U_F64, CC_H5U_F64};
        for (int i = 0; i < 8; i++)
            ck_assert_msg(cc_h5u_column_create(&c[i], file, names[i], names[i], types[i], NULL,
                                               &packer, &err) == 0,
                          "%s", err.message);
        c[2].period = c[3].period = 50; /* repeats one and two periods back */
        /* in uneven pieces, so that chunks fill across calls */
        for (size_t at = 0; at < ROWS;) {
            size_t n = at % 3 == 0 ? 1 : 997;
            if (n > ROWS - at) n = ROWS - at;
            ck_assert_int_eq(cc_h5u_column_f64(&c[0], noise + at, n, &err), 0);
            ck_assert_int_eq(cc_h5u_column_f64(&c[1], steps + at, n, &err), 0);
            ck_assert_int_eq(cc_h5u_column_long(&c[2], ids + at, n, &err), 0);
            ck_assert_int_eq(cc_h5u_column_int(&c[3], small + at, n, &err), 0);
            ck_assert_int_eq(cc_h5u_column_int(&c[4], small + at, n, &err), 0);
            at += n;
        }
        ck_assert_int_eq(cc_h5u_column_f64(&c[5], noise, 5, &err), 0);
        ck_assert_int_eq(cc_h5u_column_flush(&c[5], &err), 0); /* partial, then rewritten */
        ck_assert_int_eq(cc_h5u_column_f64(&c[5], noise + 5, 2, &err), 0);
        /* zeros: never written (HDF5 reads the fill value 0); late: a whole
         * chunk of zeros, a partial one flushed while still zero, then the
         * values in that same chunk, then zeros again to the end */
        enum { CHUNK_ROWS = CC_H5U_BLOCK_BYTES / 8, SPLIT = CHUNK_ROWS + 600 };
        double *late = calloc(ROWS, sizeof *late), *nothing = calloc(ROWS, sizeof *nothing);
        for (size_t i = CHUNK_ROWS + 700; i < 2 * CHUNK_ROWS + 9; i++)
            late[i] = steps[i] + 1;
        ck_assert_int_eq(cc_h5u_column_f64(&c[6], nothing, ROWS, &err), 0);
        ck_assert_int_eq(cc_h5u_column_f64(&c[7], late, SPLIT, &err), 0);
        ck_assert_int_eq(cc_h5u_column_flush(&c[7], &err), 0);
        ck_assert_int_eq(cc_h5u_column_f64(&c[7], late + SPLIT, ROWS - SPLIT, &err), 0);
        for (int i = 0; i < 8; i++) {
            ck_assert_int_eq(cc_h5u_column_close(&c[i], &err), 0);
            cc_h5u_column_free(&c[i]);
        }
        cc_h5u_packer_free(&packer);
        ck_assert(H5Fclose(file) >= 0);

        file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
        ck_assert(file >= 0);
        assert_f64_dataset(file, "/noise", noise, ROWS);
        assert_f64_dataset(file, "/steps", steps, ROWS);
        assert_f64_dataset(file, "/zeros", nothing, ROWS);
        assert_f64_dataset(file, "/late", late, ROWS);
        /* no chunk of zeros takes a byte: late stores only the chunks its
         * values reach into */
        hid_t zd = H5Dopen2(file, "/zeros", H5P_DEFAULT), ld = H5Dopen2(file, "/late", H5P_DEFAULT);
        ck_assert_uint_eq(H5Dget_storage_size(zd), 0);
        hsize_t n_chunks = 0;
        hid_t lspace = H5Dget_space(ld);
        ck_assert(H5Dget_num_chunks(ld, lspace, &n_chunks) >= 0);
        H5Sclose(lspace);
        hid_t lcpl = H5Dget_create_plist(ld);
        hsize_t rows_per_chunk = 0;
        ck_assert_int_eq(H5Pget_chunk(lcpl, 1, &rows_per_chunk), 1);
        H5Pclose(lcpl);
        ck_assert_uint_eq(n_chunks, (2 * CHUNK_ROWS + 8) / rows_per_chunk -
                                        (CHUNK_ROWS + 700) / rows_per_chunk + 1);
        H5Dclose(zd);
        H5Dclose(ld);
        free(late);
        free(nothing);
        assert_f64_dataset(file, "/short", noise, 7);
        hsize_t n;
        int64_t *id = read_i64(file, "/ids", &n);
        ck_assert_uint_eq(n, ROWS);
        for (size_t i = 0; i < ROWS; i++)
            ck_assert_int_eq(id[i], ids[i]);
        free(id);
        int8_t *i8 = read_all(file, "/i8", H5T_NATIVE_INT8, 1, &n);
        ck_assert_uint_eq(n, ROWS);
        int32_t *i32 = read_all(file, "/i32", H5T_NATIVE_INT32, 4, &n);
        ck_assert_uint_eq(n, ROWS);
        for (size_t i = 0; i < ROWS; i++) {
            ck_assert_int_eq(i8[i], small[i]);
            ck_assert_int_eq(i32[i], small[i]);
        }
        free(i8);
        free(i32);

        /* The filters declared are the standard ones, at the level; the
         * random doubles' first chunk opens with a stored block (its low
         * bytes are noise) and takes more than their 5 noise planes. */
        hid_t d = H5Dopen2(file, "/noise", H5P_DEFAULT);
        hid_t dcpl = H5Dget_create_plist(d);
        if (settings[k].level == 0) {
            ck_assert_int_eq(H5Pget_nfilters(dcpl), 0);
        } else {
            ck_assert_int_eq(H5Pget_nfilters(dcpl), 2);
            unsigned flags, cd[4];
            size_t ncd = 4;
            ck_assert_int_eq(H5Pget_filter2(dcpl, 1, &flags, &ncd, cd, 0, NULL, NULL),
                             H5Z_FILTER_DEFLATE);
            ck_assert_uint_eq(cd[0], (unsigned)(settings[k].level < 9 ? settings[k].level : 9));
            hsize_t offset = 0;
            uint32_t mask = 1;
            unsigned char *raw = malloc(2 * CC_H5U_BLOCK_BYTES);
            hsize_t bytes = 0;
            ck_assert(H5Dget_chunk_storage_size(d, &offset, &bytes) >= 0);
            ck_assert(bytes > 5 * CC_H5U_BLOCK_BYTES / 8 && bytes < CC_H5U_BLOCK_BYTES);
            ck_assert(H5Dread_chunk(d, H5P_DEFAULT, &offset, &mask, raw) >= 0);
            ck_assert_uint_eq(mask, 0);
            ck_assert_uint_eq(raw[0], 0x78);
            ck_assert_msg(raw[2] == 0x00, "setting %zu: block header 0x%02x", k, raw[2]);
            free(raw);
        }
        H5Pclose(dcpl);
        H5Dclose(d);
        H5Fclose(file);
    }
    free(noise);
    free(steps);
    free(ids);
    free(small);
    unlink(path);
    rmdir(dir);
    free(path);
    free(dir);
}
END_TEST

/* output.compression reaches the file: none declares no filters, a level
 * declares deflate at that level. */
START_TEST(test_compression_setting)
{
    char *dir = scratch_dir();
    char *path = join(dir, "c.h5");
    const int settings[] = {CC_COMPRESSION_NONE, 6, CC_COMPRESSION_FAST, CC_COMPRESSION_DEFAULT};
    const int filters[] = {0, 2, 2, 2}, levels[] = {0, 6, 1, 1};
    for (size_t k = 0; k < sizeof settings / sizeof settings[0]; k++) {
        if (settings[k] != CC_COMPRESSION_NONE && !cc_h5u_compression_available()) continue;
        cc_model m = make_model();
        m.compression = settings[k];
        cc_error err = {{0}};
        cc_h5 *h = cc_h5_create(path, &m, 7, &err);
        ck_assert_ptr_nonnull(h);
        write_sample(h, 0);
        ck_assert_msg(cc_h5_commit(h, &err) == 0, "%s", err.message);
        hid_t file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
        check_sample(file, 0);
        hid_t d = H5Dopen2(file, "/samples/000000/cells/x", H5P_DEFAULT);
        hid_t dcpl = H5Dget_create_plist(d);
        ck_assert_int_eq(H5Pget_nfilters(dcpl), filters[k]);
        if (filters[k]) {
            unsigned flags, cd[4];
            size_t ncd = 4;
            ck_assert_int_eq(H5Pget_filter2(dcpl, 1, &flags, &ncd, cd, 0, NULL, NULL),
                             H5Z_FILTER_DEFLATE);
            ck_assert_uint_eq(cd[0], (unsigned)levels[k]);
        }
        H5Pclose(dcpl);
        H5Dclose(d);
        H5Fclose(file);
        unlink(path);
    }
    rmdir(dir);
    free(path);
    free(dir);
}
END_TEST

static Suite *output_suite(void)
{
    Suite *s = suite_create("output");
    TCase *tc = tcase_create("h5");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_roundtrip);
    tcase_add_test(tc, test_columns_from_the_list);
    tcase_add_test(tc, test_abort_leaves_nothing);
    tcase_add_test(tc, test_interrupted_file);
    tcase_add_test(tc, test_create_in_missing_folder);
    tcase_add_test(tc, test_misuse_is_refused);
    tcase_add_test(tc, test_hdf5_failure_reported);
    tcase_add_test(tc, test_block_flushing);
    tcase_add_test(tc, test_packed_chunks_read_back);
    tcase_add_test(tc, test_compression_setting);
    suite_add_tcase(s, tc);
    TCase *tj = tcase_create("summary");
    tcase_add_test(tj, test_summary_json);
    tcase_add_test(tj, test_json_numbers_round_trip);
    suite_add_tcase(s, tj);
    TCase *tp = tcase_create("paths");
    tcase_add_test(tp, test_output_targets);
    tcase_add_test(tp, test_colliding_paths);
    TCase *ti = tcase_create("interrupt");
    tcase_set_timeout(ti, 120);
    tcase_add_test(ti, test_interrupted_last_frame);
    suite_add_tcase(s, ti);
    suite_add_tcase(s, tp);
    return s;
}

CC_TEST_MAIN(output_suite)
