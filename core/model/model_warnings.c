/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Numerically unsound settings of a valid model (core/model/model_warnings.h).
 *
 * The thresholds follow tests/bench/ACCURACY.md: at the paper's dt = 0.01
 * min the observables already carry a few per cent of time-step error, so
 * each warning marks a setting that is clearly coarser than that. */
#include "model_warnings.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cellclutch/kinds.h"
#include "plugin_guard.h"
#include "plugin_registry.h"

/* Beyond this, P = min(1, q) overstates 1 - exp(-q) by more than ~5 %. */
#define LINEAR_LIMIT 0.1
/* Fewer steps per contraction than this quantise the cycle badly. */
#define MIN_CONTRACTION_STEPS 10
/* k_cc / k beyond this costs the equilibrium solve more than 10 digits. */
#define ILL_CONDITIONED 1e10
/* Allow for the rounding of products like K dt at the thresholds. */
#define SLACK (1 + 1e-9)

/* Relative excess of the linear form over the exact one at q = k dt. */
static double linear_excess(double q)
{
    return fmin(q, 1.0) / -expm1(-q) - 1;
}

/* What a plugin's warning needs to be placed: the model and the plugin. */
typedef struct warn_context {
    const cc_model *m;
    cc_kind kind;
    cc_diag *d;
} warn_context;

/* The host's warn service while the model's warnings are collected: the
 * warning goes at the place of `param` (the plugin's key as given, else the
 * key of params:, else the plugin's block), with the kind and name. */
static void collect_warning(void *context, const char *param, const char *message)
{
    const warn_context *w = context;
    const cc_mechanism *mech = &w->m->mechanism[w->kind];
    const cc_plugin_descriptor *desc = mech->descriptor;
    const cc_place *at = &mech->at;
    for (size_t i = 0; param && i < desc->n_params; i++)
        if (strcmp(desc->params[i].name, param) == 0 && mech->places[i].origin)
            at = &mech->places[i];
    const char *src = w->m->source ? w->m->source : "<model>";
    cc_diag_warning(w->d, at->origin ? at->origin : src, at->line, at->col, "%s plugin '%s': %s",
                    cc_kind_name(w->kind), desc->name, message);
}

static void discard_log(void *context, int level, const char *message)
{
    (void)context;
    (void)level;
    (void)message;
}

/* Make (and free) an instance of every plugin with a host that collects
 * warnings. A create that fails is reported when the run makes its
 * instances (cli_run.c), not here. The guard names the plugin as for the
 * run's first sample, whose instances these are. */
static void plugin_warnings(const cc_model *m, cc_diag *d)
{
    for (int k = 0; k < CC_KIND_COUNT; k++) {
        const cc_mechanism *mech = &m->mechanism[k];
        const cc_plugin_descriptor *desc = mech->descriptor;
        if (!desc || !desc->create || !mech->places) continue;
        warn_context w = {.m = m, .kind = (cc_kind)k, .d = d};
        cc_host host = {.size = sizeof host,
                        .context = &w,
                        .log = discard_log,
                        .warn = collect_warning,
                        .dt = m->dt,
                        .exact_probability = m->probability == CC_PROBABILITY_EXACT};
        char who[512];
        snprintf(who, sizeof who, "the %s plugin '%s' (%s)", cc_kind_name((cc_kind)k), desc->name,
                 mech->path ? mech->path : "built in");
        cc_plugin_phase create = {.who = who, .op = "create", .sample = 0};
        cc_plugin_phase destroy = {.who = who, .op = "destroy", .sample = 0};
        void *instance = NULL;
        cc_error err = {{0}};
        cc_plugin_enter(&create);
        int rc = desc->create(mech->config, &m->params, &host, &instance, &err);
        cc_plugin_leave();
        if (rc == 0 && desc->destroy) {
            cc_plugin_enter(&destroy);
            desc->destroy(instance);
            cc_plugin_leave();
        }
    }
}

