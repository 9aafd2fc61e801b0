/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One sample: creation of the initial state and plugin instances, the run
 * plan, and the step loop (models/MODEL.md §6). */
#include "sim.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plugin_kinds.h"
#include "rng.h"
#include "stages.h"

static void host_log(void *context, int level, const char *message)
{
    const cc_sim *sim = context;
    (void)sim;
    fprintf(stderr, "cellclutch: %s: %s\n", level >= CC_LOG_WARNING ? "warning" : "note", message);
}

static int create_instances(cc_sim *sim, cc_error *err)
{
    const cc_model *m = sim->model;
    for (int k = 0; k < CC_KIND_COUNT; k++) {
        const cc_mechanism *mech = &m->mechanism[k];
        const cc_plugin_descriptor *d = mech->descriptor;
        if (!d) return cc_error_set(err, "no %s plugin in the model", cc_kind_name((cc_kind)k));
        sim->mech[k].descriptor = d;
        if (d->create) {
            cc_error perr = {{0}};
            void *inst = NULL;
            cc_plugin_enter(&sim->call[CC_CALL_CREATE + k]);
            int status = d->create(mech->config, &m->params, &sim->host, &inst, &perr);
            cc_plugin_leave();
            if (status != 0)
                return cc_error_set(err,
                                    "%s plugin '%s' (%s): create failed: %s (plugin search path: "
                                    "%s)",
                                    cc_kind_name((cc_kind)k), d->name, mech->path ? mech->path : "",
                                    perr.message[0] ? perr.message : "no reason given",
                                    cc_plugin_guard_search_path());
            sim->mech[k].instance = inst;
            sim->mech[k].created = 1;
        } else {
            sim->mech[k].instance = mech->config;
        }
    }
    sim->speed_load = sim->mech[CC_KIND_SPEED_LOAD].descriptor->ops;
    sim->cil = sim->mech[CC_KIND_CIL].descriptor->ops;
    sim->division = sim->mech[CC_KIND_DIVISION].descriptor->ops;
    sim->boundary = sim->mech[CC_KIND_BOUNDARY].descriptor->ops;
    sim->substrate = sim->mech[CC_KIND_SUBSTRATE].descriptor->ops;
    if (!sim->speed_load->speed)
        return cc_error_set(err, "speed_load plugin '%s' has no speed operation",
                            sim->mech[CC_KIND_SPEED_LOAD].descriptor->name);
    if (!sim->substrate->evaluate)
        return cc_error_set(err, "substrate plugin '%s' has no evaluate operation",
                            sim->mech[CC_KIND_SUBSTRATE].descriptor->name);
    if ((sim->substrate->layer_stiffness == NULL) != (sim->substrate->layer_displacement == NULL))
        return cc_error_set(err,
                            "substrate plugin '%s' (%s) gives one of layer_stiffness and "
                            "layer_displacement but not the other (kinds.h: both or neither; "
                            "plugin search path: %s)",
                            sim->mech[CC_KIND_SUBSTRATE].descriptor->name,
                            sim->model->mechanism[CC_KIND_SUBSTRATE].path
                                ? sim->model->mechanism[CC_KIND_SUBSTRATE].path
                                : "built in",
                            cc_plugin_guard_search_path());
    if (sim->substrate->layer_stiffness)
        sim->st.layer = (cc_layer_slot){.ops = sim->substrate,
                                        .instance = sim->mech[CC_KIND_SUBSTRATE].instance,
                                        .calls = &sim->call[CC_CALL_LAYER_STIFFNESS]};
    sim->plan.head_factor = sim->cil->head_factor != NULL;
    sim->plan.cil_stage = sim->cil->relocation_rate != NULL || sim->cil->flip_rate != NULL;
    sim->plan.division_stage = sim->division->rate != NULL;
    sim->plan.substrate_dynamic = !(sim->substrate->flags & CC_SUBSTRATE_UNIFORM);
    sim->plan.boundary_dynamic = sim->boundary->begin_step != NULL;
    if (sim->boundary->state_size > CC_BOUNDARY_STATE_MAX)
        return cc_error_set(err, "boundary plugin '%s' declares a state of %zu bytes, more than %d",
                            sim->mech[CC_KIND_BOUNDARY].descriptor->name, sim->boundary->state_size,
                            CC_BOUNDARY_STATE_MAX);
    cc_boundary_slot *slot = &sim->st.boundary;
    slot->ops = sim->boundary;
    slot->instance = sim->mech[CC_KIND_BOUNDARY].instance;
    slot->state_size = sim->boundary->state_size;
    slot->calls = &sim->call[CC_CALL_BEGIN_SOLVE];
    return 0;
}

