/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Reading an output file back (h5_read.h), checking everything before use:
 * root attributes and the parameters the analyses use when the file is
 * opened; per sample, the shape of every dataset (type class, rank, rows,
 * bytes against what the file can hold) before anything is allocated, then
 * the values (offsets, frames, cells, events) before the sample is handed
 * out. */
#include "h5_read.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <hdf5.h>

#include "h5_check.h"
#include "h5_util.h"
#include "plugin_kinds.h"
#include "sample_layout.h"

/* Most bytes a dataset may expand to per byte of the file (deflate's
 * ratio is below 1032), plus a little for tiny files. */
#define EXPANSION       1100
#define EXPANSION_SLACK ((hsize_t)1 << 20)

struct cc_h5r {
    hid_t file;
    hid_t loc; /* the run's group: the file itself, or /points/NNNNNN of a sweep */
    char path[1024];
    char at[1100]; /* "FILE:" or "FILE:/points/NNNNNN": what object paths in messages follow */
    hsize_t file_size;
    cc_h5r_info info;
};

/* ---- the root attributes ------------------------------------------------------- */

/* where = "FILE:/" for messages about root attributes. */
static int root_long(hid_t f, const char *where, const char *name, long long lo, long long hi,
                     long *value, cc_error *err)
{
    long long v = 0;
    int rc = cc_h5c_long(f, where, name, lo, hi, &v, err);
    if (rc == 1) {
        char what[96];
        snprintf(what, sizeof what, "one whole number from %lld to %lld", lo, hi);
        return cc_h5c_missing(err, where, name, what);
    }
    if (rc == 0) *value = (long)v;
    return rc;
}

/* complete, interrupted, signal: whether the run finished. */
static int read_status(cc_h5r *r, const char *where, int allow_incomplete, cc_error *err)
{
    cc_h5r_info *in = &r->info;
    long long complete = 0, interrupted = 0, sig = 0;
    int rc = cc_h5c_long(r->file, where, "complete", 0, 1, &complete, err);
    if (rc < 0) return -1;
    if (rc == 1)
        return cc_error_set(
            err, "%s: not a complete cellclutch output (no root attribute complete = 1)", r->path);
    if (cc_h5c_long(r->file, where, "interrupted", 0, 1, &interrupted, err) < 0 ||
        cc_h5c_long(r->file, where, "signal", 0, 128, &sig, err) < 0)
        return -1;
    in->complete = complete == 1;
    in->interrupted = interrupted == 1;
    in->signal = (int)sig;
    if (in->complete) return 0;
    if (!in->interrupted)
        return cc_error_set(
            err, "%s: not a complete cellclutch output (no root attribute complete = 1)", r->path);
    if (!allow_incomplete)
        return cc_error_set(
            err,
            "%s: incomplete output of a run stopped by signal %d (complete = 0; the "
            "root attribute stopped_at_step says where each sample stopped)",
            r->path, in->signal);
    return 0;
}

/* How many links the group /samples holds (an upper bound for samples). */
static int sample_groups(cc_h5r *r, hsize_t *n, cc_error *err)
{
    int e = cc_h5c_hard_path(r->loc, "samples", r->at, err);
    if (e < 0) return -1;
    if (e == 0) return cc_error_set(err, "%s/samples: no such group (expected the samples)", r->at);
    H5O_info_t oi;
    if (H5Oget_info_by_name(r->loc, "samples", &oi, H5P_DEFAULT) < 0 || oi.type != H5O_TYPE_GROUP)
        return cc_error_set(err, "%s/samples: not a group (expected the samples)", r->at);
    H5G_info_t gi;
    if (H5Gget_info_by_name(r->loc, "samples", &gi, H5P_DEFAULT) < 0)
        return cc_h5u_fail(err, "%s/samples: cannot list", r->at);
    *n = gi.nlinks;
    return 0;
}

static int read_sizes(cc_h5r *r, const char *where, cc_error *err)
{
    cc_h5r_info *in = &r->info;
    int rc = cc_h5c_real(r->loc, where, "dt", 1, &in->dt, err);
    if (rc == 1) return cc_h5c_missing(err, where, "dt", "one finite number > 0");
    if (rc != 0) return -1;
    if (!(in->dt > 0))
        return cc_error_set(err, "%s: attribute 'dt' is %g where a time step > 0 was expected",
                            where, in->dt);
    hsize_t groups = 0;
    if (root_long(r->loc, where, "steps", 0, INT64_MAX / 2, &in->steps, err) != 0 ||
        root_long(r->loc, where, "record_every", 1, INT64_MAX / 2, &in->record_every, err) != 0 ||
        root_long(r->loc, where, "n_cells", 1, CC_H5R_MAX_CELLS, &in->n_cells, err) != 0 ||
        sample_groups(r, &groups, err) != 0)
        return -1;
    long long samples = 0;
    rc = cc_h5c_long(r->loc, where, "samples", 0, INT32_MAX, &samples, err);
    if (rc == 1) return cc_h5c_missing(err, where, "samples", "the number of samples written");
    if (rc != 0) return -1;
    if (!isfinite(in->dt * (double)in->record_every))
        return cc_error_set(err,
                            "%s: attributes dt = %g and record_every = %ld give no finite time "
                            "between frames",
                            where, in->dt, in->record_every);
    if ((hsize_t)samples > r->file_size / 16)
        return cc_error_set(err,
                            "%s: attribute 'samples' is %lld, more than a file of %llu bytes "
                            "can hold",
                            where, samples, (unsigned long long)r->file_size);
    /* A stopped sweep's point claims the samples it was to have; it holds
     * those written. */
    if (in->point >= 0 && in->interrupted && (hsize_t)samples > groups) samples = (long long)groups;
    if ((hsize_t)samples > groups)
        return cc_error_set(err,
                            "%s: attribute 'samples' is %lld but /samples holds %llu groups (one "
                            "per sample expected)",
                            where, samples, (unsigned long long)groups);
    in->samples = (long)samples;
    /* a point a stopped sweep did not reach reads as no samples */
    if (in->samples <= 0 && !(in->point >= 0 && in->interrupted))
        return cc_error_set(err, "%s: holds no samples", where);
    return 0;
}

