/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer harness for the HDF5 readers (`analyze`, `plot`, `merge`): a
 * hostile file gives a refusal with a message, never a crash, a leak,
 * undefined behaviour or an out-of-bounds access.
 *
 * Input, two forms:
 * - bytes starting with the HDF5 signature: the file image itself;
 * - anything else: structure-aware edits of a valid seed (the .h5 files of
 *   CC_H5_SEED_DIR, tests/fuzz/corpus_h5): byte 0 picks the seed, then
 *   each 6 bytes are one edit (replace an attribute by an array, a string,
 *   NaN, a huge or negative number; overwrite a dataset value with a wild
 *   one; give a dataset another length or type; delete a group, dataset
 *   or attribute), applied with the HDF5 C API to an in-memory copy.
 *
 * With CC_FUZZ_H5_EDITS_ONLY set, every input is taken as edits (the
 * short ctest pass: HDF5 1.10 itself overflows or hangs on some corrupt
 * bytes, so the reproducible pass keeps to files HDF5 wrote).
 *
 * The result is opened with cc_h5r_open_image_point (incomplete files
 * allowed) as the file of one run and at its first three points; of each
 * that opens, every sample is read and checked against the reader's guarantees
 * (h5_read.h), every analysis runs, three kymographs are drawn, and the
 * image is merged as a one-shard sweep (cellclutch merge) when it is one. */
#include <dirent.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <hdf5.h>

#include "analyze.h"
#include "cli.h"
#include "h5_read.h"
#include "plot.h"
#include "substrate.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* ---- seeds ------------------------------------------------------------------- */

enum { MAX_SEEDS = 32 };
static struct {
    unsigned char *bytes;
    size_t size;
} seeds[MAX_SEEDS];
static size_t n_seeds;

static int by_name(const struct dirent **a, const struct dirent **b)
{
    return strcmp((*a)->d_name, (*b)->d_name);
}

/* The seeds in the order of their names, so that byte 0 of an input picks
 * the same seed on every machine (corpus_h5/edit_*.bin). */
static void load_seeds(void)
{
    struct dirent **names;
    int n_names = scandir(CC_H5_SEED_DIR, &names, NULL, by_name);
    if (n_names < 0) return;
    for (int k = 0; k < n_names; k++) {
        const struct dirent *e = names[k];
        size_t len = strlen(e->d_name);
        if (n_seeds >= MAX_SEEDS || len < 4 || strcmp(e->d_name + len - 3, ".h5") != 0) continue;
        char path[4096];
        snprintf(path, sizeof path, "%s/%s", CC_H5_SEED_DIR, e->d_name);
        FILE *f = fopen(path, "rb");
        if (!f) continue;
        fseek(f, 0, SEEK_END);
        long n = ftell(f);
        fseek(f, 0, SEEK_SET);
        unsigned char *b = n > 0 ? malloc((size_t)n) : NULL;
        if (b && fread(b, 1, (size_t)n, f) == (size_t)n) {
            seeds[n_seeds].bytes = b;
            seeds[n_seeds].size = (size_t)n;
            n_seeds++;
        } else {
            free(b);
        }
        fclose(f);
    }
    for (int k = 0; k < n_names; k++)
        free(names[k]);
    free(names);
}

/* ---- edits --------------------------------------------------------------------- */

static const char *const root_attrs[] = {"samples",     "steps",      "dt",          "record_every",
                                         "n_cells",     "complete",   "interrupted", "signal",
                                         "model_name",  "points",     "version",     "shard_index",
                                         "shard_count", "model_text", "model_sets",  "seed"};
static const char *const columns[] = {"frames/step",
                                      "frames/time",
                                      "frames/cell_offset",
                                      "frames/spring_offset",
                                      "cells/id",
                                      "cells/parent",
                                      "cells/x",
                                      "cells/half_length",
                                      "cells/tension",
                                      "cells/traction",
                                      "cells/head_force",
                                      "cells/polarity",
                                      "cells/attached",
                                      "springs/tension",
                                      "cells/substrate_u",
                                      "cells/strain_energy",
                                      "frames/anchor_offset",
                                      "frames/grid_offset",
                                      "anchors/x",
                                      "anchors/u",
                                      "anchors/force",
                                      "anchors/cell",
                                      "grid/x",
                                      "grid/u",
                                      "events/step",
                                      "events/time",
                                      "events/kind",
                                      "events/cell",
                                      "events/other"};
