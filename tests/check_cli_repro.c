/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Reproducibility through the command line: `cellclutch run` twice with the
 * same seed writes HDF5 files whose every dataset and attribute are equal
 * (the files themselves differ in HDF5's object timestamps, so they are
 * compared object by object through the HDF5 C API); another seed gives
 * different data, which shows the comparison can fail. */
#include <hdf5.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "test_util.h"

#define MODEL CC_SOURCE_DIR "/models/two_cells_head_on.yaml"

typedef struct compare {
    hid_t other;     /* the file compared against */
    long objects;    /* datasets and attributes compared */
    char diff[1024]; /* the first difference, "" when none */
} compare;

static void differ(compare *c, const char *fmt, const char *name)
{
    if (!c->diff[0]) snprintf(c->diff, sizeof c->diff, fmt, name);
}

/* Read everything of a dataset (is_attr 0) or attribute (1) into a buffer of
 * its native type; VL strings are compared as strings. Returns 1 when a and
 * b hold the same type, shape and values. */
static int same_values(hid_t a, hid_t b, int is_attr)
{
    hid_t ta = is_attr ? H5Aget_type(a) : H5Dget_type(a);
    hid_t tb = is_attr ? H5Aget_type(b) : H5Dget_type(b);
    hid_t sa = is_attr ? H5Aget_space(a) : H5Dget_space(a);
    hid_t sb = is_attr ? H5Aget_space(b) : H5Dget_space(b);
    int same = H5Tequal(ta, tb) > 0 && H5Sextent_equal(sa, sb) > 0;
    hid_t native = H5Tget_native_type(ta, H5T_DIR_DEFAULT);
    hssize_t n = H5Sget_simple_extent_npoints(sa);
    int vlstr = H5Tis_variable_str(native) > 0;
    size_t size = vlstr ? sizeof(char *) : H5Tget_size(native);
    if (same && n > 0) {
        void *va = calloc((size_t)n, size), *vb = calloc((size_t)n, size);
        ck_assert_ptr_nonnull(va);
        ck_assert_ptr_nonnull(vb);
        herr_t ra = is_attr ? H5Aread(a, native, va)
                            : H5Dread(a, native, H5S_ALL, H5S_ALL, H5P_DEFAULT, va);
        herr_t rb = is_attr ? H5Aread(b, native, vb)
                            : H5Dread(b, native, H5S_ALL, H5S_ALL, H5P_DEFAULT, vb);
        ck_assert_int_ge(ra, 0);
        ck_assert_int_ge(rb, 0);
        if (vlstr) {
            for (hssize_t i = 0; i < n && same; i++) {
                const char *x = ((char **)va)[i], *y = ((char **)vb)[i];
                same = (x == NULL) == (y == NULL) && (!x || strcmp(x, y) == 0);
            }
            H5Dvlen_reclaim(native, sa, H5P_DEFAULT, va);
            H5Dvlen_reclaim(native, sb, H5P_DEFAULT, vb);
        } else {
            same = memcmp(va, vb, (size_t)n * size) == 0;
        }
        free(va);
        free(vb);
    }
    H5Tclose(native);
    H5Sclose(sa);
    H5Sclose(sb);
    H5Tclose(ta);
    H5Tclose(tb);
    return same;
}

typedef struct attr_ctx {
    compare *c;
    hid_t other_obj;
    const char *path;
} attr_ctx;

static herr_t compare_attr(hid_t obj, const char *name, const H5A_info_t *info, void *data)
{
    (void)info;
    attr_ctx *ac = data;
    char where[512];
    snprintf(where, sizeof where, "%s@%s", ac->path, name);
    if (H5Aexists(ac->other_obj, name) <= 0) {
        differ(ac->c, "attribute %s is missing in the second file", where);
        return 0;
    }
    hid_t a = H5Aopen(obj, name, H5P_DEFAULT), b = H5Aopen(ac->other_obj, name, H5P_DEFAULT);
    if (!same_values(a, b, 1)) differ(ac->c, "attribute %s differs", where);
    ac->c->objects++;
    H5Aclose(a);
    H5Aclose(b);
    return 0;
}