/* An optional string attribute that is one of two words: *value 0 for
 * `off` (also when absent), 1 for `on`. */
static int read_choice(const cc_h5r *r, const char *where, const char *name, const char *off,
                       const char *on, int *value, cc_error *err)
{
    char text[32] = "";
    int rc = cc_h5c_text(r->loc, where, name, text, sizeof text, err);
    if (rc < 0) return -1;
    *value = rc == 0 && !strcmp(text, on);
    if (rc == 0 && !*value && strcmp(text, off) != 0)
        return cc_error_set(err, "%s: attribute '%s' is not '%s' or '%s'", where, name, off, on);
    return 0;
}

/* Where each kind's plugin name goes in cc_h5r_info (the names of the kinds
 * come from the kinds table, plugin_kinds.h). */
static const size_t plugin_field[CC_KIND_COUNT] = {
    [CC_KIND_SPEED_LOAD] = offsetof(cc_h5r_info, speed_load),
    [CC_KIND_CIL] = offsetof(cc_h5r_info, cil),
    [CC_KIND_DIVISION] = offsetof(cc_h5r_info, division),
    [CC_KIND_BOUNDARY] = offsetof(cc_h5r_info, boundary),
    [CC_KIND_SUBSTRATE] = offsetof(cc_h5r_info, substrate),
};

/* The plugin names of the mechanisms, each optional. */
static int read_plugins(cc_h5r *r, cc_error *err)
{
    for (int k = 0; k < CC_KIND_COUNT; k++) {
        char group[64], where[1200];
        char *dest = (char *)&r->info + plugin_field[k];
        snprintf(group, sizeof group, "parameters/mechanisms/%s", cc_kind_name((cc_kind)k));
        snprintf(where, sizeof where, "%s/%s", r->at, group);
        int e = cc_h5c_hard_path(r->loc, group, r->at, err);
        if (e < 0) return -1;
        if (e == 0) continue;
        hid_t g = H5Gopen2(r->loc, group, H5P_DEFAULT);
        if (g < 0) return cc_h5u_fail(err, "%s: not a group", where);
        int rc = cc_h5c_text(g, where, "plugin", dest, 64, err);
        H5Gclose(g);
        if (rc < 0) return -1;
    }
    return 0;
}

/* The parameters the analyses and plots use, when present: finite and in
 * range (all >= 0, r_contr < 1). */
static int check_params(cc_h5r *r, cc_error *err)
{
    static const char *const used[] = {"L0", "r_contr", "T_s", "F_hs", "l0", "k"};
    char where[1200];
    int e = cc_h5c_hard_path(r->loc, "parameters", r->at, err);
    if (e <= 0) return e;
    snprintf(where, sizeof where, "%s/parameters", r->at);
    hid_t g = H5Gopen2(r->loc, "parameters", H5P_DEFAULT);
    if (g < 0) return cc_h5u_fail(err, "%s: not a group", where);
    int rc = 0;
    for (size_t i = 0; rc == 0 && i < sizeof used / sizeof used[0]; i++) {
        double v;
        int got = cc_h5c_real(g, where, used[i], 1, &v, err);
        if (got < 0) rc = -1;
        int r_contr = !strcmp(used[i], "r_contr");
        if (got == 0 && !(v >= 0 && (!r_contr || v < 1)))
            rc = cc_error_set(err, "%s: attribute '%s' is %g where a number %s was expected", where,
                              used[i], v, r_contr ? "in [0, 1)" : ">= 0");
    }
    H5Gclose(g);
    return rc;
}

/* Whether the file is a sweep's: its runs under /points, none at the root. */
static int is_sweep(const cc_h5r *r)
{
    return H5Lexists(r->file, "points", H5P_DEFAULT) > 0 && H5Aexists(r->file, "dt") <= 0;
}

/* The root attribute `points` of a sweep file, at most the groups under
 * /points; a shard of several is refused (its points hold only some of
 * their samples). */
static int count_points(const cc_h5r *r, long *points, cc_error *err)
{
    char root[1100], where[1100];
    snprintf(root, sizeof root, "%s:", r->path);
    snprintf(where, sizeof where, "%s:/", r->path);
    long long shards = 1;
    if (cc_h5c_long(r->file, where, "shard_count", 1, INT32_MAX, &shards, err) < 0) return -1;
    if (shards != 1)
        return cc_error_set(err,
                            "%s: one shard of a sweep run in %lld (`sweep --shard`); merge the "
                            "shards first (`cellclutch merge`)",
                            r->path, shards);
    int e = cc_h5c_hard_path(r->file, "points", root, err);
    if (e < 0) return -1;
    H5O_info_t oi;
    if (e == 0 || H5Oget_info_by_name(r->file, "points", &oi, H5P_DEFAULT) < 0 ||
        oi.type != H5O_TYPE_GROUP)
        return cc_error_set(err, "%s:/points: not a group (expected the sweep's points)", r->path);
    H5G_info_t gi;
    if (H5Gget_info_by_name(r->file, "points", &gi, H5P_DEFAULT) < 0)
        return cc_h5u_fail(err, "%s:/points: cannot list", r->path);
    long long most = gi.nlinks < (hsize_t)INT32_MAX ? (long long)gi.nlinks : INT32_MAX;
    long long n = 0;
    int rc = cc_h5c_long(r->file, where, "points", 1, most > 1 ? most : 1, &n, err);
    if (rc == 1) return cc_h5c_missing(err, where, "points", "the number of points of the sweep");
    if (rc != 0) return -1;
    if (n > most)
        return cc_error_set(err,
                            "%s: attribute 'points' is %lld but /points holds %lld groups (one "
                            "per point expected)",
                            where, n, most);
    *points = (long)n;
    return 0;
}

/* The label of a point: its KEY=VALUE lines joined by ", ", any other
 * control character shown as '?'. */
