/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Shared helpers for the Check tests. */
#ifndef CC_TEST_UTIL_H
#define CC_TEST_UTIL_H

#include <check.h>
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

#endif
