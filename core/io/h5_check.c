/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Checked attribute reads (h5_check.h). */
#include "h5_check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "h5_util.h"

const char *cc_h5c_class_name(H5T_class_t c)
{
    switch (c) {
    case H5T_INTEGER:
        return "an integer";
    case H5T_FLOAT:
        return "a floating-point number";
    case H5T_STRING:
        return "a string";
    case H5T_COMPOUND:
        return "a compound";
    case H5T_ARRAY:
        return "an array type";
    case H5T_VLEN:
        return "a variable-length sequence";
    case H5T_ENUM:
        return "an enumeration";
    case H5T_REFERENCE:
        return "a reference";
    case H5T_OPAQUE:
        return "opaque data";
    case H5T_BITFIELD:
        return "a bit field";
    case H5T_TIME:
        return "a time";
    default:
        return "an unknown type";
    }
}

int cc_h5c_missing(cc_error *err, const char *where, const char *name, const char *what)
{
    return cc_error_set(err, "%s: no attribute '%s' (expected %s)", where, name, what);
}

/* Open attribute `name` of loc, which must hold one value of type class
 * `want` (or `also`); *a and *cls on success. 1 when absent. */
static int open_single(hid_t loc, const char *where, const char *name, H5T_class_t want,
                       H5T_class_t also, const char *expected, hid_t *a, H5T_class_t *cls,
                       cc_error *err)
{
    htri_t e = H5Aexists(loc, name);
    if (e < 0) return cc_h5u_fail(err, "%s: cannot look up attribute '%s'", where, name);
    if (e == 0) return 1;
    *a = H5Aopen(loc, name, H5P_DEFAULT);
    if (*a < 0) return cc_h5u_fail(err, "%s: cannot open attribute '%s'", where, name);
    hid_t sp = H5Aget_space(*a);
    hssize_t n = sp >= 0 ? H5Sget_simple_extent_npoints(sp) : -1;
    H5S_class_t sc = sp >= 0 ? H5Sget_simple_extent_type(sp) : H5S_NO_CLASS;
    if (sp >= 0) H5Sclose(sp);
    hid_t t = H5Aget_type(*a);
    *cls = t >= 0 ? H5Tget_class(t) : H5T_NO_CLASS;
    if (t >= 0) H5Tclose(t);
    if (n != 1 || sc == H5S_NULL) {
        H5Aclose(*a);
        return cc_error_set(err, "%s: attribute '%s' holds %lld values where %s was expected",
                            where, name, (long long)(sc == H5S_NULL ? 0 : n), expected);
    }
    if (*cls != want && *cls != also) {
        H5Aclose(*a);
        return cc_error_set(err, "%s: attribute '%s' is %s where %s was expected", where, name,
                            cc_h5c_class_name(*cls), expected);
    }
    return 0;
}

static int read_as(hid_t a, hid_t mem, void *out, const char *where, const char *name,
                   cc_error *err)
{
    herr_t rc = H5Aread(a, mem, out);
    H5Aclose(a);
    return rc < 0 ? cc_h5u_fail(err, "%s: cannot read attribute '%s'", where, name) : 0;
}

int cc_h5c_real(hid_t loc, const char *where, const char *name, int finite, double *value,
                cc_error *err)
{
    const char *what = finite ? "one finite number" : "one number";
    hid_t a;
    H5T_class_t cls;
    int rc = open_single(loc, where, name, H5T_FLOAT, H5T_INTEGER, what, &a, &cls, err);
    if (rc != 0) return rc;
    double v = 0;
    if (read_as(a, H5T_NATIVE_DOUBLE, &v, where, name, err) != 0) return -1;
    if (finite && !isfinite(v))
        return cc_error_set(err, "%s: attribute '%s' is %g where %s was expected", where, name, v,
                            what);
    *value = v;
    return 0;
}

int cc_h5c_long(hid_t loc, const char *where, const char *name, long long lo, long long hi,
                long long *value, cc_error *err)
{
    char what[96];
    snprintf(what, sizeof what, "one whole number from %lld to %lld", lo, hi);
    hid_t a;
    H5T_class_t cls;
    int rc = open_single(loc, where, name, H5T_INTEGER, H5T_FLOAT, what, &a, &cls, err);
    if (rc != 0) return rc;
    long long v = 0;
    if (cls == H5T_FLOAT) {
        double d = 0;
        if (read_as(a, H5T_NATIVE_DOUBLE, &d, where, name, err) != 0) return -1;
        if (!(d >= (double)lo && d <= (double)hi && d == floor(d)))
            return cc_error_set(err, "%s: attribute '%s' is %g where %s was expected", where, name,
                                d, what);
        v = (long long)d;
    } else {
        int64_t i = 0;
        hid_t t = H5Aget_type(a);
        H5T_sign_t sign = t >= 0 ? H5Tget_sign(t) : H5T_SGN_ERROR;
        size_t size = t >= 0 ? H5Tget_size(t) : 0;
        if (t >= 0) H5Tclose(t);
        if (sign == H5T_SGN_NONE && size >= 8) { /* above INT64_MAX saturates: read unsigned */
            uint64_t u = 0;
            if (read_as(a, H5T_NATIVE_UINT64, &u, where, name, err) != 0) return -1;
            if (u > (uint64_t)INT64_MAX)
                return cc_error_set(err, "%s: attribute '%s' is %llu where %s was expected", where,
                                    name, (unsigned long long)u, what);
            i = (int64_t)u;
        } else if (read_as(a, H5T_NATIVE_INT64, &i, where, name, err) != 0) {
            return -1;
        }
        if (i < lo || i > hi)
            return cc_error_set(err, "%s: attribute '%s' is %lld where %s was expected", where,
                                name, (long long)i, what);
        v = i;
    }
    *value = v;
    return 0;
}