static void point_label(char *dest, size_t size, const char *text)
{
    size_t o = 0;
    for (const char *c = text; *c && o + 1 < size; c++) {
        if (*c == '\n') {
            if (o + 3 >= size) break;
            dest[o++] = ',';
            dest[o++] = ' ';
        } else {
            dest[o++] = (unsigned char)*c < 0x20 || *c == 0x7f ? '?' : *c;
        }
    }
    dest[o] = '\0';
}

/* Make point `point` the run every later read is relative to. */
static int enter_point(cc_h5r *r, long point, cc_error *err)
{
    cc_h5r_info *in = &r->info;
    long points = 0;
    if (count_points(r, &points, err) != 0) return -1;
    char gpath[32], root[1100];
    snprintf(gpath, sizeof gpath, "points/%06ld", point);
    snprintf(root, sizeof root, "%s:", r->path);
    if (point < 0 || point >= points)
        return cc_error_set(err, "%s:/%s: no such point (the file holds %ld, 0 to %ld)", r->path,
                            gpath, points, points - 1);
    int e = cc_h5c_hard_path(r->file, gpath, root, err);
    if (e < 0) return -1;
    H5O_info_t oi;
    if (e == 0 || H5Oget_info_by_name(r->file, gpath, &oi, H5P_DEFAULT) < 0 ||
        oi.type != H5O_TYPE_GROUP)
        return cc_error_set(err, "%s:/%s: no such group (expected point %ld of %ld)", r->path,
                            gpath, point, points);
    r->loc = H5Gopen2(r->file, gpath, H5P_DEFAULT);
    if (r->loc < 0) return cc_h5u_fail(err, "%s:/%s: cannot open", r->path, gpath);
    snprintf(r->at, sizeof r->at, "%s:/%s", r->path, gpath);
    long long index = 0;
    int rc = cc_h5c_long(r->loc, r->at, "point", point, point, &index, err);
    if (rc == 1) {
        char what[64];
        snprintf(what, sizeof what, "the point's index %ld", point);
        return cc_h5c_missing(err, r->at, "point", what);
    }
    if (rc != 0) return -1;
    char *text = NULL;
    rc = cc_h5c_text_dup(r->loc, r->at, "sweep", &text, err);
    if (rc == 1) return cc_h5c_missing(err, r->at, "sweep", "the swept values, KEY=VALUE lines");
    if (rc != 0) return -1;
    point_label(in->sweep, sizeof in->sweep, text);
    free(text);
    in->point = point;
    in->points = points;
    return 0;
}

/* point -1: the file of one run; else that point of a sweep file. */
static cc_h5r *open_checked(cc_h5r *r, long point, int allow_incomplete, cc_error *err)
{
    cc_h5r_info *in = &r->info;
    char where[1100], run_where[1100];
    snprintf(where, sizeof where, "%s:/", r->path);
    in->point = -1;
    int rc = read_status(r, where, allow_incomplete, err);
    int sweep = rc == 0 && is_sweep(r);
    if (rc == 0 && sweep && point < 0)
        rc = cc_error_set(err,
                          "%s: a sweep file (its points under /points) where the output of one "
                          "run (`cellclutch run`) was expected",
                          r->path);
    if (rc == 0 && !sweep && point >= 0)
        rc = cc_error_set(err,
                          "%s: the output of one run, which has no points (asked for point %ld)",
                          r->path, point);
    if (rc == 0 && sweep) rc = enter_point(r, point, err);
    snprintf(run_where, sizeof run_where, "%s", sweep ? r->at : where);
    if (rc == 0 &&
        cc_h5c_text(r->file, where, "model_name", in->model_name, sizeof in->model_name, err) < 0)
        rc = -1;
    if (rc == 0) rc = read_sizes(r, run_where, err);
    if (rc == 0)
        rc = read_choice(r, run_where, "detach_probability", "linear", "exact",
                         &in->exact_probability, err);
    if (rc == 0) rc = read_choice(r, run_where, "integrator", "held", "midstep", &in->midstep, err);
    if (rc == 0) rc = read_plugins(r, err);
    if (rc == 0) rc = check_params(r, err);
    if (rc != 0) {
        cc_h5r_close(r);
        return NULL;
    }
    return r;
}

static cc_h5r *new_reader(const char *name, cc_error *err)
{
    cc_h5u_quiet();
    cc_h5r *r = calloc(1, sizeof *r);
    if (!r) {
        cc_error_set(err, "%s: out of memory", name);
        return NULL;
    }
    r->file = H5I_INVALID_HID;
    r->loc = H5I_INVALID_HID;
    snprintf(r->path, sizeof r->path, "%s", name);
    snprintf(r->at, sizeof r->at, "%s:", name);
    return r;
}

static cc_h5r *open_file(const char *path, cc_error *err)
{
    cc_h5r *r = new_reader(path, err);
    if (!r) return NULL;
    r->file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (r->file < 0 || H5Fget_filesize(r->file, &r->file_size) < 0) {
        cc_h5u_fail(err, "%s: cannot open as HDF5", path);
        cc_h5r_close(r);
        return NULL;
    }
    r->loc = r->file;
    return r;
}

cc_h5r *cc_h5r_open(const char *path, cc_error *err)
{
    return cc_h5r_open_ex(path, 0, err);
}

cc_h5r *cc_h5r_open_ex(const char *path, int allow_incomplete, cc_error *err)
{
    cc_h5r *r = open_file(path, err);
    return r ? open_checked(r, -1, allow_incomplete, err) : NULL;
}

cc_h5r *cc_h5r_open_point(const char *path, long point, int allow_incomplete, cc_error *err)
{
    if (point < 0) {
        cc_error_set(err, "%s: point %ld asked for (points are numbered from 0)", path, point);
        return NULL;
    }
    cc_h5r *r = open_file(path, err);
    return r ? open_checked(r, point, allow_incomplete, err) : NULL;
}

