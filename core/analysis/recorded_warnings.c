/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The warnings of a recorded run (recorded_warnings.h). */
#include "recorded_warnings.h"

#include <string.h>

#include "model_schema.h"
#include "model_warnings.h"
#include "plugin_registry.h"

void cc_recorded_params(const cc_h5r *r, cc_params *params)
{
    memset(params, 0, sizeof *params);
    params->size = sizeof *params;
    const cc_block *pb = cc_model_block("params");
    for (size_t i = 0; pb && i < pb->n_fields; i++) {
        const cc_field *f = &pb->fields[i];
        double v = f->default_value;
        cc_h5r_param(r, f->name, &v);
        cc_field_store(f, params, v);
    }
}

int cc_recorded_warnings(const cc_h5r *r, const char *source, cc_diag *d)
{
    const cc_h5r_info *in = cc_h5r_get_info(r);
    cc_model m;
    memset(&m, 0, sizeof m);
    m.source = (char *)source;
    cc_recorded_params(r, &m.params);
    m.n_cells = in->n_cells;
    m.dt = in->dt;
    m.steps = in->steps;
    m.record_every = in->record_every;
    m.probability = in->exact_probability ? CC_PROBABILITY_EXACT : CC_PROBABILITY_LINEAR;
    m.integrator = in->midstep ? CC_INTEGRATOR_MIDSTEP : CC_INTEGRATOR_HELD;
    /* the plugins whose kind the warnings ask about (no places: their own
     * warnings are not made again), by name only: a path the file names is
     * never opened */
    cc_plugin_registry *reg = cc_registry_new(NULL);
    const struct {
        cc_kind kind;
        const char *name;
    } named[] = {{CC_KIND_CIL, in->cil}, {CC_KIND_DIVISION, in->division}};
    for (size_t i = 0; reg && i < sizeof named / sizeof named[0]; i++)
        if (named[i].name[0] && !strchr(named[i].name, '/'))
            m.mechanism[named[i].kind].descriptor =
                cc_registry_find(reg, named[i].kind, named[i].name, NULL, NULL);
    int n = cc_model_warnings(&m, d);
    cc_registry_free(reg);
    return n;
}
