/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Whole-file comparisons for the tests: two HDF5 files with the same groups,
 * datasets (types, shapes, values) and attributes, and two summary JSON
 * files that are the same but for their wall_seconds line. */
#ifndef CC_H5_COMPARE_H
#define CC_H5_COMPARE_H

#include <check.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <hdf5.h>

#include "test_util.h"

/* What differed, for the failure message. */
static char difference[1024];

static inline int differ(const char *fmt, const char *a, const char *b)
{
    if (!difference[0]) snprintf(difference, sizeof difference, fmt, a, b);
    return 1;
}

/* Raw bytes of an attribute or dataset in its own type; strings of
 * variable length are compared as text. */
static inline int same_values(hid_t type, hid_t space, void *va, void *vb, size_t bytes)
{
    if (H5Tis_variable_str(type) > 0) {
        hssize_t n = H5Sget_simple_extent_npoints(space);
        for (hssize_t i = 0; i < n; i++) {
            const char *x = ((char **)va)[i], *y = ((char **)vb)[i];
            if (strcmp(x ? x : "", y ? y : "") != 0) return 0;
        }
        return 1;
    }
    return memcmp(va, vb, bytes) == 0;
}

static inline int compare_attrs(hid_t a, hid_t b, const char *where)
{
    H5O_info_t ia, ib;
    H5Oget_info2(a, &ia, H5O_INFO_NUM_ATTRS);
    H5Oget_info2(b, &ib, H5O_INFO_NUM_ATTRS);
    if (ia.num_attrs != ib.num_attrs)
        return differ("%s: number of attributes differs%s", where, "");
    for (hsize_t i = 0; i < ia.num_attrs; i++) {
        char name[256];
        H5Aget_name_by_idx(a, ".", H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name, H5P_DEFAULT);
        if (H5Aexists(b, name) <= 0) return differ("%s: attribute %s missing", where, name);
        hid_t xa = H5Aopen(a, name, H5P_DEFAULT), xb = H5Aopen(b, name, H5P_DEFAULT);
        hid_t ta = H5Aget_type(xa), tb = H5Aget_type(xb);
        hid_t sa = H5Aget_space(xa);
        int same_type = H5Tequal(ta, tb) > 0;
        size_t bytes = (size_t)H5Sget_simple_extent_npoints(sa) * H5Tget_size(ta);
        void *va = calloc(1, bytes + 1), *vb = calloc(1, bytes + 1);
        int same = same_type && H5Aread(xa, ta, va) >= 0 && H5Aread(xb, ta, vb) >= 0 &&
                   same_values(ta, sa, va, vb, bytes);
        if (H5Tis_variable_str(ta) > 0 && same_type) {
            H5Dvlen_reclaim(ta, sa, H5P_DEFAULT, va);
            H5Dvlen_reclaim(ta, sa, H5P_DEFAULT, vb);
        }
        free(va);
        free(vb);
        H5Sclose(sa);
        H5Tclose(ta);
        H5Tclose(tb);
        H5Aclose(xa);
        H5Aclose(xb);
        if (!same) return differ("%s: attribute %s differs", where, name);
    }
    return 0;
}

static inline int compare_dataset(hid_t a, hid_t b, const char *where)
{
    hid_t ta = H5Dget_type(a), tb = H5Dget_type(b);
    hid_t sa = H5Dget_space(a), sb = H5Dget_space(b);
    int rc = 0;
    if (H5Tequal(ta, tb) <= 0) rc = differ("%s: type differs%s", where, "");
    hssize_t na = H5Sget_simple_extent_npoints(sa), nb = H5Sget_simple_extent_npoints(sb);
    if (!rc && na != nb) rc = differ("%s: shape differs%s", where, "");
    if (!rc && na > 0) {
        size_t bytes = (size_t)na * H5Tget_size(ta);
        void *va = malloc(bytes), *vb = malloc(bytes);
        if (H5Dread(a, ta, H5S_ALL, H5S_ALL, H5P_DEFAULT, va) < 0 ||
            H5Dread(b, ta, H5S_ALL, H5S_ALL, H5P_DEFAULT, vb) < 0 || memcmp(va, vb, bytes) != 0)
            rc = differ("%s: values differ%s", where, "");
        free(va);
        free(vb);
    }
    if (!rc) rc = compare_attrs(a, b, where);
    H5Sclose(sa);
    H5Sclose(sb);
    H5Tclose(ta);
    H5Tclose(tb);
    return rc;
}

static inline int compare_group(hid_t a, hid_t b, const char *where)
{
    if (compare_attrs(a, b, where)) return 1;
    H5G_info_t ia, ib;
    H5Gget_info(a, &ia);
    H5Gget_info(b, &ib);
    if (ia.nlinks != ib.nlinks) return differ("%s: number of members differs%s", where, "");
    for (hsize_t i = 0; i < ia.nlinks; i++) {
        char name[256], path[512];
        H5Lget_name_by_idx(a, ".", H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name, H5P_DEFAULT);
        snprintf(path, sizeof path, "%s/%s", where, name);
        if (H5Lexists(b, name, H5P_DEFAULT) <= 0) return differ("%s missing%s", path, "");
        H5O_info_t oa, ob;
        H5Oget_info_by_name2(a, name, &oa, H5O_INFO_BASIC, H5P_DEFAULT);
        H5Oget_info_by_name2(b, name, &ob, H5O_INFO_BASIC, H5P_DEFAULT);
        if (oa.type != ob.type) return differ("%s: object type differs%s", path, "");
        int rc;
        if (oa.type == H5O_TYPE_GROUP) {
            hid_t ga = H5Gopen2(a, name, H5P_DEFAULT), gb = H5Gopen2(b, name, H5P_DEFAULT);
            rc = compare_group(ga, gb, path);
            H5Gclose(ga);
            H5Gclose(gb);
        } else {
            hid_t da = H5Dopen2(a, name, H5P_DEFAULT), db = H5Dopen2(b, name, H5P_DEFAULT);
            rc = compare_dataset(da, db, path);
            H5Dclose(da);
            H5Dclose(db);
        }
        if (rc) return 1;
    }
    return 0;
}

/* 1 when every group, dataset and attribute of the two files is the same. */
static inline int same_h5(const char *pa, const char *pb)
{
    difference[0] = '\0';
    hid_t a = H5Fopen(pa, H5F_ACC_RDONLY, H5P_DEFAULT);
    hid_t b = H5Fopen(pb, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (a < 0 || b < 0) {
        differ("cannot open %s or %s", pa, pb);
        return 0;
    }
    int d = compare_group(a, b, "");
    H5Fclose(a);
    H5Fclose(b);
    return !d;
}

/* The file's text without the line holding "wall_seconds". */
static inline char *without_wall(const char *path)
{
    char *s = cc_test_slurp(path);
    char *w = strstr(s, "\"wall_seconds\"");
    ck_assert_ptr_nonnull(w);
    char *line = w;
    while (line > s && line[-1] != '\n')
        line--;
    char *end = strchr(w, '\n');
    memmove(line, end + 1, strlen(end + 1) + 1);
    return s;
}

static inline void assert_same_summary(const char *a, const char *b)
{
    char *x = without_wall(a), *y = without_wall(b);
    ck_assert_msg(strcmp(x, y) == 0, "%s and %s differ beyond wall_seconds", a, b);
    free(x);
    free(y);
}

#endif
