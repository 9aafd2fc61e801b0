/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The HDF5 output file (output_h5.h; layout in README "Output").
 *
 * The file is created as PATH.tmp.PID. Per sample, every dataset is a
 * buffered column (h5_util.h) that writes one block at a time, so a long
 * sample never holds its frames in memory. cc_h5_commit flushes, writes the
 * root attribute complete = 1 last, closes, fsyncs and renames. After any
 * failed write the handle refuses further use: the file is then only fit to
 * be aborted. */
#include "output_h5.h"

#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <hdf5.h>

#include "cellclutch/cellclutch.h"
#include "h5_util.h"
#include "plugin_kinds.h"
#include "provenance.h"
#include "sample_layout.h"
#include "temp_file.h"

/* A recorded column's values, written by the function of their C type. */
#define COLUMN_WRITE(c, v, n, err)                                                                 \
    _Generic((v),                                                                                  \
        const long *: cc_h5u_column_long,                                                          \
        const double *: cc_h5u_column_f64,                                                         \
        const int *: cc_h5u_column_int)(c, v, n, err)

#define CC_EVENT_KIND_NAMES "protrusion,flip,division,wall_release,ring_closure"

struct cc_h5 {
    hid_t file;
    char *path;
    cc_temp tmp; /* the file written until commit */
    unsigned observables;
    cc_h5u_packer packer; /* the columns' chunk encoder, made once per file */
    int broken;           /* a write failed: only abort is possible */
    long n_samples;       /* samples ended */
    int sample_open;      /* between begin_sample and end_sample */
    long sample;
    char sample_path[64];
    long n_points;       /* sweep files: points added */
    unsigned *point_obs; /* observables of each point */
    int sweep;
    hid_t sample_group;
    int have[CC_COL_COUNT];
    cc_h5u_column col[CC_COL_COUNT];
    int64_t rows[CC_GROUP_COUNT]; /* rows of each group of record.h so far in this sample */
};

/* ---- the file-level attributes ------------------------------------------ */

static const struct {
    const char *name;
    size_t offset;
    int is_int;
} param_fields[] = {
#define REAL(f)                                                                                    \
    {                                                                                              \
#f, offsetof(cc_params, f), 0                                                              \
    }
#define INT(f)                                                                                     \
    {                                                                                              \
#f, offsetof(cc_params, f), 1                                                              \
    }
    REAL(L0),   REAL(v_f), REAL(r_contr), REAL(T_s), REAL(F_hs),  REAL(l0),
    REAL(k_cc), REAL(k),   REAL(K),       REAL(F_d), INT(N_back), INT(N_front),
#undef REAL
#undef INT
};

static int write_parameters(hid_t file, const cc_params *p, cc_error *err)
{
    hid_t g = cc_h5u_group_create(file, "parameters");
    if (g < 0) return cc_h5u_fail(err, "cannot create group '/parameters'");
    int rc = 0;
    for (size_t i = 0; rc == 0 && i < sizeof param_fields / sizeof param_fields[0]; i++) {
        const char *field = (const char *)p + param_fields[i].offset;
        if (param_fields[i].is_int)
            rc = cc_h5u_attr_int(g, param_fields[i].name, *(const int *)(const void *)field, err);
        else
            rc = cc_h5u_attr_double(g, param_fields[i].name, *(const double *)(const void *)field,
                                    err);
    }
    H5Gclose(g);
    return rc;
}

