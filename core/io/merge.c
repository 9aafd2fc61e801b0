/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The merge of a sweep's shards (merge.h; its command line is cli_merge.c):
 * the shards of a sweep (run with --shard I/N) combined into the file a single run would have
 * written: the root attributes and each point's attributes and parameters from the first shard,
 * then every (point, sample) group copied from the one shard that holds it, in order. Every shard
 * 0..N-1 must be given once, all from the same model and sets, and every sample must be found
 * exactly once; the output is written under a temporary name and renamed when complete. With
 * --summary, the sweep summary is rebuilt from the merged file (its wall_seconds is null: the
 * shards ran apart). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <hdf5.h>

#include "merge.h"
#include "h5_check.h"
#include "h5_read.h"
#include "h5_util.h"
#include "model.h"
#include "paths.h"
#include "summary_json.h"
#include "temp_file.h"

/* ---- reading attributes ------------------------------------------------------ */

/* "FILE:/OBJECT" for messages. */
static void where_of(char *buf, size_t size, const char *file, const char *object)
{
    snprintf(buf, size, "%s:%s", file, object);
}

/* A required whole number in [lo, hi]. */
static int need_long(hid_t loc, const char *where, const char *name, long long lo, long long hi,
                     int64_t *v, cc_error *err)
{
    long long x = 0;
    int rc = cc_h5c_long(loc, where, name, lo, hi, &x, err);
    if (rc == 1) {
        char what[96];
        snprintf(what, sizeof what, "one whole number from %lld to %lld", lo, hi);
        return cc_h5c_missing(err, where, name, what);
    }
    if (rc == 0) *v = (int64_t)x;
    return rc;
}

static int need_real(hid_t loc, const char *where, const char *name, double *v, cc_error *err)
{
    int rc = cc_h5c_real(loc, where, name, 0, v, err);
    return rc == 1 ? cc_h5c_missing(err, where, name, "one number") : rc;
}

/* A required string, malloc'd; NULL with err set. */
static char *need_string(hid_t loc, const char *where, const char *name, cc_error *err)
{
    char *v = NULL;
    int rc = cc_h5c_text_dup(loc, where, name, &v, err);
    if (rc == 1) cc_h5c_missing(err, where, name, "one string");
    return rc == 0 ? v : NULL;
}