void cc_sim_boundary_describe(cc_sim *sim)
{
    cc_boundary_slot *slot = &sim->st.boundary;
    cc_boundary_shape_free(&slot->shape);
    if (!slot->ops || !slot->ops->describe) return;
    cc_plugin_enter(&sim->call[CC_CALL_BOUNDARY_DESCRIBE]);
    slot->ops->describe(slot->instance, slot->state, &slot->shape);
    cc_plugin_leave();
}

static void lay_out_cells(cc_sim *sim)
{
    const cc_model *m = sim->model;
    cc_state *st = &sim->st;
    size_t n = st->n;
    cc_rng *stream = cc_rng_of(sim->rng);
    for (size_t j = 0; j < n; j++) {
        st->x[j] = ((double)j - 0.5 * (double)(n - 1)) * m->spacing; /* centred on x = 0 */
        st->L[j] = sim->P->L0;
        st->id[j] = (long)j;
        st->parent[j] = -1;
        st->last_protrusion[j] = NAN;
        st->carry[j] = 0;
        switch (m->polarity) {
        case CC_POLARITY_RANDOM:
            st->p[j] = cc_rng_uniform(stream) < 0.5 ? -1 : 1;
            break;
        case CC_POLARITY_SPLIT:
            st->p[j] = j < n / 2 ? -1 : 1;
            break;
        case CC_POLARITY_ALL_LEFT:
            st->p[j] = -1;
            break;
        case CC_POLARITY_ALL_RIGHT:
            st->p[j] = 1;
            break;
        case CC_POLARITY_LIST:
            st->p[j] = m->polarity_list[j];
            break;
        }
    }
    st->next_id = (long)n;
    for (size_t j = 0; j < n; j++)
        cc_place_adhesions(sim, j);
}

static int equilibrate(cc_sim *sim, const char *stage, cc_error *err);
static void derive(cc_sim *sim);

cc_sim *cc_sim_create(const cc_model *model, unsigned long long seed, long sample,
                      int check_invariants, cc_error *err)
{
    cc_sim *sim = calloc(1, sizeof *sim);
    if (!sim) {
        cc_error_set(err, "out of memory");
        return NULL;
    }
    sim->model = model;
    sim->P = &model->params;
    sim->dt = model->dt;
    sim->form = model->probability;
    sim->integrator = model->integrator;
    sim->sample = sample;
    sim->check_invariants = check_invariants;
    sim->host = (cc_host){.size = sizeof(cc_host), .context = sim, .log = host_log};
    sim->totals.first_flip_time = NAN;
    size_t A = (size_t)(model->params.N_back + model->params.N_front);
    sim->rng = cc_rng_alloc(seed, (uint64_t)sample);
    if (!sim->rng || cc_state_init(&sim->st, (size_t)model->n_cells, A) != 0 ||
        cc_sim_reserve(sim) != 0 || !(sim->back_ratios = malloc((A + 1) * sizeof(double)))) {
        cc_error_set(err, "out of memory for %ld cells", model->n_cells);
        cc_sim_free(sim);
        return NULL;
    }
    if (cc_sim_prepare_plugin_calls(sim) != 0) {
        cc_error_set(err, "out of memory");
        cc_sim_free(sim);
        return NULL;
    }
    if (create_instances(sim, err) != 0) {
        cc_sim_free(sim);
        return NULL;
    }
    cc_state *st = &sim->st;
    lay_out_cells(sim);
    cc_plugin_enter(&sim->call[CC_CALL_EVALUATE_INITIAL]);
    sim->substrate->evaluate(sim->mech[CC_KIND_SUBSTRATE].instance, st->n, st->x, st->k, st->F_d);
    cc_plugin_leave();
    if (cc_sim_check_plugin_values(sim, CC_KIND_SUBSTRATE, "k", "cell", st->id, st->k, st->n, 0,
                                   HUGE_VAL, 1, err) != 0 ||
        cc_sim_check_plugin_values(sim, CC_KIND_SUBSTRATE, "F_d", "cell", st->id, st->F_d, st->n, 0,
                                   HUGE_VAL, 1, err) != 0) {
        cc_sim_free(sim);
        return NULL;
    }
    cc_update_derived(st, sim->P);
    if (sim->boundary->init) {
        cc_cells_view view = cc_state_view(st, 0, 0.0, sim->dt);
        cc_error perr = {{0}};
        cc_plugin_enter(&sim->call[CC_CALL_BOUNDARY_INIT]);
        int status = sim->boundary->init(sim->mech[CC_KIND_BOUNDARY].instance, &view,
                                         st->boundary.state, &perr);
        cc_plugin_leave();
        if (status != 0) {
            const char *path = sim->model->mechanism[CC_KIND_BOUNDARY].path;
            cc_error_set(err, "boundary plugin '%s' (%s): init failed: %s (plugin search path: %s)",
                         sim->mech[CC_KIND_BOUNDARY].descriptor->name, path ? path : "built in",
                         perr.message[0] ? perr.message : "no reason given",
                         cc_plugin_guard_search_path());
            cc_sim_free(sim);
            return NULL;
        }
    }
    cc_sim_boundary_describe(sim);
    int solved = equilibrate(sim, "initial state", err) == 0;
    if (solved) derive(sim);
    if (!solved || (check_invariants && cc_check_invariants(sim, "initial state", err) != 0)) {
        cc_sim_free(sim);
        return NULL;
    }
    sim->totals.sample = sample;
    sim->totals.cells_initial = (long)st->n;
    double com = 0;
    for (size_t j = 0; j < st->n; j++)
        com += st->x[j];
    sim->totals.com_initial = st->n ? com / (double)st->n : 0;
    return sim;
}

