/* Reading an output file back (h5_read.h): plain HDF5 C API, every dataset
 * read whole into a freshly allocated array of the caller's type (HDF5
 * converts), attributes read as double or as string. */
#include "h5_read.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <hdf5.h>

#include "h5_util.h"

struct cc_h5r {
    hid_t file;
    char path[1024];
    cc_h5r_info info;
};

static int attr_double(hid_t loc, const char *name, double *value)
{
    if (H5Aexists(loc, name) <= 0) return -1;
    hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
    if (a < 0) return -1;
    hid_t t = H5Aget_type(a);
    int ok = t >= 0 && (H5Tget_class(t) == H5T_FLOAT || H5Tget_class(t) == H5T_INTEGER) &&
             H5Aread(a, H5T_NATIVE_DOUBLE, value) >= 0;
    if (t >= 0) H5Tclose(t);
    H5Aclose(a);
    return ok ? 0 : -1;
}

/* A variable-length or fixed-length string attribute into buf. */
static int attr_string(hid_t loc, const char *name, char *buf, size_t size)
{
    buf[0] = '\0';
    if (H5Aexists(loc, name) <= 0) return -1;
    hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
    if (a < 0) return -1;
    hid_t t = H5Aget_type(a);
    int rc = -1;
    if (t >= 0 && H5Tget_class(t) == H5T_STRING) {
        if (H5Tis_variable_str(t) > 0) {
            char *s = NULL;
            hid_t mt = H5Tcopy(H5T_C_S1);
            H5Tset_size(mt, H5T_VARIABLE);
            H5Tset_cset(mt, H5Tget_cset(t));
            if (H5Aread(a, mt, &s) >= 0 && s) {
                snprintf(buf, size, "%s", s);
                H5free_memory(s);
                rc = 0;
            }
            H5Tclose(mt);
        } else {
            size_t n = H5Tget_size(t);
            char *tmp = calloc(n + 1, 1);
            if (tmp && H5Aread(a, t, tmp) >= 0) {
                snprintf(buf, size, "%s", tmp);
                rc = 0;
            }
            free(tmp);
        }
    }
    if (t >= 0) H5Tclose(t);
    H5Aclose(a);
    return rc;
}

cc_h5r *cc_h5r_open(const char *path, cc_error *err)
{
    return cc_h5r_open_ex(path, 0, err);
}

cc_h5r *cc_h5r_open_ex(const char *path, int allow_incomplete, cc_error *err)
{
    cc_h5u_quiet();
    cc_h5r *r = calloc(1, sizeof *r);
    if (!r) {
        cc_error_set(err, "%s: out of memory", path);
        return NULL;
    }
    snprintf(r->path, sizeof r->path, "%s", path);
    r->file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (r->file < 0) {
        cc_h5u_fail(err, "%s: cannot open as HDF5", path);
        free(r);
        return NULL;
    }
    double complete = 0, interrupted = 0, sig = 0, v;
    int have_complete = attr_double(r->file, "complete", &complete) == 0;
    if (attr_double(r->file, "interrupted", &interrupted) != 0) interrupted = 0;
    if (attr_double(r->file, "signal", &sig) != 0) sig = 0;
    if (have_complete && complete != 1 && interrupted == 1) {
        if (!allow_incomplete) {
            cc_error_set(err,
                         "%s: incomplete output of a run stopped by signal %d (complete = 0; the "
                         "root attribute stopped_at_step says where each sample stopped)",
                         path, (int)sig);
            cc_h5r_close(r);
            return NULL;
        }
    } else if (!have_complete || complete != 1) {
        cc_error_set(err, "%s: not a complete cellclutch output (no root attribute complete = 1)",
                     path);
        cc_h5r_close(r);
        return NULL;
    }
    cc_h5r_info *in = &r->info;
    in->complete = complete == 1;
    in->interrupted = interrupted == 1;
    in->signal = (int)sig;
    attr_string(r->file, "model_name", in->model_name, sizeof in->model_name);
    if (attr_double(r->file, "dt", &in->dt) != 0) in->dt = 0;
    in->steps = attr_double(r->file, "steps", &v) == 0 ? (long)v : 0;
    in->record_every = attr_double(r->file, "record_every", &v) == 0 ? (long)v : 1;
    in->n_cells = attr_double(r->file, "n_cells", &v) == 0 ? (long)v : 0;
    in->samples = attr_double(r->file, "samples", &v) == 0 ? (long)v : 0;
    const char *kinds[5] = {"boundary", "substrate", "speed_load", "cil", "division"};
    char *dest[5] = {in->boundary, in->substrate, in->speed_load, in->cil, in->division};
    for (int k = 0; k < 5; k++) {
        char group[64];
        snprintf(group, sizeof group, "parameters/mechanisms/%s", kinds[k]);
        if (H5Lexists(r->file, "parameters", H5P_DEFAULT) > 0 &&
            H5Lexists(r->file, "parameters/mechanisms", H5P_DEFAULT) > 0 &&
            H5Lexists(r->file, group, H5P_DEFAULT) > 0) {
            hid_t g = H5Gopen2(r->file, group, H5P_DEFAULT);
            if (g >= 0) {
                attr_string(g, "plugin", dest[k], 64);
                H5Gclose(g);
            }
        }
    }
    if (in->samples <= 0) {
        cc_error_set(err, "%s: holds no samples", path);
        cc_h5r_close(r);
        return NULL;
    }
    return r;
}