long cc_h5r_points(const char *path, cc_error *err)
{
    cc_h5r *r = open_file(path, err);
    if (!r) return -1;
    long points = 0;
    int rc = is_sweep(r) ? count_points(r, &points, err) : 0;
    cc_h5r_close(r);
    return rc == 0 ? points : -1;
}

cc_h5r *cc_h5r_open_image(const void *image, size_t size, const char *name, int allow_incomplete,
                          cc_error *err)
{
    return cc_h5r_open_image_point(image, size, name, -1, allow_incomplete, err);
}

cc_h5r *cc_h5r_open_image_point(const void *image, size_t size, const char *name, long point,
                                int allow_incomplete, cc_error *err)
{
    cc_h5r *r = new_reader(name, err);
    if (!r) return NULL;
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    if (fapl >= 0 && H5Pset_fapl_core(fapl, 1 << 16, 0) >= 0 &&
        H5Pset_file_image(fapl, (void *)(uintptr_t)image, size) >= 0)
        r->file = H5Fopen(name, H5F_ACC_RDONLY, fapl);
    if (fapl >= 0) H5Pclose(fapl);
    r->file_size = size;
    if (r->file < 0) {
        cc_h5u_fail(err, "%s: cannot open as HDF5", name);
        cc_h5r_close(r);
        return NULL;
    }
    r->loc = r->file;
    return open_checked(r, point, allow_incomplete, err);
}

void cc_h5r_close(cc_h5r *r)
{
    if (!r) return;
    if (r->loc >= 0 && r->loc != r->file) H5Gclose(r->loc);
    if (r->file >= 0) H5Fclose(r->file);
    free(r);
}

const char *cc_h5r_where(const cc_h5r *r)
{
    return r->at;
}

const cc_h5r_info *cc_h5r_get_info(const cc_h5r *r)
{
    return &r->info;
}

static int group_attr(const cc_h5r *r, const char *group, const char *name, double *value)
{
    if (cc_h5c_hard_path(r->loc, group, "", NULL) != 1) return -1;
    hid_t g = H5Gopen2(r->loc, group, H5P_DEFAULT);
    if (g < 0) return -1;
    double v;
    int rc = cc_h5c_real(g, group, name, 1, &v, NULL);
    H5Gclose(g);
    if (rc != 0) return -1;
    *value = v;
    return 0;
}

int cc_h5r_param(const cc_h5r *r, const char *name, double *value)
{
    return group_attr(r, "parameters", name, value);
}

int cc_h5r_mechanism_param(const cc_h5r *r, const char *kind, const char *name, double *value)
{
    char group[96];
    snprintf(group, sizeof group, "parameters/mechanisms/%s", kind);
    return group_attr(r, group, name, value);
}

/* ---- the columns of a sample ----------------------------------------------------- */

typedef enum { T_I64, T_INT, T_F64 } col_type;

/* How a dataset of sample_layout.h is read: by its stored type. */
static col_type type_of(int c)
{
    cc_h5u_type t = cc_sample_columns[c].type;
    return t == CC_H5U_I64 ? T_I64 : t == CC_H5U_F64 ? T_F64 : T_INT;
}

enum {
    G_FRAMES = CC_SG_FRAMES,
    G_EVENTS = CC_SG_EVENTS,
    G_COUNT = CC_SG_COUNT,
    G_CELLS = CC_SG_ROWS + CC_GROUP_cells,
    G_SPRINGS = CC_SG_ROWS + CC_GROUP_springs
};

static size_t elem_size(col_type t)
{
    return t == T_INT ? sizeof(int) : 8;
}

static hid_t mem_type(col_type t)
{
    return t == T_I64 ? H5T_NATIVE_INT64 : t == T_INT ? H5T_NATIVE_INT : H5T_NATIVE_DOUBLE;
}

/* The datasets of one sample, opened and measured before anything is read. */
typedef struct sample_sets {
    const cc_h5r *r;
    const char *where;     /* "FILE:/samples/NNNNNN" */
    hid_t d[CC_COL_COUNT]; /* H5I_INVALID_HID: absent */
    size_t rows[CC_COL_COUNT];
    int present[G_COUNT];
    void *buf[CC_COL_COUNT];
} sample_sets;

static void sets_close(sample_sets *q)
{
    for (int c = 0; c < CC_COL_COUNT; c++) {
        if (q->d[c] >= 0) H5Dclose(q->d[c]);
        q->d[c] = H5I_INVALID_HID;
        free(q->buf[c]);
        q->buf[c] = NULL;
    }
}

/* Open column c of sample group g if its group has it; check its type class
 * and rank and that its bytes fit what the file can hold. */
static int open_column(sample_sets *q, hid_t g, int c, cc_error *err)
{
    const char *gn = cc_sample_group_names[cc_sample_column_group(c)];
    char path[64];
    snprintf(path, sizeof path, "%s/%s", gn, cc_sample_columns[c].name);
    int e = cc_h5c_hard_path(g, path, q->where, err);
    if (e <= 0) return e;
    hid_t d = H5Dopen2(g, path, H5P_DEFAULT);
    if (d < 0) return cc_h5u_fail(err, "%s/%s: not a dataset", q->where, path);
    q->d[c] = d;
    hid_t dcpl = H5Dget_create_plist(d);
    H5D_layout_t layout = dcpl >= 0 ? H5Pget_layout(dcpl) : H5D_LAYOUT_ERROR;
    int external = dcpl >= 0 ? H5Pget_external_count(dcpl) : -1;
    if (dcpl >= 0) H5Pclose(dcpl);
    if (external != 0 ||
        (layout != H5D_CONTIGUOUS && layout != H5D_CHUNKED && layout != H5D_COMPACT))
        return cc_error_set(err,
                            "%s/%s: stored outside the file (external or virtual) where data in "
                            "this file was expected",
                            q->where, path);
    hid_t t = H5Dget_type(d);
    H5T_class_t cls = t >= 0 ? H5Tget_class(t) : H5T_NO_CLASS;
    size_t file_elem = t >= 0 ? H5Tget_size(t) : 0;
    if (t >= 0) H5Tclose(t);
    H5T_class_t want = type_of(c) == T_F64 ? H5T_FLOAT : H5T_INTEGER;
    if (cls != want)
        return cc_error_set(err, "%s/%s: holds %s where %s were expected", q->where, path,
                            cc_h5c_class_name(cls),
                            want == H5T_FLOAT ? "floating-point numbers" : "integers");
    hid_t sp = H5Dget_space(d);
    int rank = sp >= 0 ? H5Sget_simple_extent_ndims(sp) : -1;
    hsize_t dims[1] = {0};
    if (rank == 1) H5Sget_simple_extent_dims(sp, dims, NULL);
    if (sp >= 0) H5Sclose(sp);
    if (rank != 1)
        return cc_error_set(err, "%s/%s: has rank %d where a one-dimensional dataset was expected",
                            q->where, path, rank);
    hsize_t most =
        (q->r->file_size > (hsize_t)-1 / EXPANSION ? (hsize_t)-1 : q->r->file_size * EXPANSION) +
        EXPANSION_SLACK;
    size_t elem = elem_size(type_of(c)), big = file_elem > elem ? file_elem : elem;
    if (dims[0] > (hsize_t)(SIZE_MAX / big) || dims[0] * big > most)
        return cc_error_set(err, "%s/%s: claims %llu rows, more than a file of %llu bytes can hold",
                            q->where, path, (unsigned long long)dims[0],
                            (unsigned long long)q->r->file_size);
    q->rows[c] = (size_t)dims[0];
    return 0;
}