/* Links in the group at path (0 when there is none). */
static hsize_t links_in(hid_t file, const char *path)
{
    H5G_info_t gi;
    if (H5Lexists(file, path, H5P_DEFAULT) <= 0 ||
        H5Gget_info_by_name(file, path, &gi, H5P_DEFAULT) < 0)
        return 0;
    return gi.nlinks;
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

/* ---- checking the shards --------------------------------------------------------- */

/* Most sweep keys a point may have. */
#define MAX_KEYS 256
/* Most points, samples per point and shards a file may claim. */
#define MAX_COUNT ((long long)INT32_MAX)

typedef struct shard {
    const char *path;
    hid_t file;
    int64_t index, count, points;
    char *version, *text, *sets;
} shard;

static void shard_free(shard *s)
{
    if (s->file >= 0) H5Fclose(s->file);
    s->file = H5I_INVALID_HID;
    free(s->version);
    free(s->text);
    free(s->sets);
    s->version = s->text = s->sets = NULL;
}

typedef struct link_check {
    char name[512]; /* the first link that is not a plain hard one */
    int soft, rc;   /* soft (1), external or user-defined (2); or the object's names */
} link_check;

static herr_t check_link(hid_t root, const char *name, const H5L_info_t *info, void *data)
{
    link_check *c = data;
    H5O_info_t oi;
    if (info->type != H5L_TYPE_HARD)
        c->soft = info->type == H5L_TYPE_SOFT ? 1 : 2;
    else if (H5Oget_info_by_name(root, name, &oi, H5P_DEFAULT) < 0)
        return -1;
    else if (oi.rc > 1)
        c->rc = (int)oi.rc;
    else
        return 0;
    snprintf(c->name, sizeof c->name, "%s", name);
    return 1;
}

/* Every link of the shard is a hard one to an object of its own: merge
 * copies whole groups, and a soft or external link would reach the
 * merged file (and whoever reads it) unchecked, a second name would file
 * one sample or parameter group under another point. */
static int plain_links(const shard *s, cc_error *err)
{
    link_check c = {{0}, 0, 0};
    herr_t e = H5Lvisit(s->file, H5_INDEX_NAME, H5_ITER_INC, check_link, &c);
    if (e < 0) return cc_h5u_fail(err, "%s: cannot list its objects", s->path);
    if (c.soft)
        return cc_error_set(err, "%s:/%s: %s where an object of this file was expected", s->path,
                            c.name, c.soft == 1 ? "a soft link" : "an external link");
    if (c.rc)
        return cc_error_set(err,
                            "%s:/%s: one object under %d names (hard links) where an object "
                            "of its own was expected",
                            s->path, c.name, c.rc);
    return 0;
}

/* Open one shard and read its root attributes, each checked. */
static int open_shard(shard *s, cc_error *err)
{
    char where[1100];
    where_of(where, sizeof where, s->path, "/");
    s->file = H5Fopen(s->path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (s->file < 0) return cc_h5u_fail(err, "cannot open shard '%s' as HDF5", s->path);
    hid_t f = s->file;
    int64_t complete = 0;
    if (need_long(f, where, "complete", 0, 1, &complete, err) != 0) return -1;
    if (complete != 1) return cc_error_set(err, "%s: not a complete cellclutch file", s->path);
    if (H5Lexists(f, "/points", H5P_DEFAULT) <= 0 || H5Aexists(f, "shard_count") <= 0)
        return cc_error_set(err,
                            "%s: not a shard of a sweep (written by `cellclutch sweep "
                            "--shard I/N`)",
                            s->path);
    long long groups = (long long)links_in(f, "/points");
    if (need_long(f, where, "shard_count", 1, MAX_COUNT, &s->count, err) != 0 ||
        need_long(f, where, "shard_index", 0, s->count - 1, &s->index, err) != 0 ||
        need_long(f, where, "points", 1, groups < MAX_COUNT ? groups : MAX_COUNT, &s->points,
                  err) != 0)
        return -1;
    if (!(s->version = need_string(f, where, "version", err)) ||
        !(s->text = need_string(f, where, "model_text", err)) ||
        !(s->sets = need_string(f, where, "model_sets", err)))
        return -1;
    return plain_links(s, err);
}

/* Shard b was run like shard a: the same version, model, sets and counts. */
static int same_run(const shard *a, const shard *b, cc_error *err)
{
    if (strcmp(a->version, b->version) != 0)
        return cc_error_set(err, "%s: written by cellclutch %s, but %s by %s", b->path, b->version,
                            a->path, a->version);
    if (strcmp(a->text, b->text) != 0 || strcmp(a->sets, b->sets) != 0)
        return cc_error_set(err, "%s: a shard of another model or other --set options than %s",
                            b->path, a->path);
    if (a->count != b->count || a->points != b->points)
        return cc_error_set(err,
                            "%s: shard %lld of %lld with %lld points, but %s is of %lld "
                            "with %lld points",
                            b->path, (long long)b->index, (long long)b->count, (long long)b->points,
                            a->path, (long long)a->count, (long long)a->points);
    return 0;
}

/* Every shard 0..count-1 given exactly once. */
static int every_shard_once(const shard *sh, size_t n, cc_error *err)
{
    int64_t count = sh[0].count;
    for (size_t i = 0; i < n; i++)
        for (size_t j = i + 1; j < n; j++)
            if (sh[i].index == sh[j].index)
                return cc_error_set(err, "shard %lld/%lld is given twice (%s and %s)",
                                    (long long)sh[i].index, (long long)count, sh[i].path,
                                    sh[j].path);
    for (int64_t k = 0; k < count; k++) { /* stops at the first missing one */
        size_t i = 0;
        while (i < n && sh[i].index != k)
            i++;
        if (i == n)
            return cc_error_set(err,
                                "shard %lld of %lld is missing (shards are numbered 0 to %lld)",
                                (long long)k, (long long)count, (long long)count - 1);
    }
    return 0;
}

/* Split "KEY=VALUE\nKEY=VALUE" (modified in place) into keys and values;
 * -1 with more than max pairs. */
static long split_sweep(char *text, char **keys, char **values, size_t max)
{
    size_t n = 0;
    char *p = text;
    while (*p) {
        char *nl = strchr(p, '\n');
        if (nl) *nl = '\0';
        char *eq = strchr(p, '=');
        if (eq) {
            if (n == max) return -1;
            *eq = '\0';
            keys[n] = p;
            values[n] = eq + 1;
            n++;
        }
        if (!nl) break;
        p = nl + 1;
    }
    return (long)n;
}

/* What one point says about itself. */
typedef struct point_attrs {
    int64_t samples;
    uint64_t seed;
    char *sweep;
} point_attrs;

static int read_point(hid_t file, const char *file_name, int64_t p, point_attrs *pa, cc_error *err)
{
    char path[64], where[1200];
    snprintf(path, sizeof path, "/points/%06lld", (long long)p);
    where_of(where, sizeof where, file_name, path);
    pa->sweep = NULL;
    char root[1100];
    where_of(root, sizeof root, file_name, "");
    int e = cc_h5c_hard_path(file, path, root, err);
    if (e < 0) return -1;
    H5O_info_t oi;
    if (e == 0 || H5Oget_info_by_name(file, path, &oi, H5P_DEFAULT) < 0 ||
        oi.type != H5O_TYPE_GROUP)
        return cc_error_set(err, "%s: no such group (expected point %lld of the sweep)", where,
                            (long long)p);
    hid_t g = H5Gopen2(file, path, H5P_DEFAULT);
    if (g < 0) return cc_h5u_fail(err, "%s: cannot open", where);
    int rc = need_long(g, where, "samples", 0, MAX_COUNT, &pa->samples, err);
    if (rc == 0) {
        rc = cc_h5c_u64(g, where, "seed", &pa->seed, err);
        if (rc == 1) rc = cc_h5c_missing(err, where, "seed", "the point's seed");
    }
    if (rc == 0 && !(pa->sweep = need_string(g, where, "sweep", err))) rc = -1;
    H5Gclose(g);
    return rc;
}

/* The keys of a sweep text, compared with those of point 0. */
static int same_keys(const char *where, const char *sweep, const char *sweep0, const char *where0,
                     cc_error *err)
{
    char *a = strdup(sweep), *b = strdup(sweep0);
    char *ka[MAX_KEYS], *va[MAX_KEYS], *kb[MAX_KEYS], *vb[MAX_KEYS];
    int rc = 0;
    if (!a || !b) {
        rc = cc_error_set(err, "out of memory");
    } else {
        long na = split_sweep(a, ka, va, MAX_KEYS), nb = split_sweep(b, kb, vb, MAX_KEYS);
        if (na < 0)
            rc = cc_error_set(err, "%s: attribute 'sweep' has more than %d keys", where, MAX_KEYS);
        else if (na != nb)
            rc = cc_error_set(err,
                              "%s: attribute 'sweep' has %ld keys where %ld (those of %s) were "
                              "expected",
                              where, na, nb, where0);
        for (long k = 0; rc == 0 && k < na; k++)
            if (strcmp(ka[k], kb[k]) != 0)
                rc = cc_error_set(err,
                                  "%s: attribute 'sweep' has key '%s' where '%s' (as in %s) was "
                                  "expected",
                                  where, ka[k], kb[k], where0);
    }
    free(a);
    free(b);
    return rc;
}

/* A sample group's summary attributes, each checked. */
static int read_sample(hid_t g, const char *where, long index, cc_sample_summary *s, cc_error *err)
{
    int64_t v[6];
    static const char *const ints[] = {"steps",       "cells_initial", "cells_final",
                                       "protrusions", "flips",         "divisions"};
    for (int i = 0; i < 6; i++)
        if (need_long(g, where, ints[i], 0, INT64_MAX / 2, &v[i], err) != 0) return -1;
    *s = (cc_sample_summary){.sample = index,
                             .steps = (long)v[0],
                             .cells_initial = (long)v[1],
                             .cells_final = (long)v[2],
                             .protrusions = (long)v[3],
                             .flips = (long)v[4],
                             .divisions = (long)v[5]};
    if (need_real(g, where, "time_final", &s->time_final, err) ||
        need_real(g, where, "com_initial", &s->com_initial, err) ||
        need_real(g, where, "com_final", &s->com_final, err) ||
        need_real(g, where, "mean_cycle_time", &s->mean_cycle_time, err) ||
        need_real(g, where, "first_flip_time", &s->first_flip_time, err))
        return -1;
    return 0;
}

/* The one shard that holds sample s of point p (and its summary checked);
 * -1 when none or several do. */
static int find_sample(const shard *sh, size_t n, int64_t p, int64_t s, size_t *at, cc_error *err)
{
    char sub[96];
    snprintf(sub, sizeof sub, "/points/%06lld/samples/%06lld", (long long)p, (long long)s);
    size_t found = 0;
    for (size_t i = 0; i < n; i++) {
        if (links_in(sh[i].file, "/points") == 0) continue;
        char pp[64];
        snprintf(pp, sizeof pp, "/points/%06lld/samples", (long long)p);
        if (links_in(sh[i].file, pp) == 0) continue;
        char root[1100];
        where_of(root, sizeof root, sh[i].path, "");
        int e = cc_h5c_hard_path(sh[i].file, sub, root, err);
        if (e < 0) return -1;
        if (e == 0) continue;
        if (found)
            return cc_error_set(err, "sample %lld of point %lld is in both %s and %s", (long long)s,
                                (long long)p, sh[*at].path, sh[i].path);
        found = 1;
        *at = i;
    }
    if (!found)
        return cc_error_set(err, "sample %lld of point %lld is in none of the shards", (long long)s,
                            (long long)p);
    char where[1200];
    where_of(where, sizeof where, sh[*at].path, sub);
    hid_t g = H5Gopen2(sh[*at].file, sub, H5P_DEFAULT);
    if (g < 0) return cc_h5u_fail(err, "%s: not a group", where);
    cc_sample_summary sum;
    int rc = read_sample(g, where, (long)s, &sum, err);
    H5Gclose(g);
    /* Its frames, cells and events, checked as analyze checks a run's:
     * merge copies the group as it is into a file marked complete. */
    char pp[64], pw[1200];
    snprintf(pp, sizeof pp, "/points/%06lld", (long long)p);
    where_of(pw, sizeof pw, sh[*at].path, pp);
    hid_t pg = rc == 0 ? H5Gopen2(sh[*at].file, pp, H5P_DEFAULT) : H5I_INVALID_HID;
    if (rc == 0 && pg < 0) rc = cc_h5u_fail(err, "%s: cannot open", pw);
    int64_t n_cells = 0;
    if (rc == 0) rc = need_long(pg, pw, "n_cells", 1, CC_H5R_MAX_CELLS, &n_cells, err);
    if (pg >= 0) H5Gclose(pg);
    if (rc == 0)
        rc = cc_h5r_check_sample_group(sh[*at].file, sh[*at].path, sub, (long)n_cells, err);
    return rc;
}

/* ---- a point's attributes and parameters, alike in every shard ------------------ */

#define MAX_ATTR_BYTES ((hsize_t)1 << 20)

/* The raw bytes of attribute name of loc (strings as text), or NULL. */
static char *attr_bytes(hid_t loc, const char *where, const char *name, size_t *size, cc_error *err)
{
    hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
    if (a < 0) {
        cc_h5u_fail(err, "%s: cannot open attribute '%s'", where, name);
        return NULL;
    }
    hid_t t = H5Aget_type(a);
    H5T_class_t cls = t >= 0 ? H5Tget_class(t) : H5T_NO_CLASS;
    hsize_t bytes = H5Aget_storage_size(a);
    char *buf = NULL;
    if (cls == H5T_STRING) {
        H5Aclose(a);
        a = H5I_INVALID_HID;
        if (cc_h5c_text_dup(loc, where, name, &buf, err) == 0) *size = strlen(buf);
    } else if (t < 0 || H5Tdetect_class(t, H5T_VLEN) != 0 || H5Tdetect_class(t, H5T_STRING) != 0 ||
               H5Tdetect_class(t, H5T_REFERENCE) != 0 || bytes > MAX_ATTR_BYTES) {
        cc_error_set(err, "%s: attribute '%s' is of a type or size no cellclutch file holds", where,
                     name);
    } else if (!(buf = malloc(bytes ? (size_t)bytes : 1))) {
        cc_error_set(err, "out of memory");
    } else if (H5Aread(a, t, buf) < 0) {
        cc_h5u_fail(err, "%s: cannot read attribute '%s'", where, name);
        free(buf);
        buf = NULL;
    } else {
        *size = (size_t)bytes;
    }
    if (t >= 0) H5Tclose(t);
    if (a >= 0) H5Aclose(a);
    return buf;
}

/* The type of attribute name of loc (to close), or H5I_INVALID_HID. */
static hid_t attr_type(hid_t loc, const char *name)
{
    hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
    if (a < 0) return H5I_INVALID_HID;
    hid_t t = H5Aget_type(a);
    H5Aclose(a);
    return t;
}

typedef struct same_ctx {
    hid_t b;
    const char *wa, *wb;
    cc_error *err;
    int failed;
} same_ctx;

static herr_t same_attr(hid_t a, const char *name, const H5A_info_t *info, void *data)
{
    (void)info;
    same_ctx *c = data;
    if (H5Aexists(c->b, name) <= 0) {
        c->failed = 1;
        cc_error_set(c->err, "%s: no attribute '%s' (as in %s)", c->wb, name, c->wa);
        return -1;
    }
    size_t na = 0, nb = 0;
    char *va = attr_bytes(a, c->wa, name, &na, c->err), *vb = NULL;
    if (va) vb = attr_bytes(c->b, c->wb, name, &nb, c->err);
    hid_t ta = attr_type(a, name), tb = attr_type(c->b, name);
    int same =
        va && vb && ta >= 0 && tb >= 0 && na == nb && memcmp(va, vb, na) == 0 &&
        (H5Tget_class(ta) == H5T_STRING ? H5Tget_class(tb) == H5T_STRING : H5Tequal(ta, tb) > 0);
    if (va && vb && !same)
        cc_error_set(c->err, "%s: attribute '%s' differs from that of %s", c->wb, name, c->wa);
    if (ta >= 0) H5Tclose(ta);
    if (tb >= 0) H5Tclose(tb);
    free(va);
    free(vb);
    if (same) return 0;
    c->failed = 1;
    return -1;
}

/* Groups a and b (where wa, wb) hold the same attributes and, group by
 * group, the same subgroups. */
static int same_tree(hid_t a, hid_t b, const char *wa, const char *wb, int depth, cc_error *err)
{
    H5O_info_t ia, ib;
    if (H5Oget_info(a, &ia) < 0 || H5Oget_info(b, &ib) < 0)
        return cc_h5u_fail(err, "%s: cannot look up", wb);
    if (ia.num_attrs != ib.num_attrs)
        return cc_error_set(err, "%s: %llu attributes where %llu (as in %s) were expected", wb,
                            (unsigned long long)ib.num_attrs, (unsigned long long)ia.num_attrs, wa);
    same_ctx c = {b, wa, wb, err, 0};
    hsize_t idx = 0;
    if (H5Aiterate2(a, H5_INDEX_NAME, H5_ITER_INC, &idx, same_attr, &c) < 0 || c.failed)
        return c.failed ? -1 : cc_h5u_fail(err, "%s: cannot list attributes", wa);
    if (depth == 0) return 0;
    H5G_info_t ga, gb;
    if (H5Gget_info(a, &ga) < 0 || H5Gget_info(b, &gb) < 0)
        return cc_h5u_fail(err, "%s: cannot list", wb);
    if (ga.nlinks != gb.nlinks)
        return cc_error_set(err, "%s: %llu members where %llu (as in %s) were expected", wb,
                            (unsigned long long)gb.nlinks, (unsigned long long)ga.nlinks, wa);
    for (hsize_t k = 0; k < ga.nlinks; k++) {
        char name[256], sa[1400], sb[1400];
        ssize_t len = H5Lget_name_by_idx(a, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name,
                                         H5P_DEFAULT);
        if (len < 0 || (size_t)len >= sizeof name)
            return cc_error_set(err, "%s: a member with no name or a name too long", wa);
        snprintf(sa, sizeof sa, "%s/%s", wa, name);
        snprintf(sb, sizeof sb, "%s/%s", wb, name);
        H5O_info_t oa, ob;
        if (H5Oget_info_by_name(a, name, &oa, H5P_DEFAULT) < 0 || oa.type != H5O_TYPE_GROUP)
            return cc_error_set(err, "%s: not a group", sa);
        if (H5Lexists(b, name, H5P_DEFAULT) <= 0 ||
            H5Oget_info_by_name(b, name, &ob, H5P_DEFAULT) < 0 || ob.type != H5O_TYPE_GROUP)
            return cc_error_set(err, "%s: no such group (as in %s)", sb, sa);
        hid_t ca = H5Gopen2(a, name, H5P_DEFAULT), cb = H5Gopen2(b, name, H5P_DEFAULT);
        int rc = ca < 0 || cb < 0 ? cc_h5u_fail(err, "%s: cannot open", sb)
                                  : same_tree(ca, cb, sa, sb, depth - 1, err);
        if (ca >= 0) H5Gclose(ca);
        if (cb >= 0) H5Gclose(cb);
        if (rc != 0) return rc;
    }
    return 0;
}

/* Point p's group and its parameters hold in shard b what they hold in
 * shard a: merge writes shard 0's, so any difference would be lost. */
static int same_point(const shard *a, const shard *b, int64_t p, cc_error *err)
{
    char path[64], wa[1200], wb[1200];
    snprintf(path, sizeof path, "/points/%06lld", (long long)p);
    where_of(wa, sizeof wa, a->path, path);
    where_of(wb, sizeof wb, b->path, path);
    hid_t ga = H5Gopen2(a->file, path, H5P_DEFAULT), gb = H5Gopen2(b->file, path, H5P_DEFAULT);
    int rc = ga < 0 || gb < 0 ? cc_h5u_fail(err, "%s: cannot open", wb)
                              : same_tree(ga, gb, wa, wb, 0, err);
    if (ga >= 0) H5Gclose(ga);
    if (gb >= 0) H5Gclose(gb);
    if (rc != 0) return rc;
    char sub[96];
    snprintf(sub, sizeof sub, "%s/parameters", path);
    where_of(wa, sizeof wa, a->path, sub);
    where_of(wb, sizeof wb, b->path, sub);
    int ea = H5Lexists(a->file, sub, H5P_DEFAULT), eb = H5Lexists(b->file, sub, H5P_DEFAULT);
    if (ea <= 0 && eb <= 0) return 0;
    if (ea <= 0 || eb <= 0)
        return cc_error_set(err, "%s: present in one shard only (%s)", ea > 0 ? wb : wa,
                            ea > 0 ? "absent here" : "absent from the other");
    ga = H5Gopen2(a->file, sub, H5P_DEFAULT);
    gb = H5Gopen2(b->file, sub, H5P_DEFAULT);
    rc = ga < 0 || gb < 0 ? cc_h5u_fail(err, "%s: not a group", ga < 0 ? wa : wb)
                          : same_tree(ga, gb, wa, wb, 4, err);
    if (ga >= 0) H5Gclose(ga);
    if (gb >= 0) H5Gclose(gb);
    return rc;
}

/* Point p agrees in every shard (samples, seed, sweep values; its keys
 * those of point 0), its sample groups add up to its samples and each is
 * found exactly once. */
static int check_point(const shard *sh, size_t n, int64_t p, const char *sweep0, int64_t *samples,
                       cc_error *err)
{
    point_attrs first = {0};
    int rc = read_point(sh[0].file, sh[0].path, p, &first, err);
    char where0[1200], w0[1200];
    snprintf(where0, sizeof where0, "%s:/points/000000", sh[0].path);
    snprintf(w0, sizeof w0, "%s:/points/%06lld", sh[0].path, (long long)p);
    if (rc == 0 && sweep0) rc = same_keys(w0, first.sweep, sweep0, where0, err);
    hsize_t groups = 0;
    char sg[64];
    snprintf(sg, sizeof sg, "/points/%06lld/samples", (long long)p);
    for (size_t i = 0; rc == 0 && i < n; i++) {
        groups += links_in(sh[i].file, sg);
        if (i == 0) continue;
        point_attrs pa = {0};
        rc = read_point(sh[i].file, sh[i].path, p, &pa, err);
        char w[1200];
        snprintf(w, sizeof w, "%s:/points/%06lld", sh[i].path, (long long)p);
        if (rc == 0 && pa.samples != first.samples)
            rc = cc_error_set(err,
                              "%s: attribute 'samples' is %lld where %lld (as in %s) was "
                              "expected",
                              w, (long long)pa.samples, (long long)first.samples, w0);
        if (rc == 0 && pa.seed != first.seed)
            rc = cc_error_set(err,
                              "%s: attribute 'seed' is %llu where %llu (as in %s) was "
                              "expected",
                              w, (unsigned long long)pa.seed, (unsigned long long)first.seed, w0);
        if (rc == 0 && strcmp(pa.sweep, first.sweep) != 0)
            rc = cc_error_set(err, "%s: attribute 'sweep' differs from that of %s", w, w0);
        if (rc == 0) rc = same_point(&sh[0], &sh[i], p, err);
        free(pa.sweep);
    }
    if (rc == 0 && groups != (hsize_t)first.samples)
        rc = cc_error_set(err,
                          "%s: attribute 'samples' is %lld but the shards hold %llu sample "
                          "groups of this point",
                          w0, (long long)first.samples, (unsigned long long)groups);
    for (int64_t s = 0; rc == 0 && s < first.samples; s++) {
        size_t at = 0;
        rc = find_sample(sh, n, p, s, &at, err);
    }
    if (rc == 0) *samples = first.samples;
    free(first.sweep);
    return rc;
}

/* Everything the merge and its summary read, before anything is written. */
static int check_shards(shard *sh, size_t n, int64_t **samples, cc_error *err)
{
    *samples = NULL;
    for (size_t i = 0; i < n; i++) {
        if (open_shard(&sh[i], err) != 0) return -1;
        if (i > 0 && same_run(&sh[0], &sh[i], err) != 0) return -1;
    }
    if (every_shard_once(sh, n, err) != 0) return -1;
    int64_t *per = calloc((size_t)sh[0].points, sizeof *per);
    if (!per) return cc_error_set(err, "out of memory");
    point_attrs p0 = {0};
    int rc = read_point(sh[0].file, sh[0].path, 0, &p0, err);
    for (int64_t p = 0; rc == 0 && p < sh[0].points; p++)
        rc = check_point(sh, n, p, p0.sweep, &per[p], err);
    free(p0.sweep);
    if (rc != 0) {
        free(per);
        return -1;
    }
    *samples = per;
    return 0;
}

/* ---- the merge ------------------------------------------------------------------ */

static int merge_point(hid_t out, shard *sh, size_t n, int64_t p, int64_t samples, int64_t *written,
                       cc_error *err)
{
    char path[96];
    snprintf(path, sizeof path, "/points/%06lld", (long long)p);
    hid_t src = H5Gopen2(sh[0].file, path, H5P_DEFAULT);
    if (src < 0) return cc_h5u_fail(err, "%s: no group '%s'", sh[0].path, path);
    hid_t g = H5I_INVALID_HID;
    int rc = make_group(out, path, &g, err);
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
        size_t at = 0;
        if (find_sample(sh, n, p, s, &at, err) != 0) return -1;
        if (H5Ocopy(sh[at].file, sub, out, sub, H5P_DEFAULT, H5P_DEFAULT) < 0)
            return cc_h5u_fail(err, "cannot copy '%s' from %s", sub, sh[at].path);
        ++*written;
    }
    return rc;
}

static int merged_summary(const char *h5_path, const char *json_path, cc_merge_observer observe,
                          cc_error *err);

static int merge(const char *out_path, const char *summary, shard *sh, size_t n,
                 cc_merge_observer observe, cc_error *err)
{
    int64_t *samples = NULL;
    if (check_shards(sh, n, &samples, err) != 0) return CC_MERGE_BAD_SHARDS;
    cc_temp t;
    if (cc_temp_open(&t, "output", out_path, err) != 0) {
        free(samples);
        return -1;
    }
    cc_temp_close_fd(&t);
    const char *tmp = t.tmp;
    hid_t out = H5Fcreate(tmp, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (out < 0) {
        cc_h5u_fail(err, "cannot create HDF5 file '%s'", tmp);
        cc_temp_discard(&t);
        free(samples);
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
        rc = merge_point(out, sh, n, p, samples[p], &written, err);
    free(samples);
    if (rc == 0) rc = cc_h5u_attr_int64(out, "samples", written, err);
    if (rc == 0) rc = cc_h5u_attr_int64(out, "points", sh[0].points, err);
    if (rc == 0 && H5Fflush(out, H5F_SCOPE_GLOBAL) < 0)
        rc = cc_h5u_fail(err, "cannot flush '%s'", tmp);
    if (rc == 0) rc = cc_h5u_attr_int(out, "complete", 1, err);
    if (H5Fclose(out) < 0 && rc == 0) rc = cc_h5u_fail(err, "cannot close '%s'", tmp);
    /* the summary from the finished temporary, so a failure publishes nothing */
    if (rc == 0 && summary) rc = merged_summary(tmp, summary, observe, err);
    if (rc == 0) return cc_temp_publish(&t, err);
    cc_temp_discard(&t);
    return rc;
}

/* ---- the summary of a merged file ----------------------------------------- */

static int merged_summary(const char *h5_path, const char *json_path, cc_merge_observer observe,
                          cc_error *err)
{
    hid_t f = H5Fopen(h5_path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return cc_h5u_fail(err, "cannot open '%s'", h5_path);
    char where[1200];
    where_of(where, sizeof where, h5_path, "/");
    int64_t n_points = 0;
    cc_model base = {0};
    long long groups = (long long)links_in(f, "/points");
    int rc = need_long(f, where, "points", 0, groups, &n_points, err);
    if (rc == 0 && (!(base.name = need_string(f, where, "model_name", err)) ||
                    !(base.source = need_string(f, where, "model_source", err)) ||
                    !(base.sets = need_string(f, where, "model_sets", err))))
        rc = -1;
    size_t np = rc == 0 ? (size_t)n_points : 0;
    cc_summary_point *pts = calloc(np + 1, sizeof *pts);
    char **sweeps = calloc(np + 1, sizeof *sweeps);
    char *(*vals)[MAX_KEYS] = calloc(np + 1, sizeof *vals);
    char *keys[MAX_KEYS];
    size_t n_keys = 0;
    if (!pts || !sweeps || !vals) rc = cc_error_set(err, "out of memory");
    for (size_t p = 0; rc == 0 && p < np; p++) {
        char path[64], pw[1200];
        snprintf(path, sizeof path, "/points/%06zu", p);
        where_of(pw, sizeof pw, h5_path, path);
        point_attrs pa = {0};
        rc = read_point(f, h5_path, (int64_t)p, &pa, err);
        sweeps[p] = pa.sweep;
        char *k[MAX_KEYS];
        long nk = rc == 0 ? split_sweep(sweeps[p], k, vals[p], MAX_KEYS) : 0;
        if (rc == 0 && nk < 0)
            rc = cc_error_set(err, "%s: attribute 'sweep' has more than %d keys", pw, MAX_KEYS);
        if (rc == 0 && p == 0) {
            n_keys = (size_t)nk;
            memcpy(keys, k, (size_t)nk * sizeof *k);
        } else if (rc == 0 && (size_t)nk != n_keys) {
            rc = cc_error_set(err, "%s: attribute 'sweep' has %ld keys where %zu were expected", pw,
                              nk, n_keys);
        }
        char sg[80];
        snprintf(sg, sizeof sg, "%s/samples", path);
        if (rc == 0 && links_in(f, sg) < (hsize_t)pa.samples)
            rc = cc_error_set(err, "%s: attribute 'samples' is %lld but %s holds fewer groups", pw,
                              (long long)pa.samples, sg);
        size_t ns = rc == 0 ? (size_t)pa.samples : 0;
        cc_sample_summary *ss = calloc(ns + 1, sizeof *ss);
        if (!ss && rc == 0) rc = cc_error_set(err, "out of memory");
        pts[p] = (cc_summary_point){.point = (long)p,
                                    .values = (const char *const *)vals[p],
                                    .seed = pa.seed,
                                    .samples_total = (long)ns,
                                    .samples = ss,
                                    .n_samples = ns};
        for (size_t s = 0; rc == 0 && s < ns; s++) {
            char sp[96], sw[1300];
            snprintf(sp, sizeof sp, "%s/samples/%06zu", path, s);
            where_of(sw, sizeof sw, h5_path, sp);
            hid_t g = H5Gopen2(f, sp, H5P_DEFAULT);
            if (g < 0) {
                rc = cc_h5u_fail(err, "%s: no such group", sw);
                break;
            }
            rc = read_sample(g, sw, (long)s, &ss[s], err);
            H5Gclose(g);
        }
    }
    H5Fclose(f);
    cc_summary_observables obs = {.note = "not computed"};
    double **values = rc == 0 && observe ? calloc(np + 1, sizeof *values) : NULL;
    if (values) observe(h5_path, np, values, &obs);
    for (size_t p = 0; values && p < np; p++)
        pts[p].observables = values[p];
    if (rc == 0)
        rc = cc_summary_write_sweep_observed(json_path, &base, NAN, (const char *const *)keys,
                                             n_keys, pts, np, 0, 0, observe ? &obs : NULL, err);
    for (size_t p = 0; values && p < np; p++)
        free(values[p]);
    free(values);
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

/* The output and summary differ from each other and from every shard,
 * compared by device and inode (so ./a.h5, a.h5 and a link to it are one). */
static int distinct_paths(const char *out, const char *summary, const shard *sh, size_t n,
                          cc_error *err)
{
    cc_named_path *paths = calloc(n + 2, sizeof *paths);
    if (!paths) return cc_error_set(err, "out of memory");
    paths[0] = (cc_named_path){"output", out, 1};
    paths[1] = (cc_named_path){"summary", summary, 1};
    for (size_t i = 0; i < n; i++)
        paths[i + 2] = (cc_named_path){"shard", sh[i].path, 0};
    int rc = cc_paths_distinct(paths, n + 2, err);
    free(paths);
    return rc;
}

int cc_merge(const char *out_path, const char *summary, const char *const *shard_paths, size_t n,
             cc_error *err)
{
    return cc_merge_observed(out_path, summary, shard_paths, n, NULL, err);
}

int cc_merge_observed(const char *out_path, const char *summary, const char *const *shard_paths,
                      size_t n, cc_merge_observer observe, cc_error *err)
{
    shard *sh = calloc(n + 1, sizeof *sh);
    if (!sh) return cc_error_set(err, "out of memory");
    for (size_t i = 0; i < n; i++)
        sh[i] = (shard){.path = shard_paths[i], .file = H5I_INVALID_HID};
    int rc = distinct_paths(out_path, summary, sh, n, err) != 0 ? CC_MERGE_BAD_SHARDS : 0;
    if (rc == 0) {
        cc_h5u_quiet();
        rc = merge(out_path, summary, sh, n, observe, err);
    }
    for (size_t i = 0; i < n; i++)
        shard_free(&sh[i]);
    free(sh);
    return rc;
}