/* One mechanism's group: plugin, path and every schema parameter. */
static int write_mechanism(hid_t parent, int kind, const cc_mechanism *m, cc_error *err)
{
    const cc_plugin_descriptor *d = m->descriptor;
    const char *kind_name = cc_kind_name((cc_kind)kind); /* the kinds table (plugin_kinds.h) */
    hid_t g = cc_h5u_group_create(parent, kind_name);
    if (g < 0)
        return cc_h5u_fail(err, "cannot create group '/parameters/mechanisms/%s'", kind_name);
    int rc = cc_h5u_attr_string(g, "plugin", d->name, err);
    if (rc == 0) rc = cc_h5u_attr_string(g, "path", m->path, err);
    for (size_t i = 0; rc == 0 && i < d->n_params && m->config; i++) {
        const cc_param_spec *s = &d->params[i];
        const char *field = (const char *)m->config + s->offset;
        int optional = (s->flags & CC_PARAM_OPTIONAL) != 0;
        if (!strcmp(s->name, "plugin") || !strcmp(s->name, "path")) {
            rc = cc_error_set(err, "mechanism %s: parameter name '%s' clashes with an attribute",
                              kind_name, s->name);
        } else if (s->type == CC_PARAM_REAL) {
            rc = cc_h5u_attr_double(g, s->name, *(const double *)(const void *)field, err);
        } else if (s->type == CC_PARAM_INT) {
            long v = *(const long *)(const void *)field;
            if (!(optional && v == CC_PARAM_UNSET_INT)) rc = cc_h5u_attr_int64(g, s->name, v, err);
        } else if (s->type == CC_PARAM_BOOL) {
            int v = *(const int *)(const void *)field;
            if (!(optional && (long)v == CC_PARAM_UNSET_INT))
                rc = cc_h5u_attr_int(g, s->name, v, err);
        } else {
            rc = cc_error_set(err, "mechanism %s: parameter '%s' has unknown type %d", kind_name,
                              s->name, (int)s->type);
        }
    }
    H5Gclose(g);
    return rc;
}

static int write_mechanisms(hid_t file, const cc_model *model, cc_error *err)
{
    hid_t g = cc_h5u_group_create(file, "parameters/mechanisms");
    if (g < 0) return cc_h5u_fail(err, "cannot create group '/parameters/mechanisms'");
    int rc = 0;
    for (int k = 0; rc == 0 && k < CC_KIND_COUNT; k++)
        if (model->mechanism[k].descriptor) rc = write_mechanism(g, k, &model->mechanism[k], err);
    H5Gclose(g);
    return rc;
}

static int write_identity(hid_t file, const cc_model *model, cc_error *err)
{
    int rc = cc_h5u_attr_string(file, "creator", "cellclutch", err);
    if (rc == 0) rc = cc_h5u_attr_string(file, "version", CELLCLUTCH_VERSION, err);
    if (rc == 0) rc = cc_h5u_attr_string(file, "model_name", model->name, err);
    if (rc == 0) rc = cc_h5u_attr_string(file, "model_source", model->source, err);
    if (rc == 0) rc = cc_h5u_attr_string(file, "model_text", model->text, err);
    if (rc == 0) rc = cc_h5u_attr_string(file, "model_sets", model->sets, err);
    return rc;
}

/* The attributes, parameters and (empty) samples group of one model's run,
 * at the root of a plain file or in a sweep point's group. */
static int write_run(hid_t file, const cc_model *model, unsigned long long seed, cc_error *err)
{
    int rc = cc_h5u_attr_uint64(file, "seed", (uint64_t)seed, err);
    if (rc == 0)
        rc = cc_h5u_attr_string(file, "detach_probability",
                                model->probability == CC_PROBABILITY_EXACT ? "exact" : "linear",
                                err);
    if (rc == 0)
        rc = cc_h5u_attr_string(file, "integrator",
                                model->integrator == CC_INTEGRATOR_MIDSTEP ? "midstep" : "held",
                                err);
    if (rc == 0) rc = cc_h5u_attr_double(file, "dt", model->dt, err);
    if (rc == 0) rc = cc_h5u_attr_int64(file, "steps", model->steps, err);
    if (rc == 0) rc = cc_h5u_attr_int64(file, "record_every", model->record_every, err);
    if (rc == 0) rc = cc_h5u_attr_int64(file, "n_cells", model->n_cells, err);
    if (rc == 0) rc = write_parameters(file, &model->params, err);
    if (rc == 0) rc = write_mechanisms(file, model, err);
    if (rc == 0) {
        hid_t g = cc_h5u_group_create(file, "samples");
        if (g < 0) return cc_h5u_fail(err, "cannot create group '/samples'");
        H5Gclose(g);
    }
    return rc;
}

static int write_root(hid_t file, const cc_model *model, unsigned long long seed, cc_error *err)
{
    int rc = write_identity(file, model, err);
    if (rc == 0) rc = write_run(file, model, seed, err);
    return rc;
}

/* ---- provenance (README "Output") ------------------------------------------ */

/* The build and the libraries' versions, as root attributes. No clock: the
 * same run writes the same bytes. */
static int write_build(hid_t file, cc_error *err)
{
    cc_provenance p;
    cc_provenance_get(&p);
    int rc = 0;
    for (int i = 0; rc == 0 && i < CC_PROVENANCE_FIELDS; i++)
        rc = cc_h5u_attr_string(file, p.key[i], p.value[i], err);
    return rc;
}