static void compare_attrs(compare *c, hid_t a, hid_t b, const char *path)
{
    H5O_info_t ia, ib;
    H5Oget_info(a, &ia);
    H5Oget_info(b, &ib);
    if (ia.num_attrs != ib.num_attrs) differ(c, "%s has another number of attributes", path);
    attr_ctx ac = {c, b, path};
    H5Aiterate2(a, H5_INDEX_NAME, H5_ITER_INC, NULL, compare_attr, &ac);
}

static herr_t compare_object(hid_t file, const char *name, const H5O_info_t *info, void *data)
{
    compare *c = data;
    if (H5Oexists_by_name(c->other, name, H5P_DEFAULT) <= 0) {
        differ(c, "%s is missing in the second file", name);
        return 0;
    }
    hid_t a = H5Oopen(file, name, H5P_DEFAULT), b = H5Oopen(c->other, name, H5P_DEFAULT);
    if (info->type == H5O_TYPE_DATASET) {
        if (!same_values(a, b, 0)) differ(c, "dataset %s differs", name);
        c->objects++;
    }
    compare_attrs(c, a, b, name);
    H5Oclose(a);
    H5Oclose(b);
    return 0;
}

/* Compare every object of a with b and b's object count with a's. */
static void compare_files(const char *path_a, const char *path_b, compare *c)
{
    hid_t a = H5Fopen(path_a, H5F_ACC_RDONLY, H5P_DEFAULT);
    hid_t b = H5Fopen(path_b, H5F_ACC_RDONLY, H5P_DEFAULT);
    ck_assert_int_ge(a, 0);
    ck_assert_int_ge(b, 0);
    memset(c, 0, sizeof *c);
    c->other = b;
    H5Ovisit(a, H5_INDEX_NAME, H5_ITER_INC, compare_object, c);
    compare back = {.other = a};
    H5Ovisit(b, H5_INDEX_NAME, H5_ITER_INC, compare_object, &back);
    if (back.diff[0] && !c->diff[0])
        snprintf(c->diff, sizeof c->diff, "reverse: %.900s", back.diff);
    H5Fclose(a);
    H5Fclose(b);
}

static void run_model(const char *dir, const char *name, int seed)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd,
             "'%s' run '%s' --set run.steps=300 --set output.every=3 --seed %d -o '%s/%s' -q",
             CC_EXE, MODEL, seed, dir, name);
    ck_assert_msg(system(cmd) == 0, "failed: %s", cmd);
}

START_TEST(test_same_seed_same_data)
{
    char dir[] = "/tmp/check_cli_repro_XXXXXX";
    ck_assert_ptr_nonnull(mkdtemp(dir));
    run_model(dir, "a.h5", 5);
    sleep(1); /* so that HDF5's object timestamps differ */
    run_model(dir, "b.h5", 5);
    run_model(dir, "c.h5", 6);
    char a[256], b[256], cpath[256];
    snprintf(a, sizeof a, "%s/a.h5", dir);
    snprintf(b, sizeof b, "%s/b.h5", dir);
    snprintf(cpath, sizeof cpath, "%s/c.h5", dir);

    compare c;
    compare_files(a, b, &c);
    ck_assert_msg(c.diff[0] == '\0', "same seed: %s", c.diff);
    ck_assert_int_gt(c.objects, 20); /* the per-step, per-cell and event data at least */

    compare_files(a, cpath, &c);
    ck_assert_msg(c.diff[0] != '\0', "seeds 5 and 6 gave the same data");

    remove(a);
    remove(b);
    remove(cpath);
    rmdir(dir);
}
END_TEST

static Suite *cli_repro_suite(void)
{
    Suite *s = suite_create("cli_repro");
    TCase *tc = tcase_create("hdf5");
    tcase_add_test(tc, test_same_seed_same_data);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(cli_repro_suite)