void cc_h5r_close(cc_h5r *r)
{
    if (!r) return;
    if (r->file >= 0) H5Fclose(r->file);
    free(r);
}

const cc_h5r_info *cc_h5r_get_info(const cc_h5r *r)
{
    return &r->info;
}

static int group_attr(const cc_h5r *r, const char *group, const char *name, double *value)
{
    if (H5Lexists(r->file, "parameters", H5P_DEFAULT) <= 0) return -1;
    if (strchr(group + strlen("parameters"), '/') &&
        (H5Lexists(r->file, "parameters/mechanisms", H5P_DEFAULT) <= 0 ||
         H5Lexists(r->file, group, H5P_DEFAULT) <= 0))
        return -1;
    hid_t g = H5Gopen2(r->file, group, H5P_DEFAULT);
    if (g < 0) return -1;
    int rc = attr_double(g, name, value);
    H5Gclose(g);
    return rc;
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

/* Read dataset `group/name` of the sample group g whole into *out (n rows,
 * converted to mem_type of elem bytes). A missing group or dataset gives
 * zero rows and *out = NULL. */
static int read_column(hid_t g, const char *group, const char *name, hid_t mem_type, size_t elem,
                       void **out, size_t *n, const char *where, cc_error *err)
{
    *out = NULL;
    *n = 0;
    char path[96];
    snprintf(path, sizeof path, "%s/%s", group, name);
    if (H5Lexists(g, group, H5P_DEFAULT) <= 0 || H5Lexists(g, path, H5P_DEFAULT) <= 0) return 0;
    hid_t d = H5Dopen2(g, path, H5P_DEFAULT);
    if (d < 0) return cc_h5u_fail(err, "%s/%s: cannot open", where, path);
    hid_t sp = H5Dget_space(d);
    hsize_t dims[1] = {0};
    if (sp < 0 || H5Sget_simple_extent_ndims(sp) != 1) {
        if (sp >= 0) H5Sclose(sp);
        H5Dclose(d);
        return cc_error_set(err, "%s/%s: not a one-dimensional dataset", where, path);
    }
    H5Sget_simple_extent_dims(sp, dims, NULL);
    H5Sclose(sp);
    void *buf = malloc((dims[0] ? dims[0] : 1) * elem);
    if (!buf) {
        H5Dclose(d);
        return cc_error_set(err, "%s/%s: out of memory", where, path);
    }
    if (dims[0] && H5Dread(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) < 0) {
        free(buf);
        H5Dclose(d);
        return cc_h5u_fail(err, "%s/%s: cannot read", where, path);
    }
    H5Dclose(d);
    *out = buf;
    *n = (size_t)dims[0];
    return 0;
}

void cc_h5r_sample_free(cc_h5r_sample *s)
{
    void *all[] = {s->step,       s->time,     s->cell_offset, s->spring_offset,  s->id,
                   s->parent,     s->x,        s->half_length, s->tension,        s->traction,
                   s->head_force, s->polarity, s->attached,    s->spring_tension, s->ev_step,
                   s->ev_cell,    s->ev_other, s->ev_time,     s->ev_kind};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        free(all[i]);
    memset(s, 0, sizeof *s);
}

int cc_h5r_read_sample(cc_h5r *r, long index, cc_h5r_sample *s, cc_error *err)
{
    memset(s, 0, sizeof *s);
    char where[1200], gpath[32];
    snprintf(gpath, sizeof gpath, "samples/%06ld", index);
    snprintf(where, sizeof where, "%s:/%s", r->path, gpath);
    if (index < 0 || H5Lexists(r->file, gpath, H5P_DEFAULT) <= 0)
        return cc_error_set(err, "%s: no such sample (the file holds %ld)", where, r->info.samples);
    hid_t g = H5Gopen2(r->file, gpath, H5P_DEFAULT);
    if (g < 0) return cc_h5u_fail(err, "%s: cannot open", where);
    s->index = index;
    struct {
        const char *group, *name;
        hid_t type;
        size_t elem;
        void **out;
        size_t *n;
    } cols[] = {
        {"frames", "step", H5T_NATIVE_INT64, 8, (void **)&s->step, &s->n_frames},
        {"frames", "time", H5T_NATIVE_DOUBLE, 8, (void **)&s->time, NULL},
        {"frames", "cell_offset", H5T_NATIVE_INT64, 8, (void **)&s->cell_offset, NULL},
        {"frames", "spring_offset", H5T_NATIVE_INT64, 8, (void **)&s->spring_offset, NULL},
        {"cells", "id", H5T_NATIVE_INT64, 8, (void **)&s->id, &s->n_rows},
        {"cells", "parent", H5T_NATIVE_INT64, 8, (void **)&s->parent, NULL},
        {"cells", "x", H5T_NATIVE_DOUBLE, 8, (void **)&s->x, NULL},
        {"cells", "half_length", H5T_NATIVE_DOUBLE, 8, (void **)&s->half_length, NULL},
        {"cells", "tension", H5T_NATIVE_DOUBLE, 8, (void **)&s->tension, NULL},
        {"cells", "traction", H5T_NATIVE_DOUBLE, 8, (void **)&s->traction, NULL},
        {"cells", "head_force", H5T_NATIVE_DOUBLE, 8, (void **)&s->head_force, NULL},
        {"cells", "polarity", H5T_NATIVE_INT, sizeof(int), (void **)&s->polarity, NULL},
        {"cells", "attached", H5T_NATIVE_INT, sizeof(int), (void **)&s->attached, NULL},
        {"springs", "tension", H5T_NATIVE_DOUBLE, 8, (void **)&s->spring_tension,
         &s->n_spring_rows},
        {"events", "step", H5T_NATIVE_INT64, 8, (void **)&s->ev_step, &s->n_events},
        {"events", "time", H5T_NATIVE_DOUBLE, 8, (void **)&s->ev_time, NULL},
        {"events", "kind", H5T_NATIVE_INT, sizeof(int), (void **)&s->ev_kind, NULL},
        {"events", "cell", H5T_NATIVE_INT64, 8, (void **)&s->ev_cell, NULL},
        {"events", "other", H5T_NATIVE_INT64, 8, (void **)&s->ev_other, NULL},
    };
    size_t lengths[sizeof cols / sizeof cols[0]];
    int rc = 0;
    for (size_t c = 0; c < sizeof cols / sizeof cols[0] && rc == 0; c++)
        rc = read_column(g, cols[c].group, cols[c].name, cols[c].type, cols[c].elem, cols[c].out,
                         &lengths[c], where, err);
    H5Gclose(g);
    if (rc != 0) {
        cc_h5r_sample_free(s);
        return -1;
    }
    for (size_t c = 0; c < sizeof cols / sizeof cols[0]; c++)
        if (cols[c].n) *cols[c].n = lengths[c];
    /* Every column of a group has the rows of its first one. */
    size_t c = 0;
    while (c < sizeof cols / sizeof cols[0]) {
        size_t first = c;
        size_t want = lengths[first];
        if (!strcmp(cols[first].group, "frames")) want = lengths[first];
        for (c = first + 1;
             c < sizeof cols / sizeof cols[0] && !strcmp(cols[c].group, cols[first].group); c++) {
            size_t expect =
                (!strcmp(cols[c].name, "cell_offset") || !strcmp(cols[c].name, "spring_offset"))
                    ? want + 1
                    : want;
            if (lengths[c] != expect && !(lengths[c] == 0 && want == 0)) {
                cc_h5r_sample_free(s);
                return cc_error_set(err, "%s/%s/%s: %zu rows where %zu were expected", where,
                                    cols[c].group, cols[c].name, lengths[c], expect);
            }
        }
    }
    if (s->n_frames == 0 || !s->cell_offset) {
        cc_h5r_sample_free(s);
        return cc_error_set(err, "%s: holds no recorded frames", where);
    }
    if ((size_t)s->cell_offset[s->n_frames] != s->n_rows && s->n_rows != 0) {
        cc_h5r_sample_free(s);
        return cc_error_set(err, "%s: cell offsets end at %lld but there are %zu cell rows", where,
                            (long long)s->cell_offset[s->n_frames], s->n_rows);
    }
    return 0;
}