typedef struct attr_names {
    char name[64][64];
    int n;
} attr_names;

static herr_t collect_name(hid_t loc, const char *name, const H5A_info_t *info, void *data)
{
    (void)loc;
    (void)info;
    attr_names *a = data;
    if (a->n < 64 && strlen(name) < sizeof a->name[0]) strcpy(a->name[a->n++], name);
    return 0;
}

/* Beside each attribute NAME of group `g` that has a unit, NAME.unit. */
static int write_units(hid_t g, const char *(*unit_of)(const void *ctx, const char *name),
                       const void *ctx, cc_error *err)
{
    attr_names a = {.n = 0};
    hsize_t idx = 0;
    if (H5Aiterate2(g, H5_INDEX_NAME, H5_ITER_INC, &idx, collect_name, &a) < 0)
        return cc_h5u_fail(err, "cannot list the attributes of the parameters");
    int rc = 0;
    for (int i = 0; rc == 0 && i < a.n; i++) {
        const char *unit = unit_of(ctx, a.name[i]);
        char name[80];
        if (!unit || !unit[0]) continue;
        snprintf(name, sizeof name, "%s.unit", a.name[i]);
        rc = cc_h5u_attr_string(g, name, unit, err);
    }
    return rc;
}

static const char *model_unit(const void *ctx, const char *name)
{
    const cc_model *model = ctx;
    return model->param_unit ? model->param_unit(name) : NULL;
}

static const char *plugin_unit(const void *ctx, const char *name)
{
    const cc_plugin_descriptor *d = ctx;
    for (size_t i = 0; i < d->n_params; i++)
        if (!strcmp(d->params[i].name, name)) return d->params[i].unit;
    return NULL;
}

/* Under `where` (the root, or a sweep point's group): the unit of every
 * parameter in parameters/ and parameters/mechanisms/KIND/, and the
 * SHA-256 of each plugin file loaded. */
static int write_units_and_digests(hid_t where, const cc_model *model, cc_error *err)
{
    hid_t g = H5Gopen2(where, "parameters", H5P_DEFAULT);
    if (g < 0) return cc_h5u_fail(err, "cannot open group 'parameters'");
    int rc = write_units(g, model_unit, model, err);
    H5Gclose(g);
    for (int k = 0; rc == 0 && k < CC_KIND_COUNT; k++) {
        const cc_mechanism *m = &model->mechanism[k];
        if (!m->descriptor) continue;
        char path[96], hex[CC_SHA256_HEX_SIZE];
        snprintf(path, sizeof path, "parameters/mechanisms/%s", cc_kind_name((cc_kind)k));
        g = H5Gopen2(where, path, H5P_DEFAULT);
        if (g < 0) return cc_h5u_fail(err, "cannot open group '%s'", path);
        cc_provenance_plugin_sha256(m->path, hex);
        rc = cc_h5u_attr_string(g, "sha256", hex, err);
        if (rc == 0) rc = write_units(g, plugin_unit, m->descriptor, err);
        H5Gclose(g);
    }
    return rc;
}

/* ---- lifecycle -------------------------------------------------------------- */

static void free_handle(cc_h5 *h)
{
    for (int c = 0; c < CC_COL_COUNT; c++)
        cc_h5u_column_free(&h->col[c]);
    cc_h5u_packer_free(&h->packer);
    free(h->point_obs);
    free(h->path);
    cc_temp_discard(&h->tmp);
    free(h);
}

/* Close every open object without writing more. */
static void close_quietly(cc_h5 *h)
{
    for (int c = 0; c < CC_COL_COUNT; c++)
        if (h->have[c]) {
            cc_h5u_column_discard(&h->col[c]);
            h->have[c] = 0;
        }
    if (h->sample_group >= 0) H5Gclose(h->sample_group);
    h->sample_group = H5I_INVALID_HID;
    if (h->file >= 0) H5Fclose(h->file);
    h->file = H5I_INVALID_HID;
}

static int usable(const cc_h5 *h, int need_sample, const char *what, cc_error *err);
static int fail(cc_h5 *h);

/* output.compression as a packer's deflate level (0: none) and the share
 * below which deflate's saving on a byte plane is not worth its time. */
