/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The services of one sample that its stages share (sample.h): scratch
 * space, the step's events, the check of a plugin's values. Below the
 * stages: the step loop (sim.c) calls the stages, and both call these. */
#include "sample.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "plugin_kinds.h"

int cc_sim_reserve(cc_sim *sim)
{
    size_t cap = sim->st.cap;
    if (cap <= sim->scratch_cap) return 0;
    double **d[] = {&sim->speed,     &sim->g,           &sim->rate,
                    &sim->old_L,     &sim->new_L,       &sim->new_x,
                    &sim->sub_k,     &sim->sub_F_d,     &sim->pair_compression,
                    &sim->pair_rate, &sim->substrate_u, &sim->strain_energy};
    for (size_t i = 0; i < sizeof d / sizeof d[0]; i++) {
        double *q = realloc(*d[i], cap * sizeof(double));
        if (!q) return -1;
        *d[i] = q;
    }
    unsigned char *f = realloc(sim->at_floor, cap);
    if (!f) return -1;
    sim->at_floor = f;
    size_t *pc = realloc(sim->pair_cell, cap * sizeof *pc);
    if (!pc) return -1;
    sim->pair_cell = pc;
    unsigned *ac = realloc(sim->adhesion_changes, cap * sim->st.A * sizeof *ac);
    if (!ac) return -1;
    sim->adhesion_changes = ac;
    int *dn = realloc(sim->detached_now, cap * sizeof *dn);
    if (!dn) return -1;
    sim->detached_now = dn;
    sim->scratch_cap = cap;
    return 0;
}

void cc_sim_event(cc_sim *sim, int kind, long cell, long other, double time)
{
    if (sim->n_events == sim->cap_events) {
        size_t cap = sim->cap_events ? 2 * sim->cap_events : 64;
        cc_event *e = realloc(sim->events, cap * sizeof *e);
        if (!e) return; /* an event lost to memory exhaustion; counts stay right */
        sim->events = e;
        sim->cap_events = cap;
    }
    sim->events[sim->n_events++] =
        (cc_event){.step = sim->step, .time = time, .kind = kind, .cell = cell, .other = other};
}

int cc_sim_check_plugin_values(const cc_sim *sim, cc_kind kind, const char *what,
                               const char *element, const long *ids, const double *v, size_t n,
                               double lo, double hi, int lo_open, cc_error *err)
{
    for (size_t i = 0; i < n; i++) {
        double x = v[i];
        if (isfinite(x) && (lo_open ? x > lo : x >= lo) && x <= hi) continue;
        char range[96], id[48] = "";
        if (isinf(hi))
            snprintf(range, sizeof range, "%s %g", lo_open ? ">" : ">=", lo);
        else
            snprintf(range, sizeof range, "in %s%g, %g]", lo_open ? "(" : "[", lo, hi);
        if (ids) snprintf(id, sizeof id, " (id %ld)", ids[i]);
        const cc_mechanism *m = &sim->model->mechanism[kind];
        return cc_error_set(err,
                            "%s plugin '%s' (%s) returned %s = %g for %s %zu%s at step %ld; "
                            "expected a finite value %s (plugin search path: %s)",
                            cc_kind_name(kind), sim->mech[kind].descriptor->name,
                            m->path ? m->path : "built in", what, x, element, i, id, sim->step,
                            range, cc_plugin_guard_search_path());
    }
    return 0;
}