int cc_h5c_u64(hid_t loc, const char *where, const char *name, uint64_t *value, cc_error *err)
{
    const char *what = "one unsigned integer";
    hid_t a;
    H5T_class_t cls;
    int rc = open_single(loc, where, name, H5T_INTEGER, H5T_INTEGER, what, &a, &cls, err);
    if (rc != 0) return rc;
    hid_t t = H5Aget_type(a);
    H5T_sign_t sign = t >= 0 ? H5Tget_sign(t) : H5T_SGN_ERROR;
    if (t >= 0) H5Tclose(t);
    if (sign == H5T_SGN_NONE) return read_as(a, H5T_NATIVE_UINT64, value, where, name, err);
    int64_t i = 0;
    if (read_as(a, H5T_NATIVE_INT64, &i, where, name, err) != 0) return -1;
    if (i < 0)
        return cc_error_set(err, "%s: attribute '%s' is %lld where %s was expected", where, name,
                            (long long)i, what);
    *value = (uint64_t)i;
    return 0;
}

/* Read an open string attribute a into a malloc'd, NUL-terminated copy. */
static char *read_text(hid_t a, const char *where, const char *name, cc_error *err)
{
    hid_t t = H5Aget_type(a);
    if (t < 0) {
        cc_h5u_fail(err, "%s: cannot read the type of attribute '%s'", where, name);
        return NULL;
    }
    char *out = NULL;
    if (H5Tis_variable_str(t) > 0) {
        hid_t mt = H5Tcopy(H5T_C_S1);
        char *s = NULL;
        if (mt >= 0 && H5Tset_size(mt, H5T_VARIABLE) >= 0 && H5Tset_cset(mt, H5Tget_cset(t)) >= 0 &&
            H5Aread(a, mt, &s) >= 0) {
            out = strdup(s ? s : "");
            if (!out) cc_error_set(err, "%s: attribute '%s': out of memory", where, name);
        } else {
            cc_h5u_fail(err, "%s: cannot read string attribute '%s'", where, name);
        }
        if (s) H5free_memory(s);
        if (mt >= 0) H5Tclose(mt);
    } else {
        size_t n = H5Tget_size(t);
        if (n == 0 || n > CC_H5C_MAX_STRING) {
            cc_error_set(err, "%s: attribute '%s' is a string of %zu bytes (at most %zu expected)",
                         where, name, n, CC_H5C_MAX_STRING);
        } else if (!(out = calloc(n + 1, 1))) {
            cc_error_set(err, "%s: attribute '%s': out of memory", where, name);
        } else if (H5Aread(a, t, out) < 0) {
            cc_h5u_fail(err, "%s: cannot read string attribute '%s'", where, name);
            free(out);
            out = NULL;
        }
    }
    H5Tclose(t);
    return out;
}

int cc_h5c_text_dup(hid_t loc, const char *where, const char *name, char **value, cc_error *err)
{
    *value = NULL;
    hid_t a;
    H5T_class_t cls;
    int rc = open_single(loc, where, name, H5T_STRING, H5T_STRING, "one string", &a, &cls, err);
    if (rc != 0) return rc;
    char *s = read_text(a, where, name, err);
    H5Aclose(a);
    if (!s) return -1;
    *value = s;
    return 0;
}

int cc_h5c_text(hid_t loc, const char *where, const char *name, char *buf, size_t size,
                cc_error *err)
{
    char *s = NULL;
    int rc = cc_h5c_text_dup(loc, where, name, &s, err);
    if (rc == 0) snprintf(buf, size, "%s", s);
    free(s);
    return rc;
}

/* Whether path (relative to loc) names an object of this file through hard
 * links only: 1 yes, 0 when some part is absent, -1 with err set when a
 * part is a soft, external or user-defined link (an external one would
 * make the reader open a file the attacker names) or an object that also
 * has another name in the file. */
int cc_h5c_hard_path(hid_t loc, const char *path, const char *where, cc_error *err)
{
    char part[256];
    size_t n = strlen(path);
    const char *sep = path[0] == '/' ? "" : "/";
    if (n >= sizeof part) return cc_error_set(err, "%s%s%s: path too long", where, sep, path);
    for (size_t i = 1; i <= n; i++) {
        if (path[i] != '/' && path[i] != '\0') continue;
        memcpy(part, path, i);
        part[i] = '\0';
        if (H5Lexists(loc, part, H5P_DEFAULT) <= 0) return 0;
        H5L_info_t li;
        if (H5Lget_info(loc, part, &li, H5P_DEFAULT) < 0)
            return cc_h5u_fail(err, "%s%s%s: cannot look up", where, sep, part);
        if (li.type != H5L_TYPE_HARD)
            return cc_error_set(err, "%s%s%s: %s where an object of this file was expected", where,
                                sep, part,
                                li.type == H5L_TYPE_SOFT ? "a soft link" : "an external link");
        /* A writer never links one object under two names: a second name
         * would pass one sample (or point) off as two, or make a cycle. */
        H5O_info_t oi;
        if (H5Oget_info_by_name(loc, part, &oi, H5P_DEFAULT) < 0)
            return cc_h5u_fail(err, "%s%s%s: cannot look up", where, sep, part);
        if (oi.rc > 1)
            return cc_error_set(err,
                                "%s%s%s: one object under %u names (hard links) where an object "
                                "of its own was expected",
                                where, sep, part, oi.rc);
    }
    return 1;
}
