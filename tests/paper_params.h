/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The paper's Table 1 (models/MODEL.md §9) as the model parameters plugins
 * are created with, for the plugin tests. */
#ifndef CC_TEST_PAPER_PARAMS_H
#define CC_TEST_PAPER_PARAMS_H

#include "model_schema.h"

/* The params: defaults of the model schema, which are Table 1. */
static inline cc_params cc_test_paper_params(void)
{
    return cc_model_default_params();
}

#endif
