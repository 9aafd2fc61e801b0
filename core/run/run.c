/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The run (core/run/run.h): the one place that chooses between a plain and
 * a checkpointed run. */
#include "run.h"

#include "checkpoint.h"

int cc_run(const cc_model *m, const cc_run_options *o, cc_run_result *result, cc_error *err)
{
    *result = (cc_run_result){0};
    if (o->checkpoint_every > 0) {
        cc_checkpoint_options co = {.every = o->checkpoint_every,
                                    .path = o->checkpoint_path,
                                    .sets = o->sets,
                                    .n_sets = o->n_sets};
        return cc_checkpoint_run(m, o, &co, result, err);
    }
    return cc_run_plain(m, o, result, err);
}
