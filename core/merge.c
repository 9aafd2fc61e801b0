/* `cellclutch merge OUT.h5 SHARD.h5...`: the shards of a sweep (run with
 * --shard I/N) combined into the file a single run would have written: the
 * root attributes and each point's attributes and parameters from the first
 * shard, then every (point, sample) group copied from the one shard that
 * holds it, in order. Every shard 0..N-1 must be given once, all from the
 * same model and sets, and every sample must be found exactly once; the
 * output is written under a temporary name and renamed when complete.
 * With --summary, the sweep summary is rebuilt from the merged file (its
 * wall_seconds is null: the shards ran apart). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <hdf5.h>

#include "cli.h"
#include "h5_util.h"
#include "model.h"
#include "summary_json.h"
#include "temp_file.h"

/* ---- reading attributes ------------------------------------------------------ */

static int attr_exists(hid_t loc, const char *name)
{
    return H5Aexists(loc, name) > 0;
}

static int read_attr(hid_t loc, const char *name, hid_t type, void *out, const char *file,
                     cc_error *err)
{
    hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
    if (a < 0) return cc_h5u_fail(err, "%s: no attribute '%s'", file, name);
    herr_t rc = H5Aread(a, type, out);
    H5Aclose(a);
    if (rc < 0) return cc_h5u_fail(err, "%s: cannot read attribute '%s'", file, name);
    return 0;
}

static int read_i64(hid_t loc, const char *name, int64_t *v, const char *file, cc_error *err)
{
    return read_attr(loc, name, H5T_NATIVE_INT64, v, file, err);
}

/* A variable-length string attribute, malloc'd. */
static char *read_string(hid_t loc, const char *name, const char *file, cc_error *err)
{
    hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, H5T_VARIABLE);
    H5Tset_cset(t, H5T_CSET_UTF8);
    char *v = NULL;
    int rc = read_attr(loc, name, t, &v, file, err);
    H5Tclose(t);
    if (rc != 0) return NULL;
    char *copy = strdup(v ? v : "");
    H5free_memory(v);
    if (!copy) cc_error_set(err, "out of memory");
    return copy;
}

/* ---- copying ----------------------------------------------------------------- */

typedef struct copy_ctx {
    hid_t dst;
    const char *const *skip;
    int failed;
    cc_error *err;
} copy_ctx;