static void compression_of(int compression, int *level, int *by_planes, double *noise)
{
    *noise = 1.0 / 64;
    *by_planes = 0;
    if (compression == CC_COMPRESSION_DEFAULT) {
        *level = 1;
        *by_planes = 1;
        *noise = 1.0 / 8;
    } else if (compression == CC_COMPRESSION_FAST) {
        *level = 1;
        *by_planes = 1;
        *noise = 1.0 / 4;
    } else if (compression >= 1 && compression <= CC_H5U_LEVEL_MAX) {
        *level = compression;
    } else {
        *level = 0;
    }
    if (!cc_h5u_compression_available()) *level = 0;
}

static cc_h5 *create(const char *path, const cc_model *model, unsigned long long seed, int sweep,
                     cc_error *err)
{
    if (!path || !model) {
        cc_error_set(err, "output: missing path or model");
        return NULL;
    }
    cc_h5u_quiet();
    cc_h5 *h = calloc(1, sizeof *h);
    if (!h || !(h->path = strdup(path))) {
        if (h) free_handle(h);
        cc_error_set(err, "output '%s': out of memory", path);
        return NULL;
    }
    h->file = H5I_INVALID_HID;
    h->sample_group = H5I_INVALID_HID;
    h->observables = cc_model_recorded(model);
    int level, by_planes;
    double noise;
    compression_of(model->compression, &level, &by_planes, &noise);
    if (cc_h5u_packer_init(&h->packer, level, by_planes, noise, err) != 0) {
        free_handle(h);
        return NULL;
    }
    h->tmp.fd = -1;
    if (cc_temp_open(&h->tmp, "output", path, err) != 0) {
        free_handle(h);
        return NULL;
    }
    cc_temp_close_fd(&h->tmp);
    h->file = H5Fcreate(h->tmp.tmp, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (h->file < 0) {
        cc_h5u_fail(err, "cannot create HDF5 file '%s'", h->tmp.tmp);
        free_handle(h);
        return NULL;
    }
    int *vfd = NULL;
    if (H5Fget_vfd_handle(h->file, H5P_DEFAULT, (void **)&vfd) < 0 || !vfd ||
        cc_temp_verify_fd(&h->tmp, *vfd, err) != 0) {
        if (!vfd) cc_error_set(err, "cannot check the HDF5 file '%s'", h->tmp.tmp);
        H5Fclose(h->file);
        h->file = H5I_INVALID_HID;
        free_handle(h);
        return NULL;
    }
    h->sweep = sweep;
    int rc;
    if (sweep) {
        rc = write_identity(h->file, model, err);
        if (rc == 0) rc = write_build(h->file, err);
        if (rc == 0) {
            hid_t g = cc_h5u_group_create(h->file, "points");
            if (g < 0)
                rc = cc_h5u_fail(err, "cannot create group '/points'");
            else
                H5Gclose(g);
        }
    } else {
        rc = write_root(h->file, model, seed, err);
        if (rc == 0) rc = write_build(h->file, err);
        if (rc == 0) rc = write_units_and_digests(h->file, model, err);
    }
    if (rc != 0) {
        cc_h5_abort(h);
        return NULL;
    }
    return h;
}

cc_h5 *cc_h5_create(const char *path, const cc_model *model, unsigned long long seed, cc_error *err)
{
    return create(path, model, seed, 0, err);
}

cc_h5 *cc_h5_create_sweep(const char *path, const cc_model *base, cc_error *err)
{
    return create(path, base, 0, 1, err);
}

/* A swept value as an attribute: an integer or real when the YAML text is a
 * plain number, else the text. */
static int write_value(hid_t g, const char *key, const char *text, cc_error *err)
{
    char *end;
    errno = 0;
    long long i = strtoll(text, &end, 10);
    if (text[0] && !*end && errno == 0) return cc_h5u_attr_int64(g, key, (int64_t)i, err);
    double d = strtod(text, &end);
    if (text[0] && !*end && isfinite(d)) return cc_h5u_attr_double(g, key, d, err);
    return cc_h5u_attr_string(g, key, text, err);
}

int cc_h5_add_point(cc_h5 *h, long point, const cc_model *model, unsigned long long seed,
                    long samples, const char *const *keys, const char *const *values, size_t n,
                    cc_error *err)
{
    if (usable(h, 0, "add_point", err) != 0) return -1;
    if (!h->sweep) return cc_error_set(err, "output '%s': add_point on a plain run file", h->path);
    if (point != h->n_points)
        return cc_error_set(err, "output '%s': point %ld added after %ld points", h->path, point,
                            h->n_points);
    unsigned *obs = realloc(h->point_obs, (size_t)(point + 1) * sizeof *obs);
    if (!obs) return cc_error_set(err, "output '%s': out of memory", h->path);
    h->point_obs = obs;
    obs[point] = cc_model_recorded(model);
    char path[48];
    snprintf(path, sizeof path, "/points/%06ld", point);
    hid_t g = cc_h5u_group_create(h->file, path);
    if (g < 0) {
        cc_h5u_fail(err, "cannot create group '%s'", path);
        return fail(h);
    }
    int rc = cc_h5u_attr_int64(g, "point", point, err);
    if (rc == 0) rc = cc_h5u_attr_int64(g, "samples", samples, err);
    if (rc == 0) rc = write_run(g, model, seed, err);
    if (rc == 0) rc = write_units_and_digests(g, model, err);
    /* The swept values: one attribute per key, and all of them as
     * KEY=VALUE lines, the form --set takes. */
    size_t len = 1;
    for (size_t i = 0; i < n; i++)
        len += strlen(keys[i]) + strlen(values[i]) + 2;
    char *sweep = calloc(1, len);
    if (!sweep && rc == 0) rc = cc_error_set(err, "output '%s': out of memory", h->path);
    for (size_t i = 0; rc == 0 && i < n; i++) {
        rc = write_value(g, keys[i], values[i], err);
        if (i) strcat(sweep, "\n");
        strcat(sweep, keys[i]);
        strcat(sweep, "=");
        strcat(sweep, values[i]);
    }
    if (rc == 0) rc = cc_h5u_attr_string(g, "sweep", sweep, err);
    free(sweep);
    H5Gclose(g);
    if (rc != 0) return fail(h);
    h->n_points++;
    return 0;
}

int cc_h5_mark_shard(cc_h5 *h, long index, long count, cc_error *err)
{
    if (usable(h, 0, "mark_shard", err) != 0) return -1;
    int rc = cc_h5u_attr_int64(h->file, "shard_index", index, err);
    if (rc == 0) rc = cc_h5u_attr_int64(h->file, "shard_count", count, err);
    return rc == 0 ? 0 : fail(h);
}

/* Refuse use of a NULL or broken handle, or (need_sample) one with no open
 * sample. */
static int usable(const cc_h5 *h, int need_sample, const char *what, cc_error *err)
{
    cc_h5u_quiet(); /* HDF5 prints errors per thread: any thread may write */
    if (!h) return cc_error_set(err, "output: %s on no open output", what);
    if (h->broken)
        return cc_error_set(err, "output '%s': %s after an earlier write error", h->path, what);
    if (need_sample && !h->sample_open)
        return cc_error_set(err, "output '%s': %s outside a sample (call begin_sample first)",
                            h->path, what);
    return 0;
}

int cc_h5_failed(const cc_h5 *h)
{
    return h && h->broken;
}

const char *cc_h5_path(const cc_h5 *h)
{
    return h ? h->path : "";
}

static int fail(cc_h5 *h)
{
    h->broken = 1;
    return -1;
}

static int open_groups(cc_h5 *h, hid_t groups[CC_SG_COUNT], cc_error *err)
{
    int want[CC_SG_COUNT] = {
        [CC_SG_FRAMES] = 1,
        [CC_SG_ROWS + CC_GROUP_cells] = (h->observables & CC_OBS_CELLS) != 0,
        [CC_SG_ROWS + CC_GROUP_springs] = (h->observables & CC_OBS_SPRINGS) != 0,
        [CC_SG_ROWS + CC_GROUP_anchors] = (h->observables & CC_OBS_ANCHORS) != 0,
        [CC_SG_ROWS + CC_GROUP_grid] = (h->observables & CC_OBS_GRID) != 0,
        [CC_SG_EVENTS] = (h->observables & CC_OBS_EVENTS) != 0};
    for (int g = 0; g < CC_SG_COUNT; g++) {
        groups[g] = H5I_INVALID_HID;
        if (!want[g]) continue;
        groups[g] = cc_h5u_group_create(h->sample_group, cc_sample_group_names[g]);
        if (groups[g] < 0)
            return cc_h5u_fail(err, "cannot create group '%s/%s'", h->sample_path,
                               cc_sample_group_names[g]);
    }
    for (int c = 0; c < CC_COL_COUNT; c++) {
        int group = cc_sample_column_group(c);
        hid_t g = groups[group];
        if (g < 0 || groups[cc_sample_column_needs(c)] < 0) continue;
        char full[96];
        snprintf(full, sizeof full, "%s/%s/%s", h->sample_path, cc_sample_group_names[group],
                 cc_sample_columns[c].name);
        if (cc_h5u_column_create(&h->col[c], g, cc_sample_columns[c].name, full,
                                 cc_sample_columns[c].type, cc_sample_columns[c].unit, &h->packer,
                                 err) != 0)
            return -1;
        h->have[c] = 1;
    }
    if (h->have[CC_COL_EV_KIND] &&
        cc_h5u_attr_string(h->col[CC_COL_EV_KIND].dset, "names", CC_EVENT_KIND_NAMES, err) != 0)
        return -1;
    /* Offsets start with the row of frame 0. */
    for (int g = 0; g < CC_GROUP_COUNT; g++)
        if (h->have[CC_COL_OFFSET_cells + g] &&
            cc_h5u_column_one_i64(&h->col[CC_COL_OFFSET_cells + g], 0, err) != 0)
            return -1;
    return 0;
}

static int begin(cc_h5 *h, long point, long sample, cc_error *err)
{
    if (usable(h, 0, "begin_sample", err) != 0) return -1;
    if (h->sample_open)
        return cc_error_set(err, "output '%s': begin_sample %ld while sample %ld is still open",
                            h->path, sample, h->sample);
    if (sample < 0)
        return cc_error_set(err, "output '%s': sample index %ld is negative", h->path, sample);
    if (h->sweep && (point < 0 || point >= h->n_points))
        return cc_error_set(err, "output '%s': sample of point %ld, which was not added", h->path,
                            point);
    if (h->sweep != (point >= 0))
        return cc_error_set(err, "output '%s': %s", h->path,
                            h->sweep ? "a sweep file needs the point of each sample"
                                     : "a plain run file has no points");
    if (h->sweep) {
        h->observables = h->point_obs[point];
        snprintf(h->sample_path, sizeof h->sample_path, "/points/%06ld/samples/%06ld", point,
                 sample);
    } else {
        snprintf(h->sample_path, sizeof h->sample_path, "/samples/%06ld", sample);
    }
    htri_t exists = H5Lexists(h->file, h->sample_path, H5P_DEFAULT);
    if (exists < 0) return cc_h5u_fail(err, "cannot look up '%s'", h->sample_path);
    if (exists > 0)
        return cc_error_set(err, "output '%s': sample %ld was already written", h->path, sample);

    h->sample_group = cc_h5u_group_create(h->file, h->sample_path);
    if (h->sample_group < 0) {
        cc_h5u_fail(err, "cannot create group '%s'", h->sample_path);
        return fail(h);
    }
    h->sample = sample;
    h->sample_open = 1;
    memset(h->rows, 0, sizeof h->rows);
    hid_t groups[CC_SG_COUNT];
    for (int g = 0; g < CC_SG_COUNT; g++)
        groups[g] = H5I_INVALID_HID;
    int rc = cc_h5u_attr_int64(h->sample_group, "sample", sample, err);
    if (rc == 0) rc = open_groups(h, groups, err);
    for (int g = 0; g < CC_SG_COUNT; g++)
        if (groups[g] >= 0) H5Gclose(groups[g]);
    return rc == 0 ? 0 : fail(h);
}

int cc_h5_begin_sample(cc_h5 *h, long sample, cc_error *err)
{
    return begin(h, -1, sample, err);
}

int cc_h5_begin_point_sample(cc_h5 *h, long point, long sample, cc_error *err)
{
    return begin(h, point, sample, err);
}

/* Whether the rows of group g are written (the first of its columns is). */
static int group_written(const cc_h5 *h, int g)
{
    return h->have[cc_sample_group_first(CC_SG_ROWS + g)];
}

int cc_h5_frame(cc_h5 *h, const cc_frame *f, cc_error *err)
{
    if (usable(h, 1, "frame", err) != 0) return -1;
    if (!f) return cc_error_set(err, "output '%s': frame is NULL", h->path);
#define MISSING(field, name, type, store, unit) || !f->field
#define CHECK_GROUP(group, count, COLUMNS, offset)                                                 \
    if (group_written(h, CC_GROUP_##group) && f->count > 0 && (0 COLUMNS(MISSING)))                \
        return cc_error_set(err, "output '%s': frame at step %ld lacks a column of its %s",        \
                            h->path, f->step, #group);
    CC_RECORD_GROUPS(CHECK_GROUP)
#undef CHECK_GROUP
#undef MISSING
    if (f->n_springs > f->n)
        return cc_error_set(err, "output '%s': frame at step %ld has %zu springs for %zu cells",
                            h->path, f->step, f->n_springs, f->n);

    cc_h5u_column *c = h->col;
    long step = f->step;
    int rc = cc_h5u_column_long(&c[CC_COL_STEP], &step, 1, err);
    if (rc == 0) rc = cc_h5u_column_f64(&c[CC_COL_TIME], &f->time, 1, err);
#define WRITE_OFFSET(group, count, COLUMNS, offset)                                                \
    h->rows[CC_GROUP_##group] += (int64_t)f->count;                                                \
    if (rc == 0 && h->have[CC_COL_OFFSET_##group])                                                 \
        rc = cc_h5u_column_one_i64(&c[CC_COL_OFFSET_##group], h->rows[CC_GROUP_##group], err);
    CC_RECORD_GROUPS(WRITE_OFFSET)
#undef WRITE_OFFSET
    /* Each group's columns: their period (the rows of a frame) and rows. */
#define PERIOD(field, name, type, store, unit) c[CC_COL_ROW_##field].period = n;
#define WRITE(field, name, type, store, unit)                                                      \
    if (rc == 0 && n > 0) rc = COLUMN_WRITE(&c[CC_COL_ROW_##field], f->field, n, err);
#define WRITE_GROUP(group, count, COLUMNS, offset)                                                 \
    if (group_written(h, CC_GROUP_##group)) {                                                      \
        size_t n = f->count;                                                                       \
        COLUMNS(PERIOD)                                                                            \
        COLUMNS(WRITE)                                                                             \
    }
    CC_RECORD_GROUPS(WRITE_GROUP)
#undef WRITE_GROUP
#undef WRITE
#undef PERIOD
    return rc == 0 ? 0 : fail(h);
}

int cc_h5_event(cc_h5 *h, const cc_event *e, cc_error *err)
{
    if (usable(h, 1, "event", err) != 0) return -1;
    if (!e) return cc_error_set(err, "output '%s': event is NULL", h->path);
    if (!h->have[CC_COL_EV_KIND]) return 0; /* events are not recorded */
    cc_h5u_column *c = h->col;
    int kind = e->kind;
    int rc = cc_h5u_column_long(&c[CC_COL_EV_STEP], &e->step, 1, err);
    if (rc == 0) rc = cc_h5u_column_f64(&c[CC_COL_EV_TIME], &e->time, 1, err);
    if (rc == 0) rc = cc_h5u_column_int(&c[CC_COL_EV_KIND], &kind, 1, err);
    if (rc == 0) rc = cc_h5u_column_long(&c[CC_COL_EV_CELL], &e->cell, 1, err);
    if (rc == 0) rc = cc_h5u_column_long(&c[CC_COL_EV_OTHER], &e->other, 1, err);
    return rc == 0 ? 0 : fail(h);
}

static int write_summary(hid_t g, const cc_sample_summary *s, cc_error *err)
{
    int rc = cc_h5u_attr_int64(g, "steps", s->steps, err);
    if (rc == 0) rc = cc_h5u_attr_double(g, "time_final", s->time_final, err);
    if (rc == 0) rc = cc_h5u_attr_int64(g, "cells_initial", s->cells_initial, err);
    if (rc == 0) rc = cc_h5u_attr_int64(g, "cells_final", s->cells_final, err);
    if (rc == 0) rc = cc_h5u_attr_double(g, "com_initial", s->com_initial, err);
    if (rc == 0) rc = cc_h5u_attr_double(g, "com_final", s->com_final, err);
    if (rc == 0) rc = cc_h5u_attr_int64(g, "protrusions", s->protrusions, err);
    if (rc == 0) rc = cc_h5u_attr_double(g, "mean_cycle_time", s->mean_cycle_time, err);
    if (rc == 0) rc = cc_h5u_attr_int64(g, "flips", s->flips, err);
    if (rc == 0) rc = cc_h5u_attr_double(g, "first_flip_time", s->first_flip_time, err);
    if (rc == 0) rc = cc_h5u_attr_int64(g, "divisions", s->divisions, err);
    return rc;
}

int cc_h5_end_sample(cc_h5 *h, const cc_sample_summary *s, cc_error *err)
{
    if (usable(h, 1, "end_sample", err) != 0) return -1;
    if (!s) return cc_error_set(err, "output '%s': summary is NULL", h->path);
    if (s->sample != h->sample)
        return cc_error_set(err,
                            "output '%s': end_sample with the summary of sample %ld in sample %ld",
                            h->path, s->sample, h->sample);
    int rc = 0;
    for (int c = 0; c < CC_COL_COUNT; c++)
        if (h->have[c]) {
            if (rc == 0)
                rc = cc_h5u_column_close(&h->col[c], err);
            else
                cc_h5u_column_discard(&h->col[c]);
            h->have[c] = 0;
        }
    if (rc == 0) rc = write_summary(h->sample_group, s, err);
    if (H5Gclose(h->sample_group) < 0 && rc == 0)
        rc = cc_h5u_fail(err, "cannot close group '%s'", h->sample_path);
    h->sample_group = H5I_INVALID_HID;
    h->sample_open = 0;
    if (rc != 0) return fail(h);
    h->n_samples++;
    return 0;
}

/* Write the root's closing attributes (complete last), close, rename. */
/* How a run that was stopped early ended: the signal, and the steps each
 * written sample completed. */
typedef struct stop_info {
    int signal;
    const int64_t *stopped_at_step;
    size_t n_samples;
} stop_info;

static int finish(cc_h5 *h, const stop_info *stop, cc_error *err)
{
    if (usable(h, 0, "commit", err) != 0) {
        if (h) cc_h5_abort(h);
        return -1;
    }
    if (h->sample_open) {
        cc_error_set(err, "output '%s': commit while sample %ld is still open", h->path, h->sample);
        cc_h5_abort(h);
        return -1;
    }
    int rc = cc_h5u_attr_int64(h->file, "samples", h->n_samples, err);
    if (rc == 0 && h->sweep) rc = cc_h5u_attr_int64(h->file, "points", h->n_points, err);
    if (rc == 0 && stop) {
        rc = cc_h5u_attr_int(h->file, "interrupted", 1, err);
        if (rc == 0) rc = cc_h5u_attr_int(h->file, "signal", stop->signal, err);
        if (rc == 0)
            rc = cc_h5u_attr_int64_array(h->file, "stopped_at_step", stop->stopped_at_step,
                                         stop->n_samples, err);
    }
    if (rc == 0 && H5Fflush(h->file, H5F_SCOPE_GLOBAL) < 0)
        rc = cc_h5u_fail(err, "cannot flush '%s'", h->tmp.tmp);
    if (rc == 0) rc = cc_h5u_attr_int(h->file, "complete", stop ? 0 : 1, err);
    if (rc != 0) {
        fail(h);
        cc_h5_abort(h);
        return -1;
    }
    herr_t closed = H5Fclose(h->file);
    h->file = H5I_INVALID_HID;
    if (closed < 0) {
        cc_h5u_fail(err, "cannot close '%s'", h->tmp.tmp);
        fail(h);
        cc_h5_abort(h);
        return -1;
    }
    rc = cc_temp_publish(&h->tmp, err);
    free_handle(h);
    return rc;
}

int cc_h5_commit(cc_h5 *h, cc_error *err)
{
    return finish(h, NULL, err);
}

int cc_h5_commit_interrupted(cc_h5 *h, int signal, const cc_sample_summary *samples, size_t n,
                             cc_error *err)
{
    int64_t *stopped = malloc((n ? n : 1) * sizeof *stopped);
    if (!stopped) {
        if (h) cc_h5_abort(h);
        return cc_error_set(err, "out of memory");
    }
    for (size_t s = 0; s < n; s++)
        stopped[s] = samples[s].steps;
    stop_info stop = {.signal = signal, .stopped_at_step = stopped, .n_samples = n};
    int rc = finish(h, &stop, err);
    free(stopped);
    return rc;
}

void cc_h5_abort(cc_h5 *h)
{
    if (!h) return;
    cc_h5u_quiet();
    if (h->broken) cc_h5u_poison(); /* HDF5 may not survive closing it again at exit */
    close_quietly(h);
    free_handle(h); /* removes the temporary */
}