int cc_model_warnings(const cc_model *m, cc_diag *d)
{
    const cc_params *P = &m->params;
    const char *src = m->source ? m->source : "<model>";
    double dt = m->dt;
    int linear = m->probability == CC_PROBABILITY_LINEAR;
    int before = d->warnings;

    /* Attachment (and detachment at zero force) at rate K. */
    double q = P->K * dt;
    if (linear && q >= 1)
        cc_diag_warning(d, src, 0, 0,
                        "attachment probability min(1, K dt) saturates: K dt = %.3g; use a "
                        "smaller run.dt or detach_probability: exact",
                        q);
    else if (linear && q > LINEAR_LIMIT * SLACK)
        cc_diag_warning(d, src, 0, 0,
                        "attachment probability min(1, K dt) is not small: K dt = %.3g, %.0f %% "
                        "above 1 - exp(-K dt); use a smaller run.dt or detach_probability: exact",
                        q, 100 * linear_excess(q));

    /* Detachment at the typical adhesion force: the front-end adhesion is
     * stretched by about r_contr L0 over a contraction, f = k r_contr L0. */
    double f = P->k * P->r_contr * P->L0;
    double q_off = P->K * exp(fmin(f / P->F_d, 700)) * dt;
    if (q_off > 1 * SLACK)
        cc_diag_warning(d, src, 0, 0,
                        "detachment at the typical force k r_contr L0 = %.3g nN is not resolved: "
                        "k_off dt = K exp(f/F_d) dt = %.3g (> 1)%s; use run.dt < %.3g min",
                        f, q_off, linear ? ", so min(1, k_off dt) saturates" : " per step",
                        dt / q_off);

    /* Contraction resolved in steps. */
    double steps = P->r_contr * P->L0 / (P->v_f * dt);
    if (steps < MIN_CONTRACTION_STEPS / SLACK)
        cc_diag_warning(d, src, 0, 0,
                        "a contraction takes only r_contr L0 / (v_f dt) = %.3g steps (< %d): the "
                        "cycle time is quantised by dt; use run.dt < %.3g min",
                        steps, MIN_CONTRACTION_STEPS,
                        P->r_contr * P->L0 / (P->v_f * MIN_CONTRACTION_STEPS));

    /* The plugins' own warnings: each plugin's create reports them through
     * the host's warn service (cross-field checks belong to the plugin). */
    plugin_warnings(m, d);

    const cc_plugin_descriptor *div = m->mechanism[CC_KIND_DIVISION].descriptor;
    int dividing = div && ((const cc_division_ops *)div->ops)->rate != NULL;
    const cc_plugin_descriptor *cil = m->mechanism[CC_KIND_CIL].descriptor;
    const cc_cil_ops *cil_ops = cil ? cil->ops : NULL;
    int head_stop = cil_ops && cil_ops->head_factor;

    /* Harmonic springs let neighbours overlap once compressed by more than
     * k_cc l0; a head pair pushes with up to F_hs (T_s without head stop). */
    double push = head_stop ? P->F_hs : P->T_s;
    if ((m->n_cells >= 2 || dividing) && P->k_cc * P->l0 < push / SLACK)
        cc_diag_warning(d, src, 0, 0,
                        "neighbours can overlap: a spring holds them apart only up to k_cc l0 = "
                        "%.3g nN of compression, below the %.3g nN a head pushes with (%s)",
                        P->k_cc * P->l0, push, head_stop ? "F_hs" : "T_s, no head stop");
    /* The equilibrium pivots cancel as k_cc / k grows: digits go, and near
     * 1e16 the solve breaks down (the run then stops with an error). */
    double ratio = P->k_cc / P->k;
    if (m->n_cells >= 2 && ratio > ILL_CONDITIONED)
        cc_diag_warning(d, src, 0, 0,
                        "the equilibrium system is ill-conditioned: k_cc / k = %.3g, so forces "
                        "keep only ~%.0f of 16 digits%s",
                        ratio, fmax(0, 16 - log10(ratio)),
                        ratio > 1e15 ? " and the solve may break down" : "");
    return d->warnings - before;
}