static herr_t copy_attr(hid_t loc, const char *name, const H5A_info_t *info, void *data)
{
    (void)info;
    copy_ctx *c = data;
    for (const char *const *s = c->skip; s && *s; s++)
        if (strcmp(*s, name) == 0) return 0;
    hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
    hid_t t = a >= 0 ? H5Aget_type(a) : H5I_INVALID_HID;
    hid_t sp = a >= 0 ? H5Aget_space(a) : H5I_INVALID_HID;
    hssize_t n = sp >= 0 ? H5Sget_simple_extent_npoints(sp) : -1;
    size_t size = t >= 0 ? H5Tget_size(t) : 0;
    void *buf = n >= 0 && size ? calloc((size_t)(n ? n : 1), size) : NULL;
    int ok = buf && H5Aread(a, t, buf) >= 0;
    if (ok) {
        hid_t b = H5Acreate2(c->dst, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
        ok = b >= 0 && H5Awrite(b, t, buf) >= 0;
        if (b >= 0) H5Aclose(b);
        H5Dvlen_reclaim(t, sp, H5P_DEFAULT, buf); /* H5Treclaim from 1.12 */
    }
    free(buf);
    if (sp >= 0) H5Sclose(sp);
    if (t >= 0) H5Tclose(t);
    if (a >= 0) H5Aclose(a);
    if (!ok) {
        cc_h5u_fail(c->err, "cannot copy attribute '%s'", name);
        c->failed = 1;
        return -1;
    }
    return 0;
}

static int copy_attrs(hid_t src, hid_t dst, const char *const *skip, cc_error *err)
{
    copy_ctx c = {.dst = dst, .skip = skip, .err = err};
    hsize_t idx = 0;
    if (H5Aiterate2(src, H5_INDEX_NAME, H5_ITER_INC, &idx, copy_attr, &c) < 0 || c.failed) {
        if (!c.failed) cc_h5u_fail(err, "cannot list attributes");
        return -1;
    }
    return 0;
}

static int make_group(hid_t file, const char *path, hid_t *g, cc_error *err)
{
    *g = cc_h5u_group_create(file, path);
    return *g < 0 ? cc_h5u_fail(err, "cannot create group '%s'", path) : 0;
}

/* ---- the merge ------------------------------------------------------------------ */

typedef struct shard {
    const char *path;
    hid_t file;
    int64_t index, count, points;
} shard;

static int open_shards(shard *sh, size_t n, cc_error *err)
{
    char *text0 = NULL, *sets0 = NULL;
    int rc = 0;
    for (size_t i = 0; rc == 0 && i < n; i++) {
        sh[i].file = H5Fopen(sh[i].path, H5F_ACC_RDONLY, H5P_DEFAULT);
        if (sh[i].file < 0) {
            rc = cc_h5u_fail(err, "cannot open shard '%s'", sh[i].path);
            break;
        }
        hid_t f = sh[i].file;
        int64_t complete = 0;
        if (!attr_exists(f, "complete") || read_i64(f, "complete", &complete, sh[i].path, err) ||
            complete != 1) {
            rc = cc_error_set(err, "%s: not a complete cellclutch file", sh[i].path);
            break;
        }
        if (H5Lexists(f, "/points", H5P_DEFAULT) <= 0 || !attr_exists(f, "shard_count")) {
            rc = cc_error_set(err,
                              "%s: not a shard of a sweep (written by `cellclutch sweep "
                              "--shard I/N`)",
                              sh[i].path);
            break;
        }
        if (read_i64(f, "shard_index", &sh[i].index, sh[i].path, err) ||
            read_i64(f, "shard_count", &sh[i].count, sh[i].path, err) ||
            read_i64(f, "points", &sh[i].points, sh[i].path, err)) {
            rc = -1;
            break;
        }
        char *text = read_string(f, "model_text", sh[i].path, err);
        char *sets = text ? read_string(f, "model_sets", sh[i].path, err) : NULL;
        if (!text || !sets) {
            free(text);
            rc = -1;
            break;
        }
        if (i == 0) {
            text0 = text;
            sets0 = sets;
            continue;
        }
        if (strcmp(text, text0) != 0 || strcmp(sets, sets0) != 0)
            rc = cc_error_set(err, "%s: a shard of another model or other --set options than %s",
                              sh[i].path, sh[0].path);
        else if (sh[i].count != sh[0].count || sh[i].points != sh[0].points)
            rc = cc_error_set(err,
                              "%s: shard %lld of %lld with %lld points, but %s is of %lld "
                              "with %lld points",
                              sh[i].path, (long long)sh[i].index, (long long)sh[i].count,
                              (long long)sh[i].points, sh[0].path, (long long)sh[0].count,
                              (long long)sh[0].points);
        free(text);
        free(sets);
    }
    free(text0);
    free(sets0);
    if (rc != 0) return -1;
    /* every shard exactly once */
    int64_t count = sh[0].count;
    for (int64_t k = 0; k < count; k++) {
        size_t found = 0, at = 0;
        for (size_t i = 0; i < n; i++)
            if (sh[i].index == k) {
                if (found)
                    return cc_error_set(err, "shard %lld/%lld is given twice (%s and %s)",
                                        (long long)k, (long long)count, sh[at].path, sh[i].path);
                found = 1;
                at = i;
            }
        if (!found)
            return cc_error_set(err,
                                "shard %lld of %lld is missing (shards are numbered 0 to %lld)",
                                (long long)k, (long long)count, (long long)count - 1);
    }
    return 0;
}

static int merge_point(hid_t out, shard *sh, size_t n, int64_t p, int64_t *written, cc_error *err)
{
    char path[96];
    snprintf(path, sizeof path, "/points/%06lld", (long long)p);
    hid_t src = H5Gopen2(sh[0].file, path, H5P_DEFAULT);
    if (src < 0) return cc_h5u_fail(err, "%s: no group '%s'", sh[0].path, path);
    int64_t samples = 0;
    hid_t g = H5I_INVALID_HID;
    int rc = read_i64(src, "samples", &samples, sh[0].path, err);
    if (rc == 0) rc = make_group(out, path, &g, err);
    if (rc == 0) rc = copy_attrs(src, g, NULL, err);
    H5Gclose(src);
    char sub[128];
    snprintf(sub, sizeof sub, "%s/parameters", path);
    if (rc == 0 && H5Ocopy(sh[0].file, sub, out, sub, H5P_DEFAULT, H5P_DEFAULT) < 0)
        rc = cc_h5u_fail(err, "cannot copy '%s' from %s", sub, sh[0].path);
    hid_t sg = H5I_INVALID_HID;
    snprintf(sub, sizeof sub, "%s/samples", path);
    if (rc == 0) rc = make_group(out, sub, &sg, err);
    if (sg >= 0) H5Gclose(sg);
    if (g >= 0) H5Gclose(g);
    for (int64_t s = 0; rc == 0 && s < samples; s++) {
        snprintf(sub, sizeof sub, "%s/samples/%06lld", path, (long long)s);
        size_t found = 0, at = 0;
        for (size_t i = 0; i < n; i++) {
            htri_t e = H5Lexists(sh[i].file, sub, H5P_DEFAULT);
            if (e < 0) return cc_h5u_fail(err, "%s: cannot look up '%s'", sh[i].path, sub);
            if (e == 0) continue;
            if (found)
                return cc_error_set(err, "sample %lld of point %lld is in both %s and %s",
                                    (long long)s, (long long)p, sh[at].path, sh[i].path);
            found = 1;
            at = i;
        }
        if (!found)
            return cc_error_set(err, "sample %lld of point %lld is in none of the shards",
                                (long long)s, (long long)p);
        if (H5Ocopy(sh[at].file, sub, out, sub, H5P_DEFAULT, H5P_DEFAULT) < 0)
            return cc_h5u_fail(err, "cannot copy '%s' from %s", sub, sh[at].path);
        ++*written;
    }
    return rc;
}

static int merge(const char *out_path, shard *sh, size_t n, cc_error *err)
{
    if (open_shards(sh, n, err) != 0) return -1;
    cc_temp t;
    if (cc_temp_open(&t, "output", out_path, err) != 0) return -1;
    cc_temp_close_fd(&t);
    const char *tmp = t.tmp;
    hid_t out = H5Fcreate(tmp, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (out < 0) {
        cc_h5u_fail(err, "cannot create HDF5 file '%s'", tmp);
        cc_temp_discard(&t);
        return -1;
    }
    static const char *const skip[] = {"shard_index", "shard_count", "samples",
                                       "points",      "complete",    NULL};
    int rc = copy_attrs(sh[0].file, out, skip, err);
    hid_t g = H5I_INVALID_HID;
    if (rc == 0) rc = make_group(out, "/points", &g, err);
    if (g >= 0) H5Gclose(g);
    int64_t written = 0;
    for (int64_t p = 0; rc == 0 && p < sh[0].points; p++)
        rc = merge_point(out, sh, n, p, &written, err);
    if (rc == 0) rc = cc_h5u_attr_int64(out, "samples", written, err);
    if (rc == 0) rc = cc_h5u_attr_int64(out, "points", sh[0].points, err);
    if (rc == 0 && H5Fflush(out, H5F_SCOPE_GLOBAL) < 0)
        rc = cc_h5u_fail(err, "cannot flush '%s'", tmp);
    if (rc == 0) rc = cc_h5u_attr_int(out, "complete", 1, err);
    if (H5Fclose(out) < 0 && rc == 0) rc = cc_h5u_fail(err, "cannot close '%s'", tmp);
    if (rc == 0) return cc_temp_publish(&t, err);
    cc_temp_discard(&t);
    return rc;
}

/* ---- the summary of a merged file ----------------------------------------- */

static int read_sample(hid_t g, long index, cc_sample_summary *s, const char *file, cc_error *err)
{
    int64_t v[6];
    static const char *const ints[] = {"steps",       "cells_initial", "cells_final",
                                       "protrusions", "flips",         "divisions"};
    for (int i = 0; i < 6; i++)
        if (read_i64(g, ints[i], &v[i], file, err) != 0) return -1;
    *s = (cc_sample_summary){.sample = index,
                             .steps = (long)v[0],
                             .cells_initial = (long)v[1],
                             .cells_final = (long)v[2],
                             .protrusions = (long)v[3],
                             .flips = (long)v[4],
                             .divisions = (long)v[5]};
    if (read_attr(g, "time_final", H5T_NATIVE_DOUBLE, &s->time_final, file, err) ||
        read_attr(g, "com_initial", H5T_NATIVE_DOUBLE, &s->com_initial, file, err) ||
        read_attr(g, "com_final", H5T_NATIVE_DOUBLE, &s->com_final, file, err) ||
        read_attr(g, "mean_cycle_time", H5T_NATIVE_DOUBLE, &s->mean_cycle_time, file, err) ||
        read_attr(g, "first_flip_time", H5T_NATIVE_DOUBLE, &s->first_flip_time, file, err))
        return -1;
    return 0;
}

/* Split "KEY=VALUE\nKEY=VALUE" (modified in place) into keys and values. */
static size_t split_sweep(char *text, char **keys, char **values, size_t max)
{
    size_t n = 0;
    char *p = text;
    while (*p && n < max) {
        char *nl = strchr(p, '\n');
        if (nl) *nl = '\0';
        char *eq = strchr(p, '=');
        if (eq) {
            *eq = '\0';
            keys[n] = p;
            values[n] = eq + 1;
            n++;
        }
        if (!nl) break;
        p = nl + 1;
    }
    return n;
}

#define MAX_KEYS 256

static int merged_summary(const char *h5_path, const char *json_path, cc_error *err)
{
    hid_t f = H5Fopen(h5_path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return cc_h5u_fail(err, "cannot open '%s'", h5_path);
    int64_t n_points = 0;
    cc_model base = {0};
    int rc = read_i64(f, "points", &n_points, h5_path, err);
    if (rc == 0 && (!(base.name = read_string(f, "model_name", h5_path, err)) ||
                    !(base.source = read_string(f, "model_source", h5_path, err)) ||
                    !(base.sets = read_string(f, "model_sets", h5_path, err))))
        rc = -1;
    size_t np = rc == 0 ? (size_t)n_points : 0;
    cc_summary_point *pts = calloc(np + 1, sizeof *pts);
    char **sweeps = calloc(np + 1, sizeof *sweeps);
    char *(*vals)[MAX_KEYS] = calloc(np + 1, sizeof *vals);
    char *keys[MAX_KEYS];
    size_t n_keys = 0;
    if (!pts || !sweeps || !vals) rc = cc_error_set(err, "out of memory");
    for (size_t p = 0; rc == 0 && p < np; p++) {
        char path[64];
        snprintf(path, sizeof path, "/points/%06zu", p);
        hid_t g = H5Gopen2(f, path, H5P_DEFAULT);
        if (g < 0) {
            rc = cc_h5u_fail(err, "%s: no group '%s'", h5_path, path);
            break;
        }
        int64_t samples = 0;
        uint64_t seed = 0;
        rc = read_i64(g, "samples", &samples, h5_path, err);
        if (rc == 0) rc = read_attr(g, "seed", H5T_NATIVE_UINT64, &seed, h5_path, err);
        if (rc == 0 && !(sweeps[p] = read_string(g, "sweep", h5_path, err))) rc = -1;
        char *k[MAX_KEYS];
        size_t nk = rc == 0 ? split_sweep(sweeps[p], k, vals[p], MAX_KEYS) : 0;
        if (p == 0) {
            n_keys = nk;
            memcpy(keys, k, nk * sizeof *k);
        }
        cc_sample_summary *ss = calloc((size_t)samples + 1, sizeof *ss);
        if (!ss && rc == 0) rc = cc_error_set(err, "out of memory");
        pts[p] = (cc_summary_point){.point = (long)p,
                                    .values = (const char *const *)vals[p],
                                    .seed = seed,
                                    .samples_total = (long)samples,
                                    .samples = ss,
                                    .n_samples = (size_t)samples};
        for (int64_t s = 0; rc == 0 && s < samples; s++) {
            char sp[96];
            snprintf(sp, sizeof sp, "samples/%06lld", (long long)s);
            hid_t sg = H5Gopen2(g, sp, H5P_DEFAULT);
            if (sg < 0) {
                rc = cc_h5u_fail(err, "%s: no group '%s/%s'", h5_path, path, sp);
                break;
            }
            rc = read_sample(sg, (long)s, &ss[s], h5_path, err);
            H5Gclose(sg);
        }
        H5Gclose(g);
    }
    H5Fclose(f);
    if (rc == 0)
        rc = cc_summary_write_sweep(json_path, &base, NAN, (const char *const *)keys, n_keys, pts,
                                    np, 0, 0, err);
    for (size_t p = 0; pts && p < np; p++) {
        free((void *)pts[p].samples);
        if (sweeps) free(sweeps[p]);
    }
    free(pts);
    free(sweeps);
    free(vals);
    free(base.name);
    free(base.source);
    free(base.sets);
    return rc;
}

int cc_cli_merge(int argc, char **argv)
{
    const char *out = NULL, *summary = NULL;
    int quiet = 0;
    shard *sh = calloc((size_t)argc + 1, sizeof *sh);
    size_t n = 0;
    if (!sh) return CC_EXIT_FAILURE;
    for (int i = 0; i < argc; i++) {
        if (!strcmp(argv[i], "--summary")) {
            if (i + 1 >= argc) {
                fprintf(stderr, "cellclutch: --summary needs a value\n");
                free(sh);
                return CC_EXIT_USAGE;
            }
            summary = argv[++i];
        } else if (!strcmp(argv[i], "--quiet") || !strcmp(argv[i], "-q")) {
            quiet = 1;
        } else if (argv[i][0] == '-' && argv[i][1]) {
            fprintf(stderr, "cellclutch: unknown option '%s' for merge\n", argv[i]);
            free(sh);
            return CC_EXIT_USAGE;
        } else if (!out) {
            out = argv[i];
        } else {
            sh[n++] = (shard){.path = argv[i], .file = H5I_INVALID_HID};
        }
    }
    if (!out || n == 0) {
        fprintf(stderr, "usage: cellclutch merge OUT.h5 SHARD.h5... [--summary OUT.json]\n");
        free(sh);
        return CC_EXIT_USAGE;
    }
    for (size_t i = 0; i < n; i++)
        if (!strcmp(sh[i].path, out)) {
            fprintf(stderr, "cellclutch: merge: the output %s is also given as a shard\n", out);
            free(sh);
            return CC_EXIT_USAGE;
        }
    cc_h5u_quiet();
    cc_error err = {{0}};
    int rc = merge(out, sh, n, &err);
    for (size_t i = 0; i < n; i++)
        if (sh[i].file >= 0) H5Fclose(sh[i].file);
    if (rc == 0 && summary) rc = merged_summary(out, summary, &err);
    free(sh);
    if (rc != 0) {
        fprintf(stderr, "cellclutch: merge: %s\n", err.message);
        return CC_EXIT_FAILURE;
    }
    if (!quiet)
        printf("merged %zu shard(s) into %s%s%s\n", n, out, summary ? ", summary " : "",
               summary ? summary : "");
    return CC_EXIT_OK;
}