/* The columns a file written before they were recorded lacks: the elastic
 * substrate's (cells/substrate_u, cells/strain_energy). */
static int column_optional(int c)
{
    return c == CC_COL_ROW_substrate_u || c == CC_COL_ROW_strain_energy;
}

/* A group is recorded whole or not at all (but for its optional columns);
 * every column of it has its rows (an offset: the frames' one more). */
static int check_shapes(sample_sets *q, cc_error *err)
{
    for (int gi = 0; gi < G_COUNT; gi++)
        q->present[gi] = q->d[cc_sample_group_first(gi)] >= 0;
    if (!q->present[G_FRAMES])
        return cc_error_set(err, "%s/frames/step: no such dataset (expected the recorded frames)",
                            q->where);
    for (int c = 0; c < CC_COL_COUNT; c++) {
        int gi = cc_sample_column_group(c), with = cc_sample_column_needs(c);
        const char *gn = cc_sample_group_names[gi];
        int there = q->present[gi] && q->present[with];
        if (q->d[c] < 0 && there && column_optional(c)) continue; /* an older file */
        if ((q->d[c] >= 0) != there)
            return cc_error_set(err, "%s/%s/%s: %s", q->where, gn, cc_sample_columns[c].name,
                                there        ? "missing, but the group holds the other columns"
                                : with != gi ? "present without its group"
                                             : "present without the group's first column");
        if (!there) continue;
        size_t want = q->rows[cc_sample_group_first(gi)];
        if (cc_sample_column_is_offset(c)) want++;
        if (q->rows[c] != want)
            return cc_error_set(err, "%s/%s/%s: %zu rows where %zu were expected", q->where, gn,
                                cc_sample_columns[c].name, q->rows[c], want);
    }
    if (q->rows[CC_COL_STEP] == 0)
        return cc_error_set(err, "%s: holds no recorded frames", q->where);
    return 0;
}

static int read_columns(sample_sets *q, cc_error *err)
{
    for (int c = 0; c < CC_COL_COUNT; c++) {
        if (q->d[c] < 0) continue;
        size_t n = q->rows[c];
        q->buf[c] = malloc((n ? n : 1) * elem_size(type_of(c)));
        if (!q->buf[c])
            return cc_error_set(err, "%s/%s/%s: out of memory for %zu rows", q->where,
                                cc_sample_group_names[cc_sample_column_group(c)],
                                cc_sample_columns[c].name, n);
        if (n &&
            H5Dread(q->d[c], mem_type(type_of(c)), H5S_ALL, H5S_ALL, H5P_DEFAULT, q->buf[c]) < 0)
            return cc_h5u_fail(err, "%s/%s/%s: cannot read", q->where,
                               cc_sample_group_names[cc_sample_column_group(c)],
                               cc_sample_columns[c].name);
    }
    return 0;
}

static void hand_over(sample_sets *q, cc_h5r_sample *s)
{
    void **b = q->buf;
    s->step = b[CC_COL_STEP];
    s->time = b[CC_COL_TIME];
    s->cell_offset = b[CC_COL_OFFSET_cells];
    s->spring_offset = b[CC_COL_OFFSET_springs];
    s->anchor_offset = b[CC_COL_OFFSET_anchors];
    s->grid_offset = b[CC_COL_OFFSET_grid];
#define TAKE(field, name, type, store, unit)      s->field = b[CC_COL_ROW_##field];
#define TAKE_GROUP(group, count, COLUMNS, offset) COLUMNS(TAKE)
    CC_RECORD_GROUPS(TAKE_GROUP)
#undef TAKE_GROUP
#undef TAKE
    s->ev_step = b[CC_COL_EV_STEP];
    s->ev_time = b[CC_COL_EV_TIME];
    s->ev_kind = b[CC_COL_EV_KIND];
    s->ev_cell = b[CC_COL_EV_CELL];
    s->ev_other = b[CC_COL_EV_OTHER];
    s->n_frames = q->rows[CC_COL_STEP];
    size_t *rows[CC_GROUP_COUNT] = {&s->n_rows, &s->n_spring_rows, &s->n_anchor_rows,
                                    &s->n_grid_rows};
    for (int g = 0; g < CC_GROUP_COUNT; g++)
        *rows[g] = q->present[CC_SG_ROWS + g] ? q->rows[cc_sample_group_first(CC_SG_ROWS + g)] : 0;
    s->n_events = q->present[G_EVENTS] ? q->rows[CC_COL_EV_STEP] : 0;
    memset(q->buf, 0, sizeof q->buf);
}

/* ---- the values of a sample ------------------------------------------------------ */