void cc_sim_free(cc_sim *sim)
{
    if (!sim) return;
    for (int k = 0; k < CC_KIND_COUNT; k++) {
        if (!sim->mech[k].created || !sim->mech[k].descriptor->destroy) continue;
        cc_plugin_enter(&sim->call[CC_CALL_DESTROY + k]);
        sim->mech[k].descriptor->destroy(sim->mech[k].instance);
        cc_plugin_leave();
    }
    cc_sim_free_plugin_calls(sim);
    cc_state_free(&sim->st);
    cc_eq_work_free(&sim->eq);
    if (sim->rng) gsl_rng_free(sim->rng);
    free(sim->speed);
    free(sim->g);
    free(sim->rate);
    free(sim->old_L);
    free(sim->new_L);
    free(sim->new_x);
    free(sim->sub_k);
    free(sim->sub_F_d);
    free(sim->substrate_u);
    free(sim->strain_energy);
    cc_sim_free_frame_rows(sim);
    free(sim->pair_compression);
    free(sim->pair_rate);
    free(sim->at_floor);
    free(sim->pair_cell);
    free(sim->back_ratios);
    free(sim->adhesion_changes);
    free(sim->detached_now);
    free(sim->events);
    free(sim);
}

/* Equilibrate, and refuse a solve that broke down: when k_cc dwarfs the
 * adhesion stiffness (k_cc / k ~ 1e16) the tridiagonal pivots cancel to
 * rounding and the midpoints come out inf or NaN. The elimination carries a
 * bad pivot to the last row and back substitution to the first, so the two
 * end cells tell, in O(1). */
static int equilibrate(cc_sim *sim, const char *stage, cc_error *err)
{
    cc_state *st = &sim->st;
    if (cc_equilibrate_positions(st, sim->P, &sim->eq, err) != 0) return -1;
    sim->derived_stale = 1;
    size_t n = st->n;
    if (n && !(isfinite(st->x[0]) && isfinite(st->x[n - 1])))
        return cc_error_set(err,
                            "equilibrium after stage '%s' at step %ld gave a non-finite midpoint: "
                            "the system is too ill-conditioned to solve (k_cc / k = %.3g)",
                            stage, sim->step, sim->P->k_cc / sim->P->k);
    return 0;
}

/* T, F_h, traction and the springs, from the positions, if they moved
 * since these were last derived. */
static void derive(cc_sim *sim)
{
    if (!sim->derived_stale) return;
    cc_update_derived(&sim->st, sim->P);
    sim->derived_stale = 0;
}

/* Equilibrate after a stage that changed a force, derive the forces, then
 * check. A stage followed by detach, which reads only the positions, passes
 * forces = 0: T, F_h and the springs then wait for the next settle (unless
 * the invariants are checked now). */
static int settle_with(cc_sim *sim, int changed, const char *stage, int forces, cc_error *err)
{
    if (changed < 0) return -1;
    if (changed && equilibrate(sim, stage, err) != 0) return -1;
    if (forces || sim->check_invariants) derive(sim);
    if (sim->check_invariants) return cc_check_invariants(sim, stage, err);
    return 0;
}

static int settle(cc_sim *sim, int changed, const char *stage, cc_error *err)
{
    return settle_with(sim, changed, stage, 1, err);
}

