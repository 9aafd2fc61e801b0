/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The outputs of a run (core/run/run_outputs.h). */
#include "run_outputs.h"

#include "paths.h"
#include "summary_json.h"
#include "temp_file.h"

int cc_run_check_outputs(const cc_run_options *o, cc_error *err)
{
    if (o->output_path && cc_temp_check_writable("output", o->output_path, err) != 0) return -1;
    if (o->summary_path && cc_temp_check_writable("summary", o->summary_path, err) != 0) return -1;
    if (o->checkpoint_every > 0) {
        if (o->threads > 1 && o->samples > 1)
            return cc_error_set(err,
                                "--checkpoint-every runs one sample at a time; drop "
                                "--threads %d (or give --threads 1)",
                                o->threads);
        if (!o->checkpoint_path)
            return cc_error_set(err, "--checkpoint-every needs a checkpoint path");
        if (cc_temp_check_writable("checkpoint", o->checkpoint_path, err) != 0) return -1;
    }
    cc_named_path paths[4 + CC_KIND_COUNT] = {
        {"output", o->output_path, 1},
        {"summary", o->summary_path, 1},
        {"checkpoint", o->checkpoint_every > 0 ? o->checkpoint_path : NULL, 1},
        {"model file", o->model_path, 0},
    };
    for (int k = 0; k < CC_KIND_COUNT; k++)
        paths[4 + k] = (cc_named_path){"plugin file", o->plugin_paths[k], 0};
    return cc_paths_distinct(paths, sizeof paths / sizeof paths[0], err);
}

void cc_run_abandon(cc_h5 *h5, cc_error *err)
{
    if (!h5) return;
    if (cc_h5_failed(h5)) {
        cc_error inner = *err;
        cc_error_set(err, "writing '%s' failed, no output was left: %s", cc_h5_path(h5),
                     inner.message);
    }
    cc_h5_abort(h5);
}

int cc_run_finish(const cc_model *m, const cc_run_options *o, cc_h5 *h5,
                  const cc_sample_summary *samples, size_t n, int signal, double wall,
                  cc_error *err)
{
    if (h5) {
        int rc;
        if (signal)
            rc = cc_h5_commit_interrupted(h5, signal, samples, n, err);
        else
            rc = cc_h5_commit(h5, err);
        if (rc != 0) return -1;
    }
    if (o->summary_path &&
        cc_summary_write_run(o->summary_path, m, o->seed, wall, samples, n, signal, err) != 0)
        return -1;
    return 0;
}