/* offsets[0..n_frames]: 0 first, non-decreasing; ending at rows when the
 * group is recorded. */
static int check_offsets(const char *where, const char *name, const int64_t *off, size_t n_frames,
                         int recorded, size_t rows, cc_error *err)
{
    if (off[0] != 0)
        return cc_error_set(err, "%s/frames/%s: starts at %lld where 0 was expected", where, name,
                            (long long)off[0]);
    for (size_t f = 1; f <= n_frames; f++)
        if (off[f] < off[f - 1])
            return cc_error_set(err,
                                "%s/frames/%s: row %zu is %lld, below row %zu (%lld); offsets "
                                "must not decrease",
                                where, name, f, (long long)off[f], f - 1, (long long)off[f - 1]);
    if (recorded && (uint64_t)off[n_frames] != (uint64_t)rows)
        return cc_error_set(err, "%s/frames/%s: ends at %lld where the %zu rows were expected",
                            where, name, (long long)off[n_frames], rows);
    return 0;
}

static int check_frames(const char *where, const cc_h5r_sample *s, const int *present,
                        cc_error *err)
{
    if (s->step[0] != 0 || s->time[0] != 0)
        return cc_error_set(err,
                            "%s/frames: the first frame is at step %lld, time %g where the "
                            "initial state (step 0, time 0) was expected",
                            where, (long long)s->step[0], s->time[0]);
    for (size_t f = 0; f < s->n_frames; f++) {
        if (s->step[f] < 0 || (f > 0 && s->step[f] < s->step[f - 1]))
            return cc_error_set(err,
                                "%s/frames/step: row %zu is %lld where a step >= 0 and >= the "
                                "previous frame's was expected",
                                where, f, (long long)s->step[f]);
        if (!isfinite(s->time[f]) || (f > 0 && s->time[f] < s->time[f - 1]))
            return cc_error_set(err,
                                "%s/frames/time: row %zu is %g where a finite time >= the "
                                "previous frame's was expected",
                                where, f, s->time[f]);
    }
    if (check_offsets(where, "cell_offset", s->cell_offset, s->n_frames, present[G_CELLS],
                      s->n_rows, err) ||
        check_offsets(where, "spring_offset", s->spring_offset, s->n_frames, present[G_SPRINGS],
                      s->n_spring_rows, err))
        return -1;
    if (s->anchor_offset && check_offsets(where, "anchor_offset", s->anchor_offset, s->n_frames, 1,
                                          s->n_anchor_rows, err))
        return -1;
    if (s->grid_offset &&
        check_offsets(where, "grid_offset", s->grid_offset, s->n_frames, 1, s->n_grid_rows, err))
        return -1;
    for (size_t f = 0; f < s->n_frames; f++) {
        int64_t nc = s->cell_offset[f + 1] - s->cell_offset[f];
        int64_t ns = s->spring_offset[f + 1] - s->spring_offset[f];
        if (ns > nc)
            return cc_error_set(err,
                                "%s/frames/spring_offset: frame %zu has %lld springs for %lld "
                                "cells (at most one spring per cell expected)",
                                where, f, (long long)ns, (long long)nc);
    }
    return 0;
}

/* Positions and lengths (um) and forces (nN) a file may hold: far beyond
 * any run, small enough that sums, spans and plot axes stay finite. */
#define MAX_LENGTH 1e12
#define MAX_FORCE  1e100
#define MAX_ENERGY 1e100 /* nN um */

/* Every v[i] (dataset GROUP/NAME) finite in [lo, hi]. */
static int finite_in(const char *where, const char *group, const char *name, const double *v,
                     size_t n, double lo, double hi, const char *what, cc_error *err)
{
    for (size_t i = 0; i < n; i++)
        if (!(v[i] >= lo && v[i] <= hi))
            return cc_error_set(err, "%s/%s/%s: row %zu is %g where %s was expected", where, group,
                                name, i, v[i], what);
    return 0;
}

static int finite_column(const char *where, const char *name, const double *v, size_t n, double lo,
                         double hi, const char *what, cc_error *err)
{
    return finite_in(where, "cells", name, v, n, lo, hi, what, err);
}

static int check_cells(const char *where, const cc_h5r_sample *s, cc_error *err)
{
    long long bound = (long long)s->id_bound;
    for (size_t i = 0; i < s->n_rows; i++) {
        if (s->id[i] < 0 || s->id[i] >= bound)
            return cc_error_set(err,
                                "%s/cells/id: row %zu is %lld where an id from 0 to %lld "
                                "was expected",
                                where, i, (long long)s->id[i], bound - 1);
        if (s->parent[i] < -1 || s->parent[i] >= bound)
            return cc_error_set(err,
                                "%s/cells/parent: row %zu is %lld where -1 or an id below %lld "
                                "was expected",
                                where, i, (long long)s->parent[i], bound);
        if (s->polarity[i] != 1 && s->polarity[i] != -1)
            return cc_error_set(err, "%s/cells/polarity: row %zu is %d where -1 or +1 was expected",
                                where, i, s->polarity[i]);
        if (s->attached[i] < 0)
            return cc_error_set(err,
                                "%s/cells/attached: row %zu is %d where a count >= 0 was expected",
                                where, i, s->attached[i]);
    }
    size_t n = s->n_rows;
    if (finite_column(where, "x", s->x, n, -MAX_LENGTH, MAX_LENGTH,
                      "a finite position within 1e12 um", err) ||
        finite_column(where, "half_length", s->half_length, n, 0, MAX_LENGTH,
                      "a finite length from 0 to 1e12 um", err) ||
        finite_column(where, "tension", s->tension, n, -MAX_FORCE, MAX_FORCE,
                      "a finite tension within 1e100 nN", err) ||
        finite_column(where, "traction", s->traction, n, -MAX_FORCE, MAX_FORCE,
                      "a finite traction within 1e100 nN", err) ||
        finite_column(where, "head_force", s->head_force, n, -MAX_FORCE, MAX_FORCE,
                      "a finite force within 1e100 nN", err))
        return -1;
    if (s->substrate_u && finite_column(where, "substrate_u", s->substrate_u, n, -MAX_LENGTH,
                                        MAX_LENGTH, "a finite displacement within 1e12 um", err))
        return -1;
    if (s->strain_energy && finite_column(where, "strain_energy", s->strain_energy, n, -MAX_ENERGY,
                                          MAX_ENERGY, "a finite energy within 1e100 nN um", err))
        return -1;
    return 0;
}

