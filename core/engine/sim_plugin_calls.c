/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The plugin calls of one sample, described for the guard before any of
 * them runs (plugin_guard.h, sim.h): who each plugin is and what each call
 * does, so that a crash or an exit inside one can be named from a signal or
 * exit handler without formatting anything there. */
#include <stdio.h>
#include <stdlib.h>

#include "plugin_guard.h"
#include "plugin_kinds.h"
#include "sample.h"

/* Each call: the plugin kind it goes to, the operation's name, and whether
 * it runs inside the step loop (its messages then name the step). */
static const struct {
    cc_kind kind;
    const char *op;
    int in_step;
} call_table[CC_CALL_CREATE] = {
    [CC_CALL_SPEED] = {CC_KIND_SPEED_LOAD, "speed", 1},
    [CC_CALL_HEAD_FACTOR] = {CC_KIND_CIL, "head_factor", 1},
    [CC_CALL_RELOCATION_RATE] = {CC_KIND_CIL, "relocation_rate", 1},
    [CC_CALL_FLIP_RATE] = {CC_KIND_CIL, "flip_rate", 1},
    [CC_CALL_DIVISION_RATE] = {CC_KIND_DIVISION, "rate", 1},
    [CC_CALL_BOUNDARY_INIT] = {CC_KIND_BOUNDARY, "init", 0},
    [CC_CALL_BEGIN_STEP] = {CC_KIND_BOUNDARY, "begin_step", 1},
    [CC_CALL_BOUNDARY_DESCRIBE] = {CC_KIND_BOUNDARY, "describe", 1},
    [CC_CALL_BEGIN_SOLVE] = {CC_KIND_BOUNDARY, "begin_solve", 1},
    [CC_CALL_ASSEMBLE] = {CC_KIND_BOUNDARY, "assemble", 1},
    [CC_CALL_CHECK_SOLUTION] = {CC_KIND_BOUNDARY, "check_solution", 1},
    [CC_CALL_END_FORCES] = {CC_KIND_BOUNDARY, "end_forces", 1},
    [CC_CALL_EVALUATE_INITIAL] = {CC_KIND_SUBSTRATE, "evaluate (the initial state)", 0},
    [CC_CALL_EVALUATE] = {CC_KIND_SUBSTRATE, "evaluate", 1},
    [CC_CALL_EVALUATE_DAUGHTER] = {CC_KIND_SUBSTRATE, "evaluate (a daughter's midpoint)", 1},
    [CC_CALL_LAYER_STIFFNESS] = {CC_KIND_SUBSTRATE, "layer_stiffness", 1},
    [CC_CALL_LAYER_DISPLACEMENT] = {CC_KIND_SUBSTRATE, "layer_displacement", 1},
};

int cc_sim_prepare_plugin_calls(cc_sim *sim)
{
    cc_plugin_guard_prepare();
    cc_plugin_guard_exit_first();
    for (int k = 0; k < CC_KIND_COUNT; k++) {
        const cc_mechanism *m = &sim->model->mechanism[k];
        const char *name = m->descriptor && m->descriptor->name ? m->descriptor->name : "?";
        const char *path = m->path ? m->path : "built in";
        const char *kn = cc_kind_name((cc_kind)k);
        int n = snprintf(NULL, 0, "the %s plugin '%s' (%s)", kn, name, path);
        if (n < 0 || !(sim->plugin_who[k] = malloc((size_t)n + 1))) return -1;
        snprintf(sim->plugin_who[k], (size_t)n + 1, "the %s plugin '%s' (%s)", kn, name, path);
        sim->call[CC_CALL_CREATE + k] =
            (cc_plugin_phase){.who = sim->plugin_who[k], .op = "create", .sample = sim->sample};
        sim->call[CC_CALL_DESTROY + k] =
            (cc_plugin_phase){.who = sim->plugin_who[k], .op = "destroy", .sample = sim->sample};
    }
    for (int c = 0; c < CC_CALL_CREATE; c++)
        sim->call[c] = (cc_plugin_phase){.who = sim->plugin_who[call_table[c].kind],
                                         .op = call_table[c].op,
                                         .step = call_table[c].in_step ? &sim->step : NULL,
                                         .sample = sim->sample};
    return 0;
}

void cc_sim_free_plugin_calls(cc_sim *sim)
{
    for (int k = 0; k < CC_KIND_COUNT; k++) {
        free(sim->plugin_who[k]);
        sim->plugin_who[k] = NULL;
    }
}