static int begin_step(cc_sim *sim, cc_error *err)
{
    cc_state *st = &sim->st;
    if (sim->plan.boundary_dynamic) {
        cc_cells_view view = cc_state_view(st, sim->step, sim->time, sim->dt);
        cc_plugin_enter(&sim->call[CC_CALL_BEGIN_STEP]);
        cc_boundary_event ev = sim->boundary->begin_step(sim->mech[CC_KIND_BOUNDARY].instance,
                                                         &view, st->boundary.state);
        cc_plugin_leave();
        if (ev != CC_BOUNDARY_NONE && ev != CC_BOUNDARY_WALLS_RELEASED &&
            ev != CC_BOUNDARY_RING_CLOSED && ev != CC_BOUNDARY_MOVED)
            return cc_error_set(err,
                                "boundary plugin '%s' returned the unknown event %d at step %ld",
                                sim->mech[CC_KIND_BOUNDARY].descriptor->name, (int)ev, sim->step);
        if (ev == CC_BOUNDARY_WALLS_RELEASED || ev == CC_BOUNDARY_RING_CLOSED)
            cc_sim_event(sim,
                         ev == CC_BOUNDARY_WALLS_RELEASED ? CC_EVENT_WALL_RELEASE
                                                          : CC_EVENT_RING_CLOSURE,
                         -1, -1, sim->time);
        if (ev != CC_BOUNDARY_NONE) {
            cc_sim_boundary_describe(sim);
            if (settle(sim, 1, ev == CC_BOUNDARY_MOVED ? "boundary move" : "boundary event", err) !=
                0)
                return -1;
        }
    }
    if (sim->plan.substrate_dynamic) {
        cc_plugin_enter(&sim->call[CC_CALL_EVALUATE]);
        sim->substrate->evaluate(sim->mech[CC_KIND_SUBSTRATE].instance, st->n, st->x, sim->sub_k,
                                 sim->sub_F_d);
        cc_plugin_leave();
        if (cc_sim_check_plugin_values(sim, CC_KIND_SUBSTRATE, "k", "cell", st->id, sim->sub_k,
                                       st->n, 0, HUGE_VAL, 1, err) != 0 ||
            cc_sim_check_plugin_values(sim, CC_KIND_SUBSTRATE, "F_d", "cell", st->id, sim->sub_F_d,
                                       st->n, 0, HUGE_VAL, 1, err) != 0)
            return -1;
        int stiffness_changed = 0;
        for (size_t j = 0; j < st->n; j++) {
            stiffness_changed |= sim->sub_k[j] != st->k[j];
            st->k[j] = sim->sub_k[j];
            st->F_d[j] = sim->sub_F_d[j];
        }
        if (settle(sim, stiffness_changed, "substrate refresh", err) != 0) return -1;
    }
    return 0;
}

int cc_sim_step(cc_sim *sim, cc_error *err)
{
    sim->n_events = 0;
    /* A restored state: the substrate's field from it, before stage 1 can
     * move an adhesion (layer.h). */
    if (sim->st.layer.ops && cc_layer_field(&sim->st, &sim->eq.layer) != 0)
        return cc_error_set(err, "out of memory for the substrate's field");
    if (begin_step(sim, err) != 0) return -1;
    if (settle_with(sim, cc_stage_contract(sim, err), "contract and protrude", 0, err) != 0)
        return -1;
    if (settle(sim, cc_stage_detach(sim), "detach", err) != 0) return -1;
    cc_stage_attach(sim);
    if (sim->check_invariants && cc_check_invariants(sim, "attach", err) != 0) return -1;
    if (sim->plan.cil_stage) {
        int flipped = cc_stage_cil(sim, err);
        if (flipped < 0) return -1;
        if (flipped) sim->derived_stale = 1; /* T and F_h are measured along p */
        if (settle(sim, 0, "cil", err) != 0) return -1;
    }
    if (sim->plan.division_stage && settle(sim, cc_stage_divide(sim, err), "divide", err) != 0)
        return -1;
    sim->step++;
    sim->time = (double)sim->step * sim->dt;
    return 0;
}

void cc_sim_state_replaced(cc_sim *sim)
{
    cc_layer_forget_field(&sim->eq.layer);
}

void cc_sim_summary(const cc_sim *sim, cc_sample_summary *s)
{
    const cc_state *st = &sim->st;
    *s = sim->totals;
    s->steps = sim->step;
    s->time_final = sim->time;
    s->cells_final = (long)st->n;
    double com = 0;
    for (size_t j = 0; j < st->n; j++)
        com += st->x[j];
    s->com_final = st->n ? com / (double)st->n : 0;
    s->mean_cycle_time = sim->cycle_count ? sim->cycle_sum / (double)sim->cycle_count : NAN;
}