static int check_springs(const char *where, const cc_h5r_sample *s, cc_error *err)
{
    for (size_t i = 0; i < s->n_spring_rows; i++)
        if (!(fabs(s->spring_tension[i]) <= MAX_FORCE))
            return cc_error_set(err,
                                "%s/springs/tension: row %zu is %g where a finite tension within "
                                "1e100 nN was expected",
                                where, i, s->spring_tension[i]);
    return 0;
}

/* Within each frame, x[] (dataset GROUP/x, rows off[f] .. off[f+1]-1)
 * increasing (strictly: strict). */
static int ordered_in_frames(const char *where, const char *group, const double *x,
                             const int64_t *off, size_t n_frames, int strict, cc_error *err)
{
    for (size_t f = 0; f < n_frames; f++)
        for (int64_t i = off[f] + 1; i < off[f + 1]; i++)
            if (strict ? !(x[i] > x[i - 1]) : !(x[i] >= x[i - 1]))
                return cc_error_set(err,
                                    "%s/%s/x: row %lld is %g, below row %lld (%g) of the same "
                                    "frame %zu where places in %s order were expected",
                                    where, group, (long long)i, x[i], (long long)i - 1, x[i - 1], f,
                                    strict ? "increasing" : "non-decreasing");
    return 0;
}

/* The grid's points x = k h: within each frame, every spacing that of the
 * sample's first pair of points (to the rounding of k h). */
static int evenly_spaced(const char *where, const cc_h5r_sample *s, cc_error *err)
{
    double h = 0;
    for (size_t f = 0; f < s->n_frames; f++)
        for (int64_t i = s->grid_offset[f] + 1; i < s->grid_offset[f + 1]; i++) {
            double d = s->grid_x[i] - s->grid_x[i - 1];
            if (h == 0) h = d;
            double slack = 1e-9 * h + 1e-14 * fmax(fabs(s->grid_x[i]), fabs(s->grid_x[i - 1]));
            if (!(fabs(d - h) <= slack))
                return cc_error_set(err,
                                    "%s/grid/x: row %lld is %g, %g from row %lld (%g) of frame "
                                    "%zu where the grid's spacing %g was expected (points x = "
                                    "k h)",
                                    where, (long long)i, s->grid_x[i], d, (long long)i - 1,
                                    s->grid_x[i - 1], f, h);
        }
    return 0;
}

/* Every anchor's cell one of its frame's cells (when they are recorded):
 * mark[] (id bound entries) holds for each id the last frame it is in + 1. */
static int anchors_on_cells(const char *where, const cc_h5r_sample *s, cc_error *err)
{
    if (!s->id || s->id_bound == 0) return 0;
    size_t *mark = calloc(s->id_bound, sizeof *mark);
    if (!mark)
        return cc_error_set(err, "%s/anchors/cell: out of memory for %zu ids", where, s->id_bound);
    int rc = 0;
    for (size_t f = 0; f < s->n_frames && rc == 0; f++) {
        for (int64_t i = s->cell_offset[f]; i < s->cell_offset[f + 1]; i++)
            mark[s->id[i]] = f + 1;
        for (int64_t i = s->anchor_offset[f]; i < s->anchor_offset[f + 1] && rc == 0; i++)
            if (mark[s->anchor_cell[i]] != f + 1)
                rc = cc_error_set(err,
                                  "%s/anchors/cell: row %lld is %lld, not a cell of its frame "
                                  "%zu, where one of the frame's cells was expected",
                                  where, (long long)i, (long long)s->anchor_cell[i], f);
    }
    free(mark);
    return rc;
}

/* The anchors (sorted within each frame, of cells below the id bound and
 * in their frame) and the grid (evenly spaced, increasing within each
 * frame). */
static int check_substrate(const char *where, const cc_h5r_sample *s, cc_error *err)
{
    size_t na = s->n_anchor_rows, ng = s->n_grid_rows;
    if (s->anchor_offset) {
        for (size_t i = 0; i < na; i++)
            if (s->anchor_cell[i] < 0 || (uint64_t)s->anchor_cell[i] >= s->id_bound)
                return cc_error_set(err,
                                    "%s/anchors/cell: row %zu is %lld where the id of a cell "
                                    "(0 to %zu) was expected",
                                    where, i, (long long)s->anchor_cell[i], s->id_bound - 1);
        if (finite_in(where, "anchors", "x", s->anchor_x, na, -MAX_LENGTH, MAX_LENGTH,
                      "a finite place within 1e12 um", err) ||
            finite_in(where, "anchors", "u", s->anchor_u, na, -MAX_LENGTH, MAX_LENGTH,
                      "a finite displacement within 1e12 um", err) ||
            finite_in(where, "anchors", "force", s->anchor_force, na, -MAX_FORCE, MAX_FORCE,
                      "a finite force within 1e100 nN", err) ||
            ordered_in_frames(where, "anchors", s->anchor_x, s->anchor_offset, s->n_frames, 0,
                              err) ||
            anchors_on_cells(where, s, err))
            return -1;
    }
    if (s->grid_offset &&
        (finite_in(where, "grid", "x", s->grid_x, ng, -MAX_LENGTH, MAX_LENGTH,
                   "a finite place within 1e12 um", err) ||
         finite_in(where, "grid", "u", s->grid_u, ng, -MAX_LENGTH, MAX_LENGTH,
                   "a finite displacement within 1e12 um", err) ||
         ordered_in_frames(where, "grid", s->grid_x, s->grid_offset, s->n_frames, 1, err) ||
         evenly_spaced(where, s, err)))
        return -1;
    return 0;
}

