/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The paper's Table 1 (models/MODEL.md §9) as the model parameters plugins
 * are created with, for the plugin tests. */
#ifndef CC_TEST_PAPER_PARAMS_H
#define CC_TEST_PAPER_PARAMS_H

#include "cellclutch/params.h"

static inline cc_params cc_test_paper_params(void)
{
    return (cc_params){.size = sizeof(cc_params),
                       .L0 = 5,
                       .v_f = 5,
                       .r_contr = 0.2,
                       .T_s = 10,
                       .F_hs = 1.5,
                       .l0 = 5,
                       .k_cc = 1,
                       .k = 1,
                       .K = 10,
                       .F_d = 0.75,
                       .N_back = 8,
                       .N_front = 10};
}

#endif