static const char *const params[] = {"L0", "T_s", "k", "l0", "F_hs", "r_contr"};
static const char *const point_attrs[] = {"samples", "seed", "sweep", "point", "steps", "dt"};
#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

static int exists(hid_t f, const char *path)
{
    /* every prefix must exist for H5Lexists */
    char buf[256];
    snprintf(buf, sizeof buf, "%s", path);
    for (char *p = buf + 1; *p; p++)
        if (*p == '/') {
            *p = '\0';
            if (H5Lexists(f, buf, H5P_DEFAULT) <= 0) return 0;
            *p = '/';
        }
    return H5Lexists(f, buf, H5P_DEFAULT) > 0;
}

/* The sample group chosen by b: /samples/NNNNNN or /points/P/samples/S. */
static void sample_path(hid_t f, unsigned b, char *buf, size_t size)
{
    if (exists(f, "/points"))
        snprintf(buf, size, "/points/%06u/samples/%06u", (b >> 1) & 1, b & 1);
    else
        snprintf(buf, size, "/samples/%06u", b % 3);
}

/* Replace attribute `name` of the object at path by a hostile value. */
static void put_attr(hid_t f, const char *path, const char *name, unsigned kind, unsigned arg)
{
    if (!exists(f, path) && strcmp(path, "/") != 0) return;
    hid_t o = H5Oopen(f, path, H5P_DEFAULT);
    if (o < 0) return;
    if (H5Aexists(o, name) > 0) H5Adelete(o, name);
    hid_t sp = -1, t = -1, a = -1;
    double d[64];
    switch (kind % 10) {
    case 0: { /* an array where one value is expected */
        hsize_t n = 2 + arg % 60;
        for (hsize_t i = 0; i < n; i++)
            d[i] = (double)i;
        sp = H5Screate_simple(1, &n, NULL);
        a = H5Acreate2(o, name, H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT);
        if (a >= 0) H5Awrite(a, H5T_NATIVE_DOUBLE, d);
        break;
    }
    case 1: { /* a variable-length string, NULL for odd arg */
        const char *s = arg & 1 ? NULL : "a\xff\xfe string \x01 not a number";
        sp = H5Screate(H5S_SCALAR);
        t = H5Tcopy(H5T_C_S1);
        H5Tset_size(t, H5T_VARIABLE);
        a = H5Acreate2(o, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
        if (a >= 0) H5Awrite(a, t, &s);
        break;
    }
    case 2: { /* a fixed-length string of any size, not NUL-terminated */
        size_t n = 1 + (size_t)arg * 37;
        char *s = malloc(n);
        if (s) memset(s, 'A' + (int)(arg % 26), n);
        sp = H5Screate(H5S_SCALAR);
        t = H5Tcopy(H5T_C_S1);
        H5Tset_size(t, n);
        H5Tset_strpad(t, H5T_STR_NULLPAD);
        a = H5Acreate2(o, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
        if (a >= 0 && s) H5Awrite(a, t, s);
        free(s);
        break;
    }
    case 3:
    case 4:
    case 5: {
        double v = kind % 10 == 3 ? NAN : kind % 10 == 4 ? INFINITY : -(double)arg;
        sp = H5Screate(H5S_SCALAR);
        a = H5Acreate2(o, name, H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT);
        if (a >= 0) H5Awrite(a, H5T_NATIVE_DOUBLE, &v);
        break;
    }
    case 6:
    case 7: {
        int64_t v = kind % 10 == 6 ? ((int64_t)1 << (40 + arg % 23)) : (int64_t)arg - 128;
        sp = H5Screate(H5S_SCALAR);
        a = H5Acreate2(o, name, H5T_NATIVE_INT64, sp, H5P_DEFAULT, H5P_DEFAULT);
        if (a >= 0) H5Awrite(a, H5T_NATIVE_INT64, &v);
        break;
    }
    case 8: { /* an empty (null) dataspace */
        sp = H5Screate(H5S_NULL);
        a = H5Acreate2(o, name, H5T_NATIVE_INT64, sp, H5P_DEFAULT, H5P_DEFAULT);
        break;
    }
    default: { /* an unsigned 64-bit integer above INT64_MAX, or a sweep text */
        if (arg & 1) {
            const char *s = arg & 2 ? "params.k=1\nparams.l0=2\nextra=3" : "noequals";
            sp = H5Screate(H5S_SCALAR);
            t = H5Tcopy(H5T_C_S1);
            H5Tset_size(t, H5T_VARIABLE);
            H5Tset_cset(t, H5T_CSET_UTF8);
            a = H5Acreate2(o, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
            if (a >= 0) H5Awrite(a, t, &s);
        } else {
            uint64_t v = UINT64_MAX - arg;
            sp = H5Screate(H5S_SCALAR);
            a = H5Acreate2(o, name, H5T_NATIVE_UINT64, sp, H5P_DEFAULT, H5P_DEFAULT);
            if (a >= 0) H5Awrite(a, H5T_NATIVE_UINT64, &v);
        }
        break;
    }
    }
    if (a >= 0) H5Aclose(a);
    if (t >= 0) H5Tclose(t);
    if (sp >= 0) H5Sclose(sp);
    H5Oclose(o);
}

static hsize_t dataset_rows(hid_t d)
{
    hid_t sp = H5Dget_space(d);
    hsize_t dims[H5S_MAX_RANK] = {0};
    if (sp >= 0 && H5Sget_simple_extent_ndims(sp) == 1) H5Sget_simple_extent_dims(sp, dims, NULL);
    if (sp >= 0) H5Sclose(sp);
    return dims[0];
}

/* Overwrite rows [row, row + count) of a dataset with a wild value. */
static void put_value(hid_t f, const char *path, unsigned row_sel, unsigned value, unsigned count)
{
    if (!exists(f, path)) return;
    hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
    if (d < 0) return;
    hsize_t n = dataset_rows(d);
    if (n == 0) {
        H5Dclose(d);
        return;
    }
    hsize_t row = row_sel == 255 ? n - 1 : (hsize_t)row_sel * n / 255;
    if (row >= n) row = n - 1;
    hsize_t cnt = 1 + count % 8;
    if (row + cnt > n) cnt = n - row;
    static const double dv[] = {NAN, INFINITY, -INFINITY, -1,    0,  1,
                                2,   0x1p61,   -0x1p61,   1e300, -3, 0.5};
    static const int64_t iv[] = {-1,           0,         1, 2, -2, INT64_MAX, INT64_MIN, 1LL << 61,
                                 -(1LL << 61), 1LL << 31, 5, 7};
    double db[8];
    int64_t ib[8];
    for (hsize_t i = 0; i < cnt; i++) {
        unsigned k = (value + (unsigned)i * (count >> 3)) % 12;
        db[i] = dv[k];
        ib[i] = iv[k] == 7 ? (int64_t)n + 1 : iv[k];
    }
    hid_t fs = H5Dget_space(d);
    hid_t ms = H5Screate_simple(1, &cnt, NULL);
    hid_t t = H5Dget_type(d);
    int is_float = t >= 0 && H5Tget_class(t) == H5T_FLOAT;
    if (fs >= 0 && ms >= 0 && H5Sselect_hyperslab(fs, H5S_SELECT_SET, &row, NULL, &cnt, NULL) >= 0)
        H5Dwrite(d, is_float ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64, ms, fs, H5P_DEFAULT,
                 is_float ? (void *)db : (void *)ib);
    if (t >= 0) H5Tclose(t);
    if (ms >= 0) H5Sclose(ms);
    if (fs >= 0) H5Sclose(fs);
    H5Dclose(d);
}

/* Replace a dataset by one of another length (chunked, so a huge extent
 * costs nothing), another rank, another type or a scalar. */
static void reshape(hid_t f, const char *path, unsigned how, unsigned arg)
{
    if (!exists(f, path)) return;
    hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
    if (d < 0) return;
    hsize_t n = dataset_rows(d);
    hid_t ft = H5Dget_type(d);
    size_t keep = n < 4096 ? (size_t)n : 4096;
    double *old = calloc(keep + 1, sizeof *old);
    if (old && keep) { /* the first `keep` rows only */
        hid_t fs = H5Dget_space(d);
        hsize_t zero = 0, k = keep;
        hid_t ms = H5Screate_simple(1, &k, NULL);
        if (fs >= 0 && ms >= 0 &&
            H5Sselect_hyperslab(fs, H5S_SELECT_SET, &zero, NULL, &k, NULL) >= 0)
            H5Dread(d, H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, old);
        if (ms >= 0) H5Sclose(ms);
        if (fs >= 0) H5Sclose(fs);
    }
    H5Dclose(d);
    H5Ldelete(f, path, H5P_DEFAULT);
    hsize_t lens[] = {
        0, n ? n - 1 : 0, n + 1, 2 * n, n + 1000, (hsize_t)1 << 40, (hsize_t)1 << 61, (hsize_t)arg};
    hsize_t len = lens[how % COUNT(lens)];
    hid_t type = H5Tcopy(ft);
    hid_t sp = -1, dcpl = H5Pcreate(H5P_DATASET_CREATE);
    hsize_t dims2[2] = {n, 2}, unlimited = H5S_UNLIMITED, chunk = 64;
    switch ((how / 8) % 5) {
    case 0:
        sp = H5Screate_simple(1, &len, &unlimited);
        H5Pset_chunk(dcpl, 1, &chunk);
        break;
    case 1:
        sp = H5Screate_simple(2, dims2, NULL);
        break;
    case 2:
        sp = H5Screate(H5S_SCALAR);
        break;
    case 3: /* strings */
        H5Tclose(type);
        type = H5Tcopy(H5T_C_S1);
        H5Tset_size(type, 8);
        sp = H5Screate_simple(1, &n, NULL);
        break;
    default: /* the other number class */
        H5Tclose(type);
        type = H5Tcopy(H5Tget_class(ft) == H5T_FLOAT ? H5T_NATIVE_INT32 : H5T_NATIVE_DOUBLE);
        sp = H5Screate_simple(1, &n, NULL);
        break;
    }
    hid_t nd = sp >= 0 ? H5Dcreate2(f, path, type, sp, H5P_DEFAULT, dcpl, H5P_DEFAULT) : -1;
    if (nd >= 0 && (how / 8) % 5 == 0 && old) {
        hsize_t w = len < keep ? len : keep;
        if (w) {
            hid_t ms = H5Screate_simple(1, &w, NULL), fs = H5Dget_space(nd);
            hsize_t zero = 0;
            H5Sselect_hyperslab(fs, H5S_SELECT_SET, &zero, NULL, &w, NULL);
            H5Dwrite(nd, H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, old);
            H5Sclose(ms);
            H5Sclose(fs);
        }
    }
    if (nd >= 0) H5Dclose(nd);
    H5Pclose(dcpl);
    if (sp >= 0) H5Sclose(sp);
    H5Tclose(type);
    if (ft >= 0) H5Tclose(ft);
    free(old);
}

static void apply_edit(hid_t f, const uint8_t *e)
{
    char sample[96], path[192];
    sample_path(f, e[1], sample, sizeof sample);
    const char *column = columns[e[2] % COUNT(columns)];
    snprintf(path, sizeof path, "%s/%s", sample, column);
    switch (e[0] % 8) {
    case 0:
        put_attr(f, "/", root_attrs[e[2] % COUNT(root_attrs)], e[3], e[4]);
        break;
    case 1:
        put_value(f, path, e[3], e[4], e[5]);
        break;
    case 2:
        reshape(f, path, e[3], e[4]);
        break;
    case 3: { /* delete a group, a dataset or an attribute */
        const char *victims[] = {path,          sample,    "/samples",
                                 "/parameters", "/points", "/parameters/mechanisms"};
        const char *v = victims[e[3] % COUNT(victims)];
        char group[192];
        if (e[3] % COUNT(victims) == 0 && (e[4] & 1)) { /* the whole group of the column */
            snprintf(group, sizeof group, "%s/%.*s", sample, (int)(strchr(column, '/') - column),
                     column);
            v = group;
        }
        if (exists(f, v)) H5Ldelete(f, v, H5P_DEFAULT);
        break;
    }
    case 4: {
        const char *p = params[e[2] % COUNT(params)];
        put_attr(f, "/parameters", p, e[3], e[4]);
        break;
    }
    case 5: {
        static const char *const kinds[] = {"boundary", "cil", "speed_load", "division"};
        snprintf(path, sizeof path, "/parameters/mechanisms/%s", kinds[e[2] % 4]);
        put_attr(f, path, "plugin", e[3], e[4]);
        break;
    }
    case 6: {
        snprintf(path, sizeof path, "/points/%06u", e[1] & 1);
        put_attr(f, path, point_attrs[e[2] % COUNT(point_attrs)], e[3], e[4]);
        break;
    }
    default: { /* offsets: decreasing, negative or past the end */
        static const char *const offsets[] = {"cell_offset", "spring_offset", "anchor_offset",
                                              "grid_offset"};
        snprintf(path, sizeof path, "%s/frames/%s", sample, offsets[e[2] % COUNT(offsets)]);
        put_value(f, path, e[3], e[4], e[5]);
        break;
    }
    }
}

/* The seed chosen by data[0] with the edits of data[1...], as a new image. */
static unsigned char *edited_image(const uint8_t *data, size_t size, size_t *out_size)
{
    if (n_seeds == 0 || size < 1) return NULL;
    const unsigned char *seed = seeds[data[0] % n_seeds].bytes;
    size_t seed_size = seeds[data[0] % n_seeds].size;
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_fapl_core(fapl, 1 << 16, 0);
    H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);
    H5Pset_file_image(fapl, (void *)(uintptr_t)seed, seed_size);
    hid_t f = H5Fopen("edit.h5", H5F_ACC_RDWR, fapl);
    H5Pclose(fapl);
    if (f < 0) return NULL;
    for (size_t at = 1; at + 6 <= size && at < 1 + 6 * 16; at += 6)
        apply_edit(f, data + at);
    unsigned char *img = NULL;
    if (H5Fflush(f, H5F_SCOPE_GLOBAL) >= 0) {
        ssize_t n = H5Fget_file_image(f, NULL, 0);
        img = n > 0 ? malloc((size_t)n) : NULL;
        if (img && H5Fget_file_image(f, img, (size_t)n) != n) {
            free(img);
            img = NULL;
        }
        *out_size = n > 0 ? (size_t)n : 0;
    }
    H5Fclose(f);
    return img;
}

/* ---- reading ------------------------------------------------------------------- */

#define REQUIRE(c)                                                                                 \
    do {                                                                                           \
        if (!(c)) {                                                                                \
            fprintf(stderr, "reader guarantee broken: %s\n", #c);                                  \
            abort();                                                                               \
        }                                                                                          \
    } while (0)

/* What h5_read.h promises about a sample read without error. */
static void check_guarantees(const cc_h5r_sample *s)
{
    REQUIRE(s->n_frames >= 1 && s->step && s->time && s->cell_offset && s->spring_offset);
    REQUIRE(s->cell_offset[0] == 0 && s->spring_offset[0] == 0);
    for (size_t f = 0; f < s->n_frames; f++) {
        REQUIRE(isfinite(s->time[f]) && s->step[f] >= 0);
        REQUIRE(f == 0 || (s->time[f] >= s->time[f - 1] && s->step[f] >= s->step[f - 1]));
        REQUIRE(s->cell_offset[f + 1] >= s->cell_offset[f]);
        REQUIRE(s->spring_offset[f + 1] - s->spring_offset[f] <=
                s->cell_offset[f + 1] - s->cell_offset[f]);
    }
    if (s->id) REQUIRE((size_t)s->cell_offset[s->n_frames] == s->n_rows);
    if (s->spring_tension) REQUIRE((size_t)s->spring_offset[s->n_frames] == s->n_spring_rows);
    for (size_t i = 0; s->id && i < s->n_rows; i++) {
        REQUIRE(s->id[i] >= 0 && (size_t)s->id[i] < s->id_bound);
        REQUIRE(s->parent[i] >= -1 && s->parent[i] < (int64_t)s->id_bound);
        REQUIRE(s->polarity[i] == 1 || s->polarity[i] == -1);
        REQUIRE(isfinite(s->x[i]) && isfinite(s->half_length[i]) && s->half_length[i] >= 0);
    }
    /* an elastic substrate's anchors and grid: whole or absent, ordered, finite */
    REQUIRE(!s->anchor_offset == !s->anchor_x && !s->grid_offset == !s->grid_u);
    if (s->anchor_offset) REQUIRE((size_t)s->anchor_offset[s->n_frames] == s->n_anchor_rows);
    if (s->grid_offset) REQUIRE((size_t)s->grid_offset[s->n_frames] == s->n_grid_rows);
    for (size_t f = 0; s->anchor_offset && f < s->n_frames; f++)
        for (int64_t i = s->anchor_offset[f]; i < s->anchor_offset[f + 1]; i++) {
            REQUIRE(isfinite(s->anchor_x[i]) && isfinite(s->anchor_u[i]) &&
                    isfinite(s->anchor_force[i]));
            REQUIRE(s->anchor_cell[i] >= 0 && (size_t)s->anchor_cell[i] < s->id_bound);
            REQUIRE(i == s->anchor_offset[f] || s->anchor_x[i] >= s->anchor_x[i - 1]);
        }
    for (size_t f = 0; s->anchor_offset && s->id && f < s->n_frames; f++)
        for (int64_t i = s->anchor_offset[f]; i < s->anchor_offset[f + 1]; i++) {
            int64_t c = s->cell_offset[f];
            while (c < s->cell_offset[f + 1] && s->id[c] != s->anchor_cell[i])
                c++;
            REQUIRE(c < s->cell_offset[f + 1]); /* the anchor's cell is in its frame */
        }
    double h = 0;
    for (size_t f = 0; s->grid_offset && f < s->n_frames; f++)
        for (int64_t i = s->grid_offset[f]; i < s->grid_offset[f + 1]; i++) {
            REQUIRE(isfinite(s->grid_x[i]) && isfinite(s->grid_u[i]));
            if (i == s->grid_offset[f]) continue;
            REQUIRE(s->grid_x[i] > s->grid_x[i - 1]);
            double d = s->grid_x[i] - s->grid_x[i - 1];
            if (h == 0) h = d;
            REQUIRE(fabs(d - h) <= 1e-6 * h + 1e-12 * fabs(s->grid_x[i])); /* evenly spaced */
        }
    for (size_t e = 0; e < s->n_events; e++) {
        REQUIRE(s->ev_kind[e] >= 0 && s->ev_kind[e] <= 4 && isfinite(s->ev_time[e]));
        REQUIRE(s->ev_cell[e] >= -1 && s->ev_cell[e] < (int64_t)s->id_bound);
    }
}

static char scratch[3][256];

/* The run of the image (point -1) or of one of its sweep's points. */
static void read_run(const unsigned char *img, size_t size, long point, int draw)
{
    cc_error err = {{0}};
    cc_h5r *r = cc_h5r_open_image_point(img, size, "fuzz.h5", point, 1, &err);
    if (!r) {
        REQUIRE(err.message[0]);
        return;
    }
    const cc_h5r_info *in = cc_h5r_get_info(r);
    REQUIRE((in->samples >= 1 || (point >= 0 && in->interrupted)) && in->dt > 0 &&
            in->record_every >= 1);
    REQUIRE(point < 0 ? in->point == -1 && in->points == 0 && !in->sweep[0]
                      : in->point == point && in->points > point);
    int all_read = 1;
    for (long k = 0; k < in->samples && k < 8; k++) {
        cc_h5r_sample s;
        if (cc_h5r_read_sample(r, k, &s, &err) == 0)
            check_guarantees(&s);
        else {
            REQUIRE(err.message[0]);
            all_read = 0;
        }
        cc_h5r_sample_free(&s);
    }
    if (all_read && in->samples >= 1 && in->samples <= 8) {
        cc_speed_result sp;
        if (cc_analyze_speed(r, 0.1, &sp, &err) == 0) cc_speed_result_free(&sp);
        cc_com_result com;
        if (cc_analyze_com(r, &com, &err) == 0) cc_com_result_free(&com);
        cc_traction_result tr;
        if (cc_analyze_traction(r, 12, &tr, &err) == 0) cc_traction_result_free(&tr);
        cc_release_result rel;
        if (cc_analyze_release(r, 1.0, 0.2, &rel, &err) == 0) cc_release_result_free(&rel);
        cc_domains_result dom;
        if (cc_analyze_domains(r, &dom, &err) == 0) cc_domains_result_free(&dom);
        cc_tension_result ten;
        if (cc_analyze_tension_profile(r, 12, &ten, &err) == 0) cc_tension_result_free(&ten);
        cc_division_wave_result dw;
        if (cc_analyze_division_wave(r, 0.05, 0.2, &dw, &err) == 0)
            cc_division_wave_result_free(&dw);
        cc_ring_result ring;
        if (cc_analyze_ring(r, &ring, &err) == 0) cc_ring_result_free(&ring);
        cc_substrate_result sub;
        if (cc_analyze_substrate(r, &sub, &err) == 0) cc_substrate_result_free(&sub);
        if (draw) { /* drawing is slow: for a quarter of the inputs */
            cc_plot_figure(r, "fuzz.h5", "polarity", 0, scratch[0], &err);
            cc_plot_figure(r, "fuzz.h5", "spring-tension", 0, scratch[0], &err);
            cc_plot_figure(r, "fuzz.h5", "substrate-displacement", 0, scratch[0], &err);
        }
    }
    cc_h5r_close(r);
    /* every identifier the reader opened was closed (else the file stays open) */
    REQUIRE(H5Fget_obj_count((hid_t)H5F_OBJ_ALL, H5F_OBJ_ALL) == 0);
}

/* The run of a run's file, or the first points of a sweep's. */
static void read_everything(const unsigned char *img, size_t size, int draw)
{
    for (long point = -1; point < 3; point++)
        read_run(img, size, point, draw);
}

/* Whether the image is a shard of a sweep (merge writes and syncs files:
 * only for those). */
static int is_shard(const unsigned char *img, size_t size)
{
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_fapl_core(fapl, 1 << 16, 0);
    H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);
    H5Pset_file_image(fapl, (void *)(uintptr_t)img, size);
    hid_t f = H5Fopen("probe.h5", H5F_ACC_RDONLY, fapl);
    H5Pclose(fapl);
    if (f < 0) return 0;
    int yes = H5Aexists(f, "shard_count") > 0;
    H5Fclose(f);
    return yes;
}

/* A one-shard sweep merges (the merge reader); anything else is refused. */
static void merge_it(const unsigned char *img, size_t size)
{
    if (!is_shard(img, size)) return;
    FILE *f = fopen(scratch[1], "wb");
    if (!f) return;
    size_t w = fwrite(img, 1, size, f);
    fclose(f);
    if (w != size) return;
    char summary[300];
    snprintf(summary, sizeof summary, "%s.json", scratch[2]);
    char *argv[] = {scratch[2], scratch[1], "--summary", summary, "-q", NULL};
    cc_cli_merge(5, argv);
    REQUIRE(H5Fget_obj_count((hid_t)H5F_OBJ_ALL, H5F_OBJ_ALL) == 0);
    unlink(scratch[2]);
    unlink(summary);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static int ready, edits_only;
    if (!ready) {
        edits_only = getenv("CC_FUZZ_H5_EDITS_ONLY") != NULL;
        H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
        load_seeds();
        snprintf(scratch[0], sizeof scratch[0], "/tmp/fuzz_h5.%ld.svg", (long)getpid());
        snprintf(scratch[1], sizeof scratch[1], "/tmp/fuzz_h5.%ld.in.h5", (long)getpid());
        snprintf(scratch[2], sizeof scratch[2], "/tmp/fuzz_h5.%ld.out.h5", (long)getpid());
        ready = 1;
    }
    static const unsigned char signature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
    if (size >= 8 && memcmp(data, signature, 8) == 0 && !edits_only) {
        read_everything(data, size, data[size - 1] % 4 == 0);
        merge_it(data, size);
        return 0;
    }
    size_t n = 0;
    unsigned char *img = edited_image(data, size, &n);
    if (img) {
        read_everything(img, n, data[size - 1] % 4 == 0);
        merge_it(img, n);
        free(img);
    }
    return 0;
}
