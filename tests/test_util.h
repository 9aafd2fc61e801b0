/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Shared helpers for the Check tests. */
#ifndef CC_TEST_UTIL_H
#define CC_TEST_UTIL_H

#include <check.h>
#include <stdio.h>
#include <stdlib.h>

/* main() for a test file whose suite is made by `make_suite`. */
#define CC_TEST_MAIN(make_suite)                                                                   \
    int main(void)                                                                                 \
    {                                                                                              \
        SRunner *runner = srunner_create(make_suite());                                            \
        srunner_run_all(runner, CK_NORMAL);                                                        \
        int failed = srunner_ntests_failed(runner);                                                \
        srunner_free(runner);                                                                      \
        return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;                                          \
    }

/* Standard error of the mean of n values with the given sum and sum of squares. */
static inline double cc_test_sem(double sum, double sum_sq, long n)
{
    double mean = sum / (double)n;
    double var = (sum_sq - (double)n * mean * mean) / (double)(n - 1);
    return var > 0 ? __builtin_sqrt(var / (double)n) : 0.0;
}

/* The whole file at path, NUL-terminated and malloc'd; the test fails when
 * it cannot be read. */
static inline char *cc_test_slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    ck_assert_msg(f != NULL, "cannot open %s", path);
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = calloc(1, (size_t)n + 1);
    ck_assert_ptr_nonnull(s);
    ck_assert_int_eq(fread(s, 1, (size_t)n, f), (size_t)n);
    fclose(f);
    return s;
}

#endif