static int check_events(const char *where, const cc_h5r_sample *s, cc_error *err)
{
    long long bound = (long long)s->id_bound;
    for (size_t e = 0; e < s->n_events; e++) {
        int kind = s->ev_kind[e];
        int64_t cell = s->ev_cell[e], other = s->ev_other[e];
        if (kind < 0 || kind > 4)
            return cc_error_set(err, "%s/events/kind: row %zu is %d where 0 to 4 was expected",
                                where, e, kind);
        if (s->ev_step[e] < 0)
            return cc_error_set(err,
                                "%s/events/step: row %zu is %lld where a step >= 0 was "
                                "expected",
                                where, e, (long long)s->ev_step[e]);
        if (!isfinite(s->ev_time[e]))
            return cc_error_set(err,
                                "%s/events/time: row %zu is %g where a finite time was "
                                "expected",
                                where, e, s->ev_time[e]);
        int boundary = kind == 3 || kind == 4;
        if (boundary ? cell != -1 : (cell < 0 || cell >= bound))
            return cc_error_set(err,
                                "%s/events/cell: row %zu (kind %d) is %lld where %s was "
                                "expected",
                                where, e, kind, (long long)cell,
                                boundary ? "-1" : "the id of a cell");
        if (kind == 1 && other != 1 && other != -1)
            return cc_error_set(err,
                                "%s/events/other: row %zu (a flip) is %lld where the new "
                                "polarity -1 or +1 was expected",
                                where, e, (long long)other);
        if (kind == 2 && (other < 0 || other >= bound))
            return cc_error_set(err,
                                "%s/events/other: row %zu (a division) is %lld where the "
                                "daughter's id was expected",
                                where, e, (long long)other);
    }
    return 0;
}

/* Ids a sample can hold: cells never disappear and a division adds one, so
 * every id is below the initial cells plus the rows plus the events (and
 * a table by id stays the size of the data read). */
static size_t id_bound(const cc_h5r *r, const cc_h5r_sample *s)
{
    return (size_t)r->info.n_cells + s->n_rows + s->n_events;
}

static int check_values(const cc_h5r *r, const char *where, const sample_sets *q, cc_h5r_sample *s,
                        cc_error *err)
{
    s->id_bound = id_bound(r, s);
    if (check_frames(where, s, q->present, err) || check_cells(where, s, err) ||
        check_springs(where, s, err) || check_substrate(where, s, err) ||
        check_events(where, s, err))
        return -1;
    return 0;
}

void cc_h5r_sample_free(cc_h5r_sample *s)
{
#define COLUMN(field, name, type, store, unit)       s->field,
#define GROUP_COLUMNS(group, count, COLUMNS, offset) COLUMNS(COLUMN)
    void *all[] = {s->step,
                   s->time,
                   s->cell_offset,
                   s->spring_offset,
                   s->anchor_offset,
                   s->grid_offset,
                   CC_RECORD_GROUPS(GROUP_COLUMNS) s->ev_step,
                   s->ev_cell,
                   s->ev_other,
                   s->ev_time,
                   s->ev_kind};
#undef GROUP_COLUMNS
#undef COLUMN
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        free(all[i]);
    memset(s, 0, sizeof *s);
}

static int read_sample_at(cc_h5r *r, const char *gpath, long index, cc_h5r_sample *s,
                          cc_error *err);

int cc_h5r_read_sample(cc_h5r *r, long index, cc_h5r_sample *s, cc_error *err)
{
    memset(s, 0, sizeof *s);
    char where[1200], gpath[32];
    snprintf(gpath, sizeof gpath, "samples/%06ld", index);
    snprintf(where, sizeof where, "%s/%s", r->at, gpath);
    int e = index < 0 || index >= r->info.samples ? 0 : cc_h5c_hard_path(r->loc, gpath, r->at, err);
    if (e < 0) return -1;
    if (e == 0)
        return cc_error_set(err, "%s: no such sample (the file holds %ld)", where, r->info.samples);
    return read_sample_at(r, gpath, index, s, err);
}

int cc_h5r_check_sample_group(hid_t file, const char *name, const char *gpath, long n_cells,
                              cc_error *err)
{
    cc_h5r r = {.file = file, .loc = file};
    snprintf(r.path, sizeof r.path, "%s", name);
    snprintf(r.at, sizeof r.at, "%s:", name);
    if (H5Fget_filesize(file, &r.file_size) < 0)
        return cc_h5u_fail(err, "%s: cannot tell its size", name);
    r.info.n_cells = n_cells;
    cc_h5r_sample s;
    memset(&s, 0, sizeof s);
    int rc = read_sample_at(&r, gpath, 0, &s, err);
    cc_h5r_sample_free(&s);
    return rc;
}

/* The sample in group gpath of r->loc (its path checked). */
static int read_sample_at(cc_h5r *r, const char *gpath, long index, cc_h5r_sample *s, cc_error *err)
{
    char where[1200];
    snprintf(where, sizeof where, "%s/%s", r->at, gpath[0] == '/' ? gpath + 1 : gpath);
    hid_t g = H5Gopen2(r->loc, gpath, H5P_DEFAULT);
    if (g < 0) return cc_h5u_fail(err, "%s: not a group", where);
    s->index = index;
    sample_sets q = {.r = r, .where = where};
    for (int c = 0; c < CC_COL_COUNT; c++)
        q.d[c] = H5I_INVALID_HID;
    int rc = 0;
    for (int c = 0; c < CC_COL_COUNT && rc == 0; c++)
        rc = open_column(&q, g, c, err);
    if (rc == 0) rc = check_shapes(&q, err);
    if (rc == 0) rc = read_columns(&q, err);
    H5Gclose(g);
    if (rc == 0) hand_over(&q, s);
    sets_close(&q);
    if (rc == 0) rc = check_values(r, where, &q, s, err);
    if (rc != 0) {
        cc_h5r_sample_free(s);
        s->index = index;
        return -1;
    }
    return 0;
}
