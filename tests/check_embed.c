/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libcellclutch's embedding API (include/cellclutch/engine.h): errors come
 * back as FILE:LINE:COL messages; a run's summaries are those of `cellclutch
 * run --summary` for the same model and seed; the frames kept in memory are
 * the HDF5 file's, read back with the HDF5 C API; a progress callback that
 * asks to stop keeps the samples so far. */
#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cellclutch/engine.h"
#include "test_util.h"

#define MODEL CC_SOURCE_DIR "/models/two_cells_head_on.yaml"

/* The number after "key": in text from `from` on (NAN for null). */
static double json_number(const char *from, const char *key)
{
    char pattern[64];
    snprintf(pattern, sizeof pattern, "\"%s\": ", key);
    const char *p = strstr(from, pattern);
    ck_assert_msg(p != NULL, "no %s in the summary", key);
    p += strlen(pattern);
    if (strncmp(p, "null", 4) == 0) return NAN;
    return strtod(p, NULL);
}

static void assert_same_number(double a, double b, const char *what, long sample)
{
    if (isnan(a) && isnan(b)) return;
    ck_assert_msg(a == b, "sample %ld: %s %.17g from the library, %.17g from the CLI", sample, what,
                  a, b);
}

static cellclutch_model *load(const char *const *sets, size_t n_sets)
{
    cellclutch_model *m = NULL;
    cellclutch_messages *msg = NULL;
    int rc = cellclutch_model_from_file(MODEL, sets, n_sets, NULL, &m, &msg);
    ck_assert_msg(rc == CELLCLUTCH_OK, "loading %s: %s", MODEL,
                  cellclutch_messages_count(msg) ? cellclutch_message(msg, 0) : "?");
    cellclutch_messages_free(msg);
    return m;
}

START_TEST(errors_are_messages_with_places)
{
    const char *yaml = "name: bad\n"
                       "cells:\n"
                       "  count: -3\n"
                       "run:\n"
                       "  stepz: 10\n";
    cellclutch_model *m = (cellclutch_model *)1;
    cellclutch_messages *msg = NULL;
    int rc = cellclutch_model_from_text("bad.yaml", yaml, NULL, 0, NULL, &m, &msg);
    ck_assert_int_eq(rc, CELLCLUTCH_BAD_INPUT);
    ck_assert_ptr_null(m);
    ck_assert_uint_ge(cellclutch_messages_count(msg), 2);
    int count_line = 0, stepz_line = 0;
    for (size_t i = 0; i < cellclutch_messages_count(msg); i++) {
        const char *s = cellclutch_message(msg, i);
        ck_assert_ptr_null(strchr(s, '\n'));
        if (strncmp(s, "bad.yaml:3:10: error:", 21) == 0) count_line = 1;
        if (strncmp(s, "bad.yaml:5:3: error:", 20) == 0) stepz_line = 1;
    }
    ck_assert_msg(count_line && stepz_line, "no FILE:LINE:COL message for both errors: %s",
                  cellclutch_message(msg, 0));
    ck_assert_ptr_null(cellclutch_message(msg, 999));
    cellclutch_messages_free(msg);

    /* a bad --set names the option */
    const char *sets[] = {"run.steps=many"};
    rc = cellclutch_model_from_file(MODEL, sets, 1, NULL, &m, &msg);
    ck_assert_int_eq(rc, CELLCLUTCH_BAD_INPUT);
    ck_assert_ptr_nonnull(strstr(cellclutch_message(msg, 0), "--set run.steps=many"));
    cellclutch_messages_free(msg);

    /* a missing file, NULL arguments: errors, never a crash */
    rc = cellclutch_model_from_file("/nonexistent/m.yaml", NULL, 0, NULL, &m, &msg);
    ck_assert_int_eq(rc, CELLCLUTCH_BAD_INPUT);
    ck_assert_ptr_nonnull(strstr(cellclutch_message(msg, 0), "/nonexistent/m.yaml"));
    cellclutch_messages_free(msg);
    ck_assert_int_eq(cellclutch_model_from_text(NULL, NULL, NULL, 0, NULL, &m, NULL),
                     CELLCLUTCH_BAD_INPUT);
    cellclutch_result *r;
    ck_assert_int_eq(cellclutch_run(NULL, NULL, &r, &msg), CELLCLUTCH_BAD_INPUT);
    ck_assert_ptr_null(r);
    cellclutch_messages_free(msg);
    ck_assert_str_eq(cellclutch_status_string(CELLCLUTCH_STOPPED), "stopped");
}
END_TEST

START_TEST(summary_is_the_command_lines)
{
    char json[] = "/tmp/cc_embed_XXXXXX";
    int fd = mkstemp(json);
    ck_assert_int_ge(fd, 0);
    close(fd);
    char cmd[1024];
    snprintf(cmd, sizeof cmd,
             "%s run %s --set run.steps=2000 --samples 3 --seed 11 --no-output -q --summary %s",
             CC_EXE, MODEL, json);
    ck_assert_int_eq(system(cmd), 0);
    char *text = cc_test_slurp(json);
    ck_assert_ptr_nonnull(text);

    const char *sets[] = {"run.steps=2000"};
    cellclutch_model *m = load(sets, 1);
    cellclutch_run_request rq;
    cellclutch_run_request_init(&rq);
    rq.samples = 3;
    rq.seed = 11;
    rq.seed_given = 1;
    rq.threads = 2;
    cellclutch_result *r = NULL;
    cellclutch_messages *msg = NULL;
    ck_assert_int_eq(cellclutch_run(m, &rq, &r, &msg), CELLCLUTCH_OK);
    ck_assert_int_eq(cellclutch_result_samples(r), 3);
    ck_assert_uint_eq(cellclutch_result_seed(r), 11);
    ck_assert_int_eq(cellclutch_result_stopped(r), 0);
    const char *at = strstr(text, "\"samples\": [");
    ck_assert_ptr_nonnull(at);
    for (long s = 0; s < 3; s++) {
        cellclutch_sample_summary sum;
        ck_assert_int_eq(cellclutch_result_summary(r, s, &sum), CELLCLUTCH_OK);
        char key[32];
        snprintf(key, sizeof key, "\"sample\": %ld,", s);
        at = strstr(at, key);
        ck_assert_ptr_nonnull(at);
        assert_same_number((double)sum.steps, json_number(at, "steps"), "steps", s);
        assert_same_number(sum.time_final, json_number(at, "time_final"), "time_final", s);
        assert_same_number((double)sum.cells_initial, json_number(at, "cells_initial"),
                           "cells_initial", s);
        assert_same_number((double)sum.cells_final, json_number(at, "cells_final"), "cells_final",
                           s);
        assert_same_number(sum.com_initial, json_number(at, "com_initial"), "com_initial", s);
        assert_same_number(sum.com_final, json_number(at, "com_final"), "com_final", s);
        assert_same_number((double)sum.protrusions, json_number(at, "protrusions"), "protrusions",
                           s);
        assert_same_number(sum.mean_cycle_time, json_number(at, "mean_cycle_time"),
                           "mean_cycle_time", s);
        assert_same_number((double)sum.flips, json_number(at, "flips"), "flips", s);
        assert_same_number(sum.first_flip_time, json_number(at, "first_flip_time"),
                           "first_flip_time", s);
        assert_same_number((double)sum.divisions, json_number(at, "divisions"), "divisions", s);
    }
    cellclutch_sample_summary none;
    ck_assert_int_eq(cellclutch_result_summary(r, 3, &none), CELLCLUTCH_BAD_INPUT);
    /* without keep_frames there are no frames */
    size_t n = 7;
    ck_assert_ptr_null(cellclutch_frame_steps(r, 0, &n));
    ck_assert_uint_eq(n, 0);
    cellclutch_result_free(r);
    cellclutch_messages_free(msg);
    cellclutch_model_free(m);
    free(text);
    unlink(json);
}
END_TEST

/* Read a 1-D dataset of sample s into a new array of `type`; *n its length. */
static void *read_column(hid_t file, long s, const char *name, hid_t type, size_t size, size_t *n)
{
    char path[128];
    snprintf(path, sizeof path, "/samples/%06ld/%s", s, name);
    hid_t d = H5Dopen2(file, path, H5P_DEFAULT);
    ck_assert_msg(d >= 0, "no %s", path);
    hid_t space = H5Dget_space(d);
    *n = (size_t)H5Sget_simple_extent_npoints(space);
    void *buf = malloc(*n * size + 1);
    ck_assert(H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) >= 0);
    H5Sclose(space);
    H5Dclose(d);
    return buf;
}

static void assert_same_longs(hid_t f, long s, const char *name, const long *mem, size_t n_mem)
{
    size_t n;
    long *file = read_column(f, s, name, H5T_NATIVE_LONG, sizeof(long), &n);
    ck_assert_msg(n == n_mem, "%s: %zu in the file, %zu in memory", name, n, n_mem);
    for (size_t i = 0; i < n; i++)
        ck_assert_msg(file[i] == mem[i], "%s[%zu] differs", name, i);
    free(file);
}

static void assert_same_doubles(hid_t f, long s, const char *name, const double *mem, size_t n_mem)
{
    size_t n;
    double *file = read_column(f, s, name, H5T_NATIVE_DOUBLE, sizeof(double), &n);
    ck_assert_msg(n == n_mem, "%s: %zu in the file, %zu in memory", name, n, n_mem);
    for (size_t i = 0; i < n; i++)
        ck_assert_msg(file[i] == mem[i], "%s[%zu]: %g in the file, %g in memory", name, i, file[i],
                      mem[i]);
    free(file);
}

static void assert_same_ints(hid_t f, long s, const char *name, const int *mem, size_t n_mem)
{
    size_t n;
    int *file = read_column(f, s, name, H5T_NATIVE_INT, sizeof(int), &n);
    ck_assert_msg(n == n_mem, "%s: %zu in the file, %zu in memory", name, n, n_mem);
    for (size_t i = 0; i < n; i++)
        ck_assert_msg(file[i] == mem[i], "%s[%zu] differs", name, i);
    free(file);
}

static void assert_same_offsets(hid_t f, long s, const char *name, const size_t *mem, size_t n_mem)
{
    size_t n;
    long *file = read_column(f, s, name, H5T_NATIVE_LONG, sizeof(long), &n);
    ck_assert_msg(n == n_mem, "%s: %zu in the file, %zu in memory", name, n, n_mem);
    for (size_t i = 0; i < n; i++)
        ck_assert_msg((size_t)file[i] == mem[i], "%s[%zu] differs", name, i);
    free(file);
}

START_TEST(frames_in_memory_are_the_files)
{
    char h5[] = "/tmp/cc_embed_XXXXXX";
    int fd = mkstemp(h5);
    ck_assert_int_ge(fd, 0);
    close(fd);
    const char *sets[] = {"run.steps=1500"};
    cellclutch_model *m = load(sets, 1);
    cellclutch_run_request rq;
    cellclutch_run_request_init(&rq);
    rq.samples = 3;
    rq.seed = 5;
    rq.seed_given = 1;
    rq.threads = 2;
    rq.keep_frames = 1;
    rq.record_every = 7; /* not the model's: the override reaches the file and the memory */
    rq.output_path = h5;
    cellclutch_result *r = NULL;
    cellclutch_messages *msg = NULL;
    ck_assert_int_eq(cellclutch_run(m, &rq, &r, &msg), CELLCLUTCH_OK);
    hid_t f = H5Fopen(h5, H5F_ACC_RDONLY, H5P_DEFAULT);
    ck_assert(f >= 0);
    for (long s = 0; s < 3; s++) {
        size_t nf, n;
        const long *steps = cellclutch_frame_steps(r, s, &nf);
        ck_assert_ptr_nonnull(steps);
        ck_assert_uint_eq(nf, 1500 / 7 + 1);
        ck_assert_int_eq(steps[1], 7);
        assert_same_longs(f, s, "frames/step", steps, nf);
        const double *t = cellclutch_frame_times(r, s, &n);
        assert_same_doubles(f, s, "frames/time", t, n);
        const size_t *co = cellclutch_frame_cell_offsets(r, s, &n);
        ck_assert_uint_eq(n, nf + 1);
        assert_same_offsets(f, s, "frames/cell_offset", co, n);
        const size_t *so = cellclutch_frame_spring_offsets(r, s, &n);
        assert_same_offsets(f, s, "frames/spring_offset", so, n);
        {
            const long *col = cellclutch_cell_longs(r, s, CELLCLUTCH_CELL_ID, &n);
            assert_same_longs(f, s, "cells/id", col, n);
        }
        ck_assert_uint_eq(n, co[nf]);
        {
            const long *col = cellclutch_cell_longs(r, s, CELLCLUTCH_CELL_PARENT, &n);
            assert_same_longs(f, s, "cells/parent", col, n);
        }
        static const struct {
            cellclutch_cell_column c;
            const char *name;
        } doubles[] = {{CELLCLUTCH_CELL_X, "cells/x"},
                       {CELLCLUTCH_CELL_HALF_LENGTH, "cells/half_length"},
                       {CELLCLUTCH_CELL_TENSION, "cells/tension"},
                       {CELLCLUTCH_CELL_TRACTION, "cells/traction"},
                       {CELLCLUTCH_CELL_HEAD_FORCE, "cells/head_force"}};
        for (size_t k = 0; k < sizeof doubles / sizeof doubles[0]; k++) {
            const double *col = cellclutch_cell_doubles(r, s, doubles[k].c, &n);
            assert_same_doubles(f, s, doubles[k].name, col, n);
        }
        {
            const int *col = cellclutch_cell_ints(r, s, CELLCLUTCH_CELL_POLARITY, &n);
            assert_same_ints(f, s, "cells/polarity", col, n);
        }
        {
            const int *col = cellclutch_cell_ints(r, s, CELLCLUTCH_CELL_ATTACHED, &n);
            assert_same_ints(f, s, "cells/attached", col, n);
        }
        {
            const double *col = cellclutch_spring_tensions(r, s, &n);
            assert_same_doubles(f, s, "springs/tension", col, n);
        }
        /* a column asked for as the wrong type is refused */
        ck_assert_ptr_null(cellclutch_cell_doubles(r, s, CELLCLUTCH_CELL_ID, &n));
        ck_assert_uint_eq(n, 0);
        const cellclutch_event *ev = cellclutch_events(r, s, &n);
        ck_assert_ptr_nonnull(ev);
        long *ev_step = malloc(n * sizeof *ev_step), *ev_cell = malloc(n * sizeof *ev_cell);
        int *ev_kind = malloc(n * sizeof *ev_kind);
        double *ev_time = malloc(n * sizeof *ev_time);
        for (size_t e = 0; e < n; e++) {
            ev_step[e] = ev[e].step;
            ev_cell[e] = ev[e].cell;
            ev_kind[e] = ev[e].kind;
            ev_time[e] = ev[e].time;
        }
        assert_same_longs(f, s, "events/step", ev_step, n);
        assert_same_longs(f, s, "events/cell", ev_cell, n);
        assert_same_ints(f, s, "events/kind", ev_kind, n);
        assert_same_doubles(f, s, "events/time", ev_time, n);
        free(ev_step);
        free(ev_cell);
        free(ev_kind);
        free(ev_time);
    }
    ck_assert_ptr_null(cellclutch_frame_steps(r, 3, NULL));
    H5Fclose(f);
    cellclutch_result_free(r);
    cellclutch_messages_free(msg);
    cellclutch_model_free(m);
    unlink(h5);
}
END_TEST

/* An elastic substrate's anchors and grid in memory are the file's; a
 * rigid run's offsets are all 0, with no rows. */
START_TEST(substrate_records_in_memory_are_the_files)
{
    char h5[] = "/tmp/cc_embed_XXXXXX";
    int fd = mkstemp(h5);
    ck_assert_int_ge(fd, 0);
    close(fd);
    const char *sets[] = {"run.steps=600", "mechanisms.substrate.plugin=elastic_layer",
                          "mechanisms.substrate.E_h=200", "mechanisms.substrate.kappa=0.005"};
    for (int elastic = 0; elastic < 2; elastic++) {
        cellclutch_model *m = load(sets, elastic ? 4 : 1);
        cellclutch_run_request rq;
        cellclutch_run_request_init(&rq);
        rq.samples = 2;
        rq.keep_frames = 1;
        rq.output_path = h5;
        cellclutch_result *r = NULL;
        cellclutch_messages *msg = NULL;
        ck_assert_int_eq(cellclutch_run(m, &rq, &r, &msg), CELLCLUTCH_OK);
        hid_t f = H5Fopen(h5, H5F_ACC_RDONLY, H5P_DEFAULT);
        ck_assert(f >= 0);
        for (long s = 0; s < 2; s++) {
            size_t nf, n, na, ng;
            ck_assert_ptr_nonnull(cellclutch_frame_steps(r, s, &nf));
            const size_t *ao = cellclutch_frame_anchor_offsets(r, s, &n);
            ck_assert_uint_eq(n, nf + 1);
            const size_t *go = cellclutch_frame_grid_offsets(r, s, &n);
            ck_assert_uint_eq(n, nf + 1);
            const double *ax = cellclutch_substrate_doubles(r, s, CELLCLUTCH_ANCHOR_X, &na);
            const double *gu = cellclutch_substrate_doubles(r, s, CELLCLUTCH_GRID_U, &ng);
            if (!elastic) {
                ck_assert_msg(ao[nf] == 0 && go[nf] == 0 && !ax && !gu && na == 0 && ng == 0,
                              "a rigid substrate records no anchors or grid");
                continue;
            }
            ck_assert_msg(ao[nf] == na && go[nf] == ng && na > 0 && ng > 0, "sample %ld", s);
            assert_same_offsets(f, s, "frames/anchor_offset", ao, nf + 1);
            assert_same_offsets(f, s, "frames/grid_offset", go, nf + 1);
            static const struct {
                cellclutch_substrate_column c;
                const char *name;
            } doubles[] = {{CELLCLUTCH_ANCHOR_X, "anchors/x"},
                           {CELLCLUTCH_ANCHOR_U, "anchors/u"},
                           {CELLCLUTCH_ANCHOR_FORCE, "anchors/force"},
                           {CELLCLUTCH_GRID_X, "grid/x"},
                           {CELLCLUTCH_GRID_U, "grid/u"}};
            for (size_t k = 0; k < sizeof doubles / sizeof doubles[0]; k++) {
                const double *col = cellclutch_substrate_doubles(r, s, doubles[k].c, &n);
                assert_same_doubles(f, s, doubles[k].name, col, n);
            }
            const long *cells = cellclutch_anchor_cells(r, s, &n);
            ck_assert_uint_eq(n, na);
            assert_same_longs(f, s, "anchors/cell", cells, n);
        }
        H5Fclose(f);
        cellclutch_result_free(r);
        cellclutch_messages_free(msg);
        cellclutch_model_free(m);
    }
    unlink(h5);
}
END_TEST

typedef struct stopper {
    long calls, stop_after_steps, last_samples_done, last_steps;
} stopper;

static int stop_partway(void *user, long steps_done, long steps_total, long samples_done,
                        long samples_total)
{
    stopper *st = user;
    st->calls++;
    ck_assert_int_le(steps_done, steps_total);
    ck_assert_int_le(samples_done, samples_total);
    st->last_samples_done = samples_done;
    st->last_steps = steps_done;
    return steps_done >= st->stop_after_steps;
}

START_TEST(stopping_keeps_the_samples_so_far)
{
    const char *sets[] = {"run.steps=400000"};
    cellclutch_model *m = load(sets, 1);
    cellclutch_run_request rq;
    cellclutch_run_request_init(&rq);
    rq.samples = 50;
    rq.threads = 1;
    rq.keep_frames = 1;
    stopper st = {.stop_after_steps = 600000};
    rq.progress = stop_partway;
    rq.progress_user = &st;
    cellclutch_result *r = NULL;
    cellclutch_messages *msg = NULL;
    ck_assert_int_eq(cellclutch_run(m, &rq, &r, &msg), CELLCLUTCH_STOPPED);
    ck_assert_int_eq(cellclutch_result_stopped(r), 1);
    ck_assert_int_eq(cellclutch_result_signal(r), 0); /* asked, not signalled */
    ck_assert_int_gt(st.calls, 0);
    long n = cellclutch_result_samples(r);
    ck_assert_int_ge(n, 1);
    ck_assert_int_lt(n, 50);
    cellclutch_sample_summary sum;
    ck_assert_int_eq(cellclutch_result_summary(r, 0, &sum), CELLCLUTCH_OK);
    ck_assert_int_eq(sum.steps, 400000); /* the first sample ran whole */
    ck_assert_int_eq(cellclutch_result_summary(r, n - 1, &sum), CELLCLUTCH_OK);
    ck_assert_int_lt(sum.steps, 400000); /* the last one stopped at a step boundary */
    size_t nf;
    const long *steps = cellclutch_frame_steps(r, n - 1, &nf);
    ck_assert_ptr_nonnull(steps);
    ck_assert_int_eq(steps[nf - 1], sum.steps); /* its last frame is where it stopped */
    ck_assert_ptr_null(cellclutch_frame_steps(r, n, NULL));
    cellclutch_result_free(r);
    cellclutch_messages_free(msg);

    ck_assert_int_ge(st.last_samples_done, 1);

    /* the flag does not outlive the run: the next one runs whole, and the
     * last call of the callback counts every step and sample */
    rq.samples = 2;
    rq.keep_frames = 0;
    st = (stopper){.stop_after_steps = 1000000};
    sets[0] = "run.steps=100";
    cellclutch_model_free(m);
    m = load(sets, 1);
    ck_assert_int_eq(cellclutch_run(m, &rq, &r, &msg), CELLCLUTCH_OK);
    ck_assert_int_eq(cellclutch_result_samples(r), 2);
    ck_assert_int_eq(st.last_steps, 200);
    ck_assert_int_eq(st.last_samples_done, 2);
    cellclutch_result_free(r);
    cellclutch_messages_free(msg);
    cellclutch_model_free(m);
}
END_TEST

START_TEST(versions_and_model_facts)
{
    ck_assert_int_eq(cellclutch_api_major(), CELLCLUTCH_API_MAJOR);
    ck_assert_ptr_nonnull(strchr(cellclutch_version(), '.'));
    const char *sets[] = {"run.steps=123"};
    cellclutch_model *m = load(sets, 1);
    ck_assert_str_eq(cellclutch_model_name(m), "two_cells_head_on");
    ck_assert_str_eq(cellclutch_model_source(m), MODEL);
    ck_assert_int_eq(cellclutch_model_steps(m), 123);
    ck_assert(cellclutch_model_dt(m) > 0);
    ck_assert_int_ge(cellclutch_model_record_every(m), 1);
    cellclutch_model_free(m);
    cellclutch_model *d = NULL;
    ck_assert_int_eq(cellclutch_model_from_text("<embedded>", cellclutch_default_model_text(), NULL,
                                                0, NULL, &d, NULL),
                     CELLCLUTCH_OK);
    ck_assert_int_gt(cellclutch_model_steps(d), 0);
    cellclutch_model_free(d);
}
END_TEST

static Suite *embed_suite(void)
{
    Suite *s = suite_create("embed");
    TCase *tc = tcase_create("api");
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, errors_are_messages_with_places);
    tcase_add_test(tc, summary_is_the_command_lines);
    tcase_add_test(tc, frames_in_memory_are_the_files);
    tcase_add_test(tc, substrate_records_in_memory_are_the_files);
    tcase_add_test(tc, stopping_keeps_the_samples_so_far);
    tcase_add_test(tc, versions_and_model_facts);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(embed_suite)
