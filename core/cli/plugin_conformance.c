/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Conformance checks of a mechanism plugin (core/cli/plugin_conformance.h): the
 * plugin is created and its operations run on standard inputs, as the
 * engine would, and every output is held to what kinds.h documents. */
#include "plugin_conformance.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cellclutch/kinds.h"
#include "plugin_kinds.h"
#include "model_schema.h"
#include "plugin_registry.h"

/* ---- fixtures ------------------------------------------------------------ */

/* The paper's Table 1 (models/MODEL.md §9): the params: defaults. */
static cc_params paper_params(void)
{
    return cc_model_default_params();
}

/* Another valid parameter set, every value different from the paper's. */
static cc_params other_params(void)
{
    return (cc_params){.size = sizeof(cc_params),
                       .L0 = 4,
                       .v_f = 3,
                       .r_contr = 0.3,
                       .T_s = 8,
                       .F_hs = 1,
                       .l0 = 4,
                       .k_cc = 2,
                       .k = 2,
                       .K = 5,
                       .F_d = 0.5,
                       .N_back = 6,
                       .N_front = 7};
}

static const double probe_tension[] = {-1e300, -10, -1, 0,    1e-12, 1,    4,    5,
                                       8,      9.9, 10, 10.5, 20,    1e12, 1e300};
static const double probe_head[] = {-1e300, -10, -1.5, -1, -0.75, -1e-12, 0, 1e-12, 1, 10, 1e300};
static const double probe_compression[] = {1e-300, 1e-12, 0.5, 1, 1.5, 15, 1e3, 1e6, 1e300};
static const double probe_x[] = {-1e300, -1e6, -1e3, -100, -1, 0, 1, 100, 1e3, 1e6, 1e300};
#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

/* Outputs are written into arrays with this many guard elements past n. */
#define GUARD     8
#define SENTINEL  (-12345.0)
#define MAX_IN    16
#define PROBE_MAX 4096

/* A cluster of seven cells, midpoints 2 L0 + l0 = 15 apart around x = 0,
 * with tensions and head forces on both sides of every threshold. */
enum { NCELLS = 7 };
typedef struct cluster {
    double x[NCELLS], L[NCELLS], T[NCELLS], Fh[NCELLS], tau[NCELLS], k[NCELLS], Fd[NCELLS];
    int p[NCELLS], att[NCELLS];
    long id[NCELLS];
    cc_cells_view view;
} cluster;

static void cluster_init(cluster *c)
{
    static const double T[NCELLS] = {-3, 0, 5, 6, 9.9, 20, 1e300};
    static const double Fh[NCELLS] = {-3, -1.5, -0.75, 0, 1, 1.5, 1e300};
    memset(c, 0, sizeof *c);
    for (int j = 0; j < NCELLS; ++j) {
        c->x[j] = 15.0 * (j - NCELLS / 2);
        c->L[j] = 5;
        c->T[j] = T[j];
        c->Fh[j] = Fh[j];
        c->tau[j] = 0;
        c->k[j] = 1;
        c->Fd[j] = 0.75;
        c->p[j] = j % 2 ? 1 : -1;
        c->att[j] = 18;
        c->id[j] = j;
    }
    c->view = (cc_cells_view){.size = sizeof(cc_cells_view),
                              .n = NCELLS,
                              .step = 0,
                              .time = 0,
                              .dt = 0.01,
                              .x = c->x,
                              .half_length = c->L,
                              .polarity = c->p,
                              .tension = c->T,
                              .head_force = c->Fh,
                              .traction = c->tau,
                              .attached = c->att,
                              .k = c->k,
                              .F_d = c->Fd,
                              .id = c->id};
}

/* ---- the run of checks ----------------------------------------------------- */

typedef struct set_value {
    const cc_param_spec *spec;
    double value;
} set_value;

/* Room for the operation table of any kind at the host's size. */
typedef union any_ops {
    size_t size;
    cc_speed_load_ops speed_load;
    cc_cil_ops cil;
    cc_division_ops division;
    cc_boundary_ops boundary;
    cc_substrate_ops substrate;
} any_ops;

typedef struct checker {
    const cc_plugin_descriptor *d;
    cc_plugin_descriptor copy; /* d at the host's sizes, as the registry hands it out */
    any_ops ops;
    const cc_conformance_options *o;
    set_value *sets;
    size_t n_sets;
    int failed;
    size_t config_bytes;
} checker;

static void report(checker *c, const char *check, int passed, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
static void report(checker *c, const char *check, int passed, const char *fmt, ...)
{
    char detail[CC_ERROR_MESSAGE_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(detail, sizeof detail, fmt, ap);
    va_end(ap);
    if (!passed) c->failed++;
    if (c->o && c->o->report) c->o->report(c->o->context, check, passed, detail);
}

static int in_range(const cc_param_spec *p, double v)
{
    if (!(v >= p->min && v <= p->max)) return 0;
    if ((p->flags & CC_PARAM_MIN_EXCLUSIVE) && v == p->min) return 0;
    if ((p->flags & CC_PARAM_MAX_EXCLUSIVE) && v == p->max) return 0;
    return 1;
}

static void put_value(const cc_param_spec *s, unsigned char *config, double value)
{
    unsigned char *at = config + s->offset;
    switch (s->type) {
    case CC_PARAM_REAL: {
        double v = value;
        memcpy(at, &v, sizeof v);
        break;
    }
    case CC_PARAM_INT: {
        long v = isnan(value) ? CC_PARAM_UNSET_INT : (long)value;
        memcpy(at, &v, sizeof v);
        break;
    }
    case CC_PARAM_BOOL: {
        int v = !isnan(value) && value != 0;
        memcpy(at, &v, sizeof v);
        break;
    }
    }
}

/* A config as the host fills it from an empty YAML block (defaults; NAN,
 * CC_PARAM_UNSET_INT or false for optional keys), then the overrides, then
 * `vary` (when not NULL) set to `value`. */
static unsigned char *config_new(const checker *c, const cc_param_spec *vary, double value)
{
    unsigned char *cfg = calloc(1, c->config_bytes);
    if (!cfg) return NULL;
    for (size_t i = 0; i < c->d->n_params; ++i) {
        const cc_param_spec *s = &c->d->params[i];
        put_value(s, cfg, (s->flags & CC_PARAM_OPTIONAL) ? NAN : s->default_value);
    }
    for (size_t i = 0; i < c->n_sets; ++i)
        put_value(c->sets[i].spec, cfg, c->sets[i].value);
    if (vary) put_value(vary, cfg, value);
    return cfg;
}

static void discard_log(void *context, int level, const char *message)
{
    (void)context;
    (void)level;
    (void)message;
}

static const cc_host checker_host = {.size = sizeof(cc_host), .context = NULL, .log = discard_log};

/* An instance together with the config it was made from. */
typedef struct instance {
    void *ptr;
    unsigned char *config;
} instance;

/* Make an instance as the host does (a NULL create makes the config the
 * instance). On failure returns -1 with the plugin's message in err; *inst
 * then owns nothing. `untouched` reports whether create left its output
 * pointer alone on failure. */
static int instance_make(const checker *c, const cc_params *p, const cc_param_spec *vary,
                         double value, instance *inst, int *untouched, cc_error *err)
{
    inst->ptr = NULL;
    inst->config = config_new(c, vary, value);
    if (untouched) *untouched = 1;
    err->message[0] = '\0';
    if (!inst->config) return cc_error_set(err, "out of memory");
    if (!c->d->create) {
        inst->ptr = inst->config;
        return 0;
    }
    int sentinel;
    void *out = &sentinel;
    if (c->d->create(inst->config, p, &checker_host, &out, err) != 0) {
        if (untouched) *untouched = out == &sentinel;
        free(inst->config);
        inst->config = NULL;
        return -1;
    }
    inst->ptr = out;
    return 0;
}

static void instance_free(const checker *c, instance *inst)
{
    if (c->d->create && c->d->destroy && inst->ptr) c->d->destroy(inst->ptr);
    free(inst->config);
    inst->ptr = NULL;
    inst->config = NULL;
}

/* ---- probing the operations ---------------------------------------------- */

typedef struct probe {
    double v[PROBE_MAX];
    size_t n;
} probe;

static void probe_put(probe *pr, double v)
{
    if (pr->n < PROBE_MAX) pr->v[pr->n++] = v;
}

static void guard_fill(double *out, size_t n)
{
    for (size_t j = 0; j < n + GUARD; ++j)
        out[j] = SENTINEL;
}

/* 0 when nothing past n was written, else -1 with a message. */
static int guard_check(const double *out, size_t n, const char *op, cc_error *err)
{
    for (size_t j = n; j < n + GUARD; ++j)
        if (memcmp(&out[j], &(double){SENTINEL}, sizeof(double)) != 0)
            return cc_error_set(err, "%s wrote element %zu of an array of %zu", op, j, n);
    return 0;
}

/* Every element written (still the sentinel means it was skipped). */
static int written_check(const double *out, size_t n, const char *op, cc_error *err)
{
    for (size_t j = 0; j < n; ++j)
        if (memcmp(&out[j], &(double){SENTINEL}, sizeof(double)) == 0)
            return cc_error_set(err, "%s left element %zu of %zu unwritten", op, j, n);
    return 0;
}

/* Why a boundary's shape is unsound, or NULL. */
static const char *bad_shape(const cc_boundary_shape *sh)
{
    if (!(sh->closed == 0 || sh->closed == 1)) return "shape.closed not 0 or 1";
    if (!(isnan(sh->period) || (isfinite(sh->period) && sh->period > 0)))
        return "shape.period neither NAN nor finite and > 0";
    if (sh->closed && isnan(sh->period)) return "closed without a period";
    if (isnan(sh->left) || isnan(sh->right) || !(sh->left <= sh->right))
        return "shape.left right of shape.right";
    if (isnan(sh->protrude_left) || isnan(sh->protrude_right) ||
        !(sh->protrude_left < sh->protrude_right))
        return "shape.protrude_left not left of shape.protrude_right";
    if (!(isfinite(sh->stiffness) && sh->stiffness >= 0))
        return "shape.stiffness not finite and >= 0";
    return NULL;
}

/* The boundary's equilibrium protocol on the standard cluster: its terms
 * on a diagonal system, the contact protocol within its bound, and its end
 * forces, each finite. */
static const char *probe_solve(const cc_boundary_ops *ops, void *inst, void *state,
                               const cluster *cl, probe *pr)
{
    double diag[NCELLS], off[NCELLS], rhs[NCELLS], x[NCELLS];
    if (ops->begin_solve) ops->begin_solve(inst, state, &cl->view);
    for (int solves = 0; solves < CC_BOUNDARY_MAX_SOLVES; solves++) {
        for (int j = 0; j < NCELLS; j++) {
            diag[j] = 1;
            off[j] = 0;
            rhs[j] = cl->x[j];
        }
        cc_boundary_system sys = {.n = NCELLS, .diag = diag, .off = off, .rhs = rhs};
        if (ops->assemble) ops->assemble(inst, state, &cl->view, &sys);
        for (int j = 0; j < NCELLS; j++) {
            if (!(isfinite(diag[j]) && isfinite(off[j]) && isfinite(rhs[j])))
                return "assemble wrote a non-finite term";
            if (!(diag[j] > 0)) return "assemble made a diagonal entry <= 0";
            x[j] = rhs[j] / diag[j];
            probe_put(pr, diag[j]);
            probe_put(pr, rhs[j]);
        }
        if (!isfinite(sys.corner)) return "assemble wrote a non-finite corner";
        probe_put(pr, sys.corner);
        if (!ops->check_solution) break;
        cc_boundary_contacts said = ops->check_solution(inst, state, &cl->view, x);
        if (said == CC_BOUNDARY_CONSISTENT) break;
        if (said != CC_BOUNDARY_RETRY && said != CC_BOUNDARY_FINAL)
            return "check_solution returned an unknown value";
        if (solves + 1 == CC_BOUNDARY_MAX_SOLVES) return "the contact set did not settle";
        if (said == CC_BOUNDARY_FINAL) {
            if (ops->assemble) {
                cc_boundary_system last = {.n = NCELLS, .diag = diag, .off = off, .rhs = rhs};
                ops->assemble(inst, state, &cl->view, &last);
            }
            break;
        }
    }
    double left = 0, right = 0;
    if (ops->end_forces) ops->end_forces(inst, state, &cl->view, &left, &right);
    if (!(isfinite(left) && isfinite(right))) return "end_forces not finite";
    probe_put(pr, left);
    probe_put(pr, right);
    return NULL;
}

static int probe_boundary(const cc_plugin_descriptor *d, void *inst, const cc_params *p, probe *pr,
                          cc_error *err)
{
    (void)p;
    const cc_boundary_ops *ops = d->ops;
    if (!ops->init) return cc_error_set(err, "boundary plugin has no init operation");
    if (!ops->describe) return cc_error_set(err, "boundary plugin has no describe operation");
    if (ops->state_size > CC_BOUNDARY_STATE_MAX)
        return cc_error_set(err, "state_size %zu is more than CC_BOUNDARY_STATE_MAX (%d)",
                            ops->state_size, CC_BOUNDARY_STATE_MAX);
    cluster cl;
    cluster_init(&cl);
    _Alignas(16) unsigned char state[CC_BOUNDARY_STATE_MAX];
    memset(state, 0, sizeof state);
    cc_error perr = {{0}};
    if (ops->init(inst, &cl.view, state, &perr) != 0)
        return cc_error_set(err, "init failed: %s", perr.message[0] ? perr.message : "no reason");
    for (long step = 0; step <= 40; ++step) {
        if (step > 0 && ops->begin_step) {
            cl.view.step = step;
            cl.view.time = (double)step * cl.view.dt;
            /* the cluster creeps outwards: gaps and wall contacts change */
            cl.x[0] -= 0.25;
            cl.x[NCELLS - 1] += 0.25;
            cc_boundary_event e = ops->begin_step(inst, &cl.view, state);
            if (e != CC_BOUNDARY_NONE && e != CC_BOUNDARY_WALLS_RELEASED &&
                e != CC_BOUNDARY_RING_CLOSED && e != CC_BOUNDARY_MOVED)
                return cc_error_set(err, "begin_step at step %ld returned unknown event %d", step,
                                    (int)e);
            probe_put(pr, (double)e);
        }
        const char *what = step ? "begin_step" : "init";
        cc_boundary_shape sh;
        memset(&sh, 0, sizeof sh);
        ops->describe(inst, state, &sh);
        const char *bad = bad_shape(&sh);
        if (!bad) bad = probe_solve(ops, inst, state, &cl, pr);
        if (bad) return cc_error_set(err, "after %s at step %ld: %s", what, step, bad);
        probe_put(pr, sh.closed);
        probe_put(pr, isnan(sh.period) ? -1 : sh.period);
        probe_put(pr, isfinite(sh.left) ? sh.left : 0);
        probe_put(pr, isfinite(sh.right) ? sh.right : 0);
        probe_put(pr, isfinite(sh.protrude_left) ? sh.protrude_left : 0);
        probe_put(pr, isfinite(sh.protrude_right) ? sh.protrude_right : 0);
        probe_put(pr, sh.stiffness);
    }
    return 0;
}

/* An elastic layer (kinds.h): both operations or neither; on sorted
 * points from a millionth of a micrometre to a millimetre apart, a finite,
 * positive definite tridiagonal stiffness with non-positive off-diagonals,
 * local (each entry the same on a window of its neighbours as on the whole
 * list), and a displacement that is the given one at the points, finite between
 * and beyond them, and the same in one call over many places as in one
 * call per place. */
static const double layer_points[] = {-1000, -20, -5, -5 + 2e-6, -4.5, 0, 0.3, 7, 50, 1050};

static int probe_layer(const cc_substrate_ops *ops, void *inst, probe *pr, cc_error *err)
{
    if (!ops->layer_stiffness != !ops->layer_displacement)
        return cc_error_set(err, "gives %s but not %s (an elastic layer needs both)",
                            ops->layer_stiffness ? "layer_stiffness" : "layer_displacement",
                            ops->layer_stiffness ? "layer_displacement" : "layer_stiffness");
    if (!ops->layer_stiffness) return 0;
    enum { M = COUNT(layer_points) };
    double diag[M + GUARD], off[M + GUARD], u[M], at[2 * M + 1], out[2 * M + 1 + GUARD];
    for (size_t m = 1; m <= M; m++) { /* the first m points */
        guard_fill(diag, m);
        guard_fill(off, m - 1);
        ops->layer_stiffness(inst, m, layer_points, diag, off);
        if (guard_check(diag, m, "layer_stiffness (diag)", err) ||
            guard_check(off, m - 1, "layer_stiffness (off)", err) ||
            written_check(diag, m, "layer_stiffness (diag)", err) ||
            (m > 1 && written_check(off, m - 1, "layer_stiffness (off)", err)))
            return -1;
        double pivot = 0;
        for (size_t v = 0; v < m; v++) {
            if (!(isfinite(diag[v]) && diag[v] > 0) ||
                (v + 1 < m && !(isfinite(off[v]) && off[v] <= 0)))
                return cc_error_set(err,
                                    "layer_stiffness on %zu points: diag[%zu] = %g, off[%zu] = "
                                    "%g: expected a finite positive diagonal and finite "
                                    "non-positive off-diagonal",
                                    m, v, diag[v], v, v + 1 < m ? off[v] : 0.0);
            pivot = v ? diag[v] - off[v - 1] * off[v - 1] / pivot : diag[v];
            if (!(pivot > 0))
                return cc_error_set(err,
                                    "layer_stiffness on %zu points is not positive definite "
                                    "(pivot %zu is %g)",
                                    m, v, pivot);
            probe_put(pr, diag[v]);
        }
    }
    /* Locality (kinds.h): diag[v] from a[v-1], a[v], a[v+1] alone, off[v]
     * from a[v], a[v+1]: on the three points around each one, the entries
     * away from the window's cut ends are the whole list's, to the bit
     * (the host asks again only where points changed). diag and off hold
     * the whole list's, from the last pass above. */
    for (size_t v = 0; v < M; v++) {
        size_t lo = v ? v - 1 : 0, hi = v + 1 < M ? v + 1 : v, width = hi - lo + 1;
        double wd[3 + GUARD], wo[2 + GUARD];
        guard_fill(wd, width);
        guard_fill(wo, width - 1);
        ops->layer_stiffness(inst, width, layer_points + lo, wd, wo);
        if (guard_check(wd, width, "layer_stiffness (diag)", err) ||
            guard_check(wo, width - 1, "layer_stiffness (off)", err))
            return -1;
        int diag_same = wd[v - lo] == diag[v], off_same = v + 1 == M || wo[v - lo] == off[v];
        if (!diag_same || !off_same)
            return cc_error_set(err,
                                "layer_stiffness is not local: on points %zu..%zu alone it gives "
                                "%s[%zu] = %.17g, on all %d points %.17g (kinds.h: diag[v] may "
                                "depend only on a[v-1], a[v], a[v+1], off[v] only on a[v], "
                                "a[v+1])",
                                lo, hi, diag_same ? "off" : "diag", v,
                                diag_same ? wo[v - lo] : wd[v - lo], (int)M,
                                diag_same ? off[v] : diag[v]);
    }
    /* The displacement of points moved by u: at them, between, beyond. */
    size_t n = 0;
    for (size_t v = 0; v < M; v++) {
        u[v] = 0.01 * (double)((v * 7) % 5) - 0.02;
        at[n++] = layer_points[v];
        at[n++] = v + 1 < M ? 0.5 * (layer_points[v] + layer_points[v + 1]) : layer_points[v] + 1e6;
    }
    at[n++] = layer_points[0] - 1e6;
    guard_fill(out, n);
    ops->layer_displacement(inst, M, layer_points, u, n, at, out);
    if (guard_check(out, n, "layer_displacement", err) ||
        written_check(out, n, "layer_displacement", err))
        return -1;
    for (size_t q = 0; q < n; q++) {
        if (!isfinite(out[q]))
            return cc_error_set(err, "layer_displacement at x = %g um is %g, not finite", at[q],
                                out[q]);
        probe_put(pr, out[q]);
    }
    for (size_t v = 0; v < M; v++)
        if (fabs(out[2 * v] - u[v]) > 1e-9 * (fabs(u[v]) + 1e-12))
            return cc_error_set(err,
                                "layer_displacement at the point x = %g um is %g, not the "
                                "point's own %g",
                                layer_points[v], out[2 * v], u[v]);
    for (size_t q = n; q-- > 0;) {
        double one;
        ops->layer_displacement(inst, M, layer_points, u, 1, at + q, &one);
        if (memcmp(&one, &out[q], sizeof one) != 0)
            return cc_error_set(err,
                                "layer_displacement at x = %g um is %g in one call over %zu "
                                "places but %g when called alone",
                                at[q], out[q], n, one);
    }
    return 0;
}

/* Run every operation of the instance on the standard inputs; check each
 * output is finite and in its documented range and that nothing past n is
 * written; record the outputs in pr. Returns 0, or -1 with the first
 * violation in err. */
static int run_probe(const cc_plugin_descriptor *d, void *inst, const cc_params *p, probe *pr,
                     cc_error *err)
{
    double out[MAX_IN + GUARD], out2[MAX_IN + GUARD];
    pr->n = 0;
    switch (d->kind) {
    case CC_KIND_SPEED_LOAD: {
        const cc_speed_load_ops *ops = d->ops;
        size_t n = COUNT(probe_tension);
        guard_fill(out, n);
        ops->speed(inst, n, probe_tension, out);
        if (guard_check(out, n, "speed", err) || written_check(out, n, "speed", err)) return -1;
        for (size_t j = 0; j < n; ++j) {
            if (!(isfinite(out[j]) && out[j] >= 0 && out[j] <= p->v_f * (1 + 1e-12)))
                return cc_error_set(err,
                                    "speed(T = %g nN) = %g, outside [0, v_f = %g] um/min "
                                    "or not finite",
                                    probe_tension[j], out[j], p->v_f);
            probe_put(pr, out[j]);
        }
        return 0;
    }
    case CC_KIND_CIL: {
        const cc_cil_ops *ops = d->ops;
        if (ops->head_factor) {
            size_t n = COUNT(probe_head);
            guard_fill(out, n);
            ops->head_factor(inst, n, probe_head, out);
            if (guard_check(out, n, "head_factor", err) ||
                written_check(out, n, "head_factor", err))
                return -1;
            for (size_t j = 0; j < n; ++j) {
                if (!(isfinite(out[j]) && out[j] >= 0 && out[j] <= 1))
                    return cc_error_set(err, "head_factor(F_h = %g nN) = %g, outside [0, 1]",
                                        probe_head[j], out[j]);
                probe_put(pr, out[j]);
            }
        }
        if (ops->relocation_rate && ops->flip_rate)
            return cc_error_set(err, "both relocation_rate and flip_rate are given; expected one");
        void (*rate_op)(void *, size_t, const double *, double *) =
            ops->relocation_rate ? ops->relocation_rate : ops->flip_rate;
        const char *rate_name = ops->relocation_rate ? "relocation_rate" : "flip_rate";
        if (rate_op) {
            size_t n = COUNT(probe_compression);
            guard_fill(out, n);
            rate_op(inst, n, probe_compression, out);
            if (guard_check(out, n, rate_name, err) || written_check(out, n, rate_name, err))
                return -1;
            for (size_t q = 0; q < n; ++q) {
                if (!(isfinite(out[q]) && out[q] >= 0))
                    return cc_error_set(err, "%s(compression = %g nN) = %g, not finite and >= 0",
                                        rate_name, probe_compression[q], out[q]);
                probe_put(pr, out[q]);
            }
        }
        return 0;
    }
    case CC_KIND_DIVISION: {
        const cc_division_ops *ops = d->ops;
        if (ops->rate) {
            cluster cl;
            cluster_init(&cl);
            guard_fill(out, NCELLS);
            ops->rate(inst, &cl.view, out);
            if (guard_check(out, NCELLS, "rate", err) || written_check(out, NCELLS, "rate", err))
                return -1;
            for (size_t j = 0; j < NCELLS; ++j) {
                if (!(isfinite(out[j]) && out[j] >= 0))
                    return cc_error_set(err,
                                        "rate of cell %zu (T = %g nN) = %g, not finite and >= 0", j,
                                        cl.T[j], out[j]);
                probe_put(pr, out[j]);
            }
        }
        return 0;
    }
    case CC_KIND_SUBSTRATE: {
        const cc_substrate_ops *ops = d->ops;
        if (probe_layer(ops, inst, pr, err) != 0) return -1;
        size_t n = COUNT(probe_x);
        guard_fill(out, n);
        guard_fill(out2, n);
        ops->evaluate(inst, n, probe_x, out, out2);
        if (guard_check(out, n, "evaluate (k)", err) ||
            guard_check(out2, n, "evaluate (F_d)", err) ||
            written_check(out, n, "evaluate (k)", err) ||
            written_check(out2, n, "evaluate (F_d)", err))
            return -1;
        for (size_t j = 0; j < n; ++j) {
            if (!(isfinite(out[j]) && out[j] > 0))
                return cc_error_set(err, "k(x = %g um) = %g, not finite and > 0", probe_x[j],
                                    out[j]);
            if (!(isfinite(out2[j]) && out2[j] > 0))
                return cc_error_set(err, "F_d(x = %g um) = %g, not finite and > 0", probe_x[j],
                                    out2[j]);
            if ((ops->flags & CC_SUBSTRATE_UNIFORM) && (out[j] != out[0] || out2[j] != out2[0]))
                return cc_error_set(err,
                                    "flagged uniform, but k or F_d at x = %g um differs from "
                                    "x = %g um",
                                    probe_x[j], probe_x[0]);
            probe_put(pr, out[j]);
            probe_put(pr, out2[j]);
        }
        return 0;
    }
    case CC_KIND_BOUNDARY:
        return probe_boundary(d, inst, p, pr, err);
    default:
        return cc_error_set(err, "unknown kind %d", (int)d->kind);
    }
}

static int same(const probe *a, const probe *b)
{
    return a->n == b->n && memcmp(a->v, b->v, a->n * sizeof a->v[0]) == 0;
}

/* One array operation over n inputs against n calls over one input each,
 * last first. `two` selects the substrate's two outputs. */
typedef void (*array_op)(const cc_plugin_descriptor *d, void *inst, size_t n, const double *in,
                         double *out, double *out2);

static void op_speed(const cc_plugin_descriptor *d, void *inst, size_t n, const double *in,
                     double *out, double *out2)
{
    (void)out2;
    ((const cc_speed_load_ops *)d->ops)->speed(inst, n, in, out);
}
static void op_head(const cc_plugin_descriptor *d, void *inst, size_t n, const double *in,
                    double *out, double *out2)
{
    (void)out2;
    ((const cc_cil_ops *)d->ops)->head_factor(inst, n, in, out);
}
static void op_relocation(const cc_plugin_descriptor *d, void *inst, size_t n, const double *in,
                          double *out, double *out2)
{
    (void)out2;
    const cc_cil_ops *ops = d->ops;
    (ops->relocation_rate ? ops->relocation_rate : ops->flip_rate)(inst, n, in, out);
}
static void op_substrate(const cc_plugin_descriptor *d, void *inst, size_t n, const double *in,
                         double *out, double *out2)
{
    ((const cc_substrate_ops *)d->ops)->evaluate(inst, n, in, out, out2);
}

static int batch_one(const cc_plugin_descriptor *d, void *inst, array_op op, const char *name,
                     size_t n, const double *in, cc_error *err)
{
    double all[MAX_IN], all2[MAX_IN], one[MAX_IN], one2[MAX_IN];
    guard_fill(all, 0);
    op(d, inst, n, in, all, all2);
    for (size_t j = n; j-- > 0;)
        op(d, inst, 1, in + j, one + j, one2 + j);
    int two = op == op_substrate;
    for (size_t j = 0; j < n; ++j)
        if (memcmp(&all[j], &one[j], sizeof(double)) != 0 ||
            (two && memcmp(&all2[j], &one2[j], sizeof(double)) != 0))
            return cc_error_set(err,
                                "%s of element %zu (input %g) is %g in one call over %zu elements "
                                "but %g when called alone",
                                name, j, in[j], all[j], n, one[j]);
    return 0;
}

/* 1: checked and equal; 0: not applicable to the kind; -1: differs. */
static int run_batch(const cc_plugin_descriptor *d, void *inst, cc_error *err)
{
    switch (d->kind) {
    case CC_KIND_SPEED_LOAD:
        return batch_one(d, inst, op_speed, "speed", COUNT(probe_tension), probe_tension, err) ? -1
                                                                                               : 1;
    case CC_KIND_CIL: {
        const cc_cil_ops *ops = d->ops;
        if (ops->head_factor &&
            batch_one(d, inst, op_head, "head_factor", COUNT(probe_head), probe_head, err))
            return -1;
        int rates = ops->relocation_rate || ops->flip_rate;
        if (rates && batch_one(d, inst, op_relocation,
                               ops->relocation_rate ? "relocation_rate" : "flip_rate",
                               COUNT(probe_compression), probe_compression, err))
            return -1;
        return ops->head_factor || rates ? 1 : 0;
    }
    case CC_KIND_SUBSTRATE:
        return batch_one(d, inst, op_substrate, "evaluate", COUNT(probe_x), probe_x, err) ? -1 : 1;
    default:
        return 0;
    }
}

/* ---- the checks ------------------------------------------------------------ */

static int check_descriptor(checker *c)
{
    const cc_plugin_descriptor *d = c->d;
    if (d->size < CC_PLUGIN_DESCRIPTOR_SIZE_V2_0) {
        report(c, "descriptor", 0,
               "descriptor of %zu bytes, smaller than the %zu of ABI %d.0 (or built for an "
               "older ABI)",
               d->size, (size_t)CC_PLUGIN_DESCRIPTOR_SIZE_V2_0, CC_ABI_MAJOR);
        return -1;
    }
    if (d->abi_major != CC_ABI_MAJOR) {
        report(c, "descriptor", 0, "built for plugin ABI %u, this cellclutch has ABI %d",
               d->abi_major, CC_ABI_MAJOR);
        return -1;
    }
    cc_error e = {{0}};
    if (cc_descriptor_validate(d, &e) != 0) {
        report(c, "descriptor", 0, "%s", e.message);
        return -1;
    }
    /* From here on, check the descriptor the host would use: at the host's
     * sizes, with what a shorter table lacks filled with NULL. */
    const cc_kind_info *ki = cc_kind_info_of(d->kind);
    memset(&c->copy, 0, sizeof c->copy);
    memcpy(&c->copy, d, d->size < sizeof c->copy ? d->size : sizeof c->copy);
    c->copy.size = sizeof c->copy;
    size_t ops_size = *(const size_t *)d->ops;
    memset(&c->ops, 0, sizeof c->ops);
    memcpy(&c->ops, d->ops, ops_size < ki->ops_size ? ops_size : ki->ops_size);
    c->ops.size = ki->ops_size;
    c->copy.ops = &c->ops;
    c->d = d = &c->copy;
    if (!*d->summary || strchr(d->summary, '\n')) {
        report(c, "descriptor", 0, "the summary must be one non-empty line");
        return -1;
    }
    if (!d->create && d->destroy) {
        report(c, "descriptor", 0,
               "destroy is set but create is NULL (the config is then the "
               "instance, which the host frees)");
        return -1;
    }
    report(c, "descriptor", 1, "ABI %u, %s plugin '%s', %zu parameter%s", d->abi_major,
           cc_kind_name(d->kind), d->name, d->n_params, d->n_params == 1 ? "" : "s");
    return 0;
}

static int check_schema(checker *c)
{
    const cc_plugin_descriptor *d = c->d;
    for (size_t i = 0; i < d->n_params; ++i) {
        const cc_param_spec *s = &d->params[i];
        if (!s->unit) {
            report(c, "schema", 0,
                   "parameter '%s' has no unit string (use \"\" when "
                   "dimensionless)",
                   s->name);
            return -1;
        }
        if (!s->help || !*s->help || strchr(s->help, '\n')) {
            report(c, "schema", 0, "parameter '%s' needs a one-line help text", s->name);
            return -1;
        }
        for (size_t k = 0; k < i; ++k) {
            const cc_param_spec *o = &d->params[k];
            if (s->offset < o->offset + cc_param_storage(o->type, NULL) &&
                o->offset < s->offset + cc_param_storage(s->type, NULL)) {
                report(c, "schema", 0, "parameters '%s' and '%s' overlap in the config", o->name,
                       s->name);
                return -1;
            }
        }
    }
    report(c, "schema", 1, "%zu parameter%s with units, help, ranges and defaults", d->n_params,
           d->n_params == 1 ? "" : "s");
    return 0;
}

/* Parse the "KEY=VALUE" overrides against the schema. */
static int parse_sets(checker *c, cc_error *err)
{
    const cc_conformance_options *o = c->o;
    if (!o || o->n_sets == 0) return 0;
    c->sets = calloc(o->n_sets, sizeof *c->sets);
    if (!c->sets) return cc_error_set(err, "out of memory");
    for (size_t i = 0; i < o->n_sets; ++i) {
        const char *text = o->sets[i];
        const char *eq = strchr(text, '=');
        if (!eq || eq == text) return cc_error_set(err, "--set %s: expected KEY=VALUE", text);
        size_t klen = (size_t)(eq - text);
        const cc_param_spec *spec = NULL;
        char keys[512] = "";
        for (size_t k = 0; k < c->d->n_params; ++k) {
            const cc_param_spec *s = &c->d->params[k];
            if (strlen(s->name) == klen && strncmp(s->name, text, klen) == 0) spec = s;
            if (strlen(keys) + strlen(s->name) + 3 < sizeof keys) {
                if (keys[0]) strcat(keys, ", ");
                strcat(keys, s->name);
            }
        }
        if (!spec)
            return cc_error_set(err, "--set %s: plugin '%s' has no parameter '%.*s' (it has: %s)",
                                text, c->d->name, (int)klen, text, keys[0] ? keys : "none");
        const char *v = eq + 1;
        double x;
        if (spec->type == CC_PARAM_BOOL) {
            if (!strcmp(v, "true") || !strcmp(v, "1"))
                x = 1;
            else if (!strcmp(v, "false") || !strcmp(v, "0"))
                x = 0;
            else
                return cc_error_set(err, "--set %s: '%s' is a boolean, expected true or false",
                                    text, spec->name);
        } else {
            char *end;
            errno = 0;
            x = strtod(v, &end);
            if (end == v || *end || errno || !isfinite(x))
                return cc_error_set(err, "--set %s: expected a finite number for '%s'", text,
                                    spec->name);
            if (spec->type == CC_PARAM_INT && (x != floor(x) || fabs(x) > 9e15))
                return cc_error_set(err, "--set %s: '%s' is an integer", text, spec->name);
            if (!in_range(spec, x))
                return cc_error_set(err, "--set %s: %g is outside the range [%g, %g] of '%s'", text,
                                    x, spec->min, spec->max, spec->name);
        }
        c->sets[c->n_sets++] = (set_value){.spec = spec, .value = x};
    }
    return 0;
}

static void sets_text(const checker *c, char *buf, size_t size)
{
    buf[0] = '\0';
    for (size_t i = 0; i < c->n_sets; ++i) {
        size_t len = strlen(buf);
        snprintf(buf + len, size - len, "%s%s=%g", i ? ", " : " with ", c->sets[i].spec->name,
                 c->sets[i].value);
    }
}

/* The value of an end of p's range to try, or 0 when that end is not a
 * finite allowed value. */
static int range_end(const cc_param_spec *p, int upper, double *value)
{
    double end = upper ? p->max : p->min;
    int exclusive = (p->flags & (upper ? CC_PARAM_MAX_EXCLUSIVE : CC_PARAM_MIN_EXCLUSIVE)) != 0;
    if (p->type == CC_PARAM_BOOL) {
        *value = upper ? 1 : 0;
        return 1;
    }
    if (!isfinite(end) || fabs(end) > 9e15) return 0;
    double v = end;
    if (p->type == CC_PARAM_INT) {
        v = upper ? floor(end) : ceil(end);
        if (exclusive && v == end) v += upper ? -1 : 1;
    } else if (exclusive) {
        v = nextafter(end, upper ? -HUGE_VAL : HUGE_VAL);
    }
    if (!in_range(p, v)) return 0;
    *value = v;
    return 1;
}

static void check_range_ends(checker *c, probe *pr)
{
    const cc_plugin_descriptor *d = c->d;
    cc_params pa = paper_params();
    size_t tried = 0, refused = 0, skipped = 0;
    for (size_t i = 0; i < d->n_params; ++i) {
        const cc_param_spec *s = &d->params[i];
        for (int upper = 0; upper < 2; ++upper) {
            double v;
            if (!range_end(s, upper, &v)) {
                skipped++;
                continue;
            }
            tried++;
            instance inst;
            int untouched;
            cc_error e = {{0}};
            if (instance_make(c, &pa, s, v, &inst, &untouched, &e) != 0) {
                if (!untouched) {
                    report(c, "range ends", 0,
                           "%s = %.17g: create failed but changed *instance (it MUST leave it "
                           "untouched)",
                           s->name, v);
                    return;
                }
                if (!e.message[0]) {
                    report(c, "range ends", 0, "%s = %.17g: create failed without a message",
                           s->name, v);
                    return;
                }
                refused++;
                continue;
            }
            int rc = run_probe(d, inst.ptr, &pa, pr, &e);
            instance_free(c, &inst);
            if (rc != 0) {
                report(c, "range ends", 0, "%s = %.17g: %s", s->name, v, e.message);
                return;
            }
        }
    }
    if (tried == 0)
        report(c, "range ends", 1, "no parameter with a finite range end");
    else
        report(c, "range ends", 1,
               "%zu finite range end%s tried: %zu accepted and checked, %zu refused by create "
               "with a message%s",
               tried, tried == 1 ? "" : "s", tried - refused, refused,
               skipped ? " (infinite ends skipped)" : "");
}

static void run_checks(checker *c, probe *pr)
{
    const cc_plugin_descriptor *d = c->d;
    probe *first = &pr[0], *again = &pr[1], *twin = &pr[2], *other = &pr[3], *after = &pr[4];
    cc_params pa = paper_params(), pb = other_params();
    char with[512];
    sets_text(c, with, sizeof with);

    /* create */
    instance a, a2, b;
    cc_error e = {{0}};
    if (instance_make(c, &pa, NULL, 0, &a, NULL, &e) != 0) {
        report(c, "create", 0, "create with the defaults%s failed: %s%s", with,
               e.message[0] ? e.message : "(no message)",
               d->n_params ? " (a plugin that needs options to be made: give them with --set "
                             "KEY=VALUE)"
                           : "");
        return;
    }
    if (instance_make(c, &pb, NULL, 0, &b, NULL, &e) != 0) {
        report(c, "create", 0,
               "create with the defaults%s under a second model parameter set "
               "failed: %s",
               with, e.message[0] ? e.message : "(no message)");
        instance_free(c, &a);
        return;
    }
    if (d->create && a.ptr == b.ptr) {
        report(c, "create", 0, "two creates returned the same instance pointer");
        instance_free(c, &a);
        return;
    }
    instance_free(c, &b);
    report(c, "create", 1, "instances from the defaults%s under two model parameter sets", with);

    /* operations */
    if (run_probe(d, a.ptr, &pa, first, &e) != 0) {
        report(c, "operations", 0, "%s", e.message);
        instance_free(c, &a);
        return;
    }
    report(c, "operations", 1, "finite outputs in the documented ranges on the standard inputs");

    /* repeatable */
    if (d->kind == CC_KIND_BOUNDARY) {
        /* a boundary instance may keep per-run state; a fresh one must
         * replay the same run */
        if (instance_make(c, &pa, NULL, 0, &a2, NULL, &e) != 0 ||
            run_probe(d, a2.ptr, &pa, again, &e) != 0) {
            report(c, "repeatable", 0, "a second instance failed: %s", e.message);
            instance_free(c, &a2);
            instance_free(c, &a);
            return;
        }
        instance_free(c, &a2);
        report(c, "repeatable", same(first, again), "%s",
               same(first, again) ? "a fresh instance replays the same 40-step run"
                                  : "a fresh instance with the same parameters gave a different "
                                    "run");
    } else if (run_probe(d, a.ptr, &pa, again, &e) != 0 || !same(first, again)) {
        report(c, "repeatable", 0, "the same call on the same inputs gave different results%s%s",
               e.message[0] ? ": " : " (hidden state)", e.message);
    } else {
        report(c, "repeatable", 1, "the same call gives the same bits");
    }

    /* batch */
    e.message[0] = '\0';
    int br = run_batch(d, a.ptr, &e);
    if (br < 0)
        report(c, "batch", 0, "%s", e.message);
    else
        report(c, "batch", 1, "%s",
               br ? "one call over n elements equals n calls over one, in reverse order"
                  : "not applicable to this kind");

    /* instances */
    const char *why = NULL;
    if (instance_make(c, &pa, NULL, 0, &a2, NULL, &e) != 0) {
        report(c, "instances", 0, "a second instance failed: %s", e.message);
        instance_free(c, &a);
        return;
    }
    if (run_probe(d, a2.ptr, &pa, twin, &e) != 0 || !same(first, twin))
        why = "two instances with the same parameters gave different results";
    if (!why && instance_make(c, &pb, NULL, 0, &b, NULL, &e) != 0)
        why = "an instance under other model parameters failed";
    if (!why) {
        /* another instance, used between two uses of the first and then
         * destroyed, must change nothing the first computes */
        int rc = run_probe(d, b.ptr, &pb, other, &e);
        if (rc != 0) why = "an instance under other model parameters broke the contract";
        if (!why && d->kind != CC_KIND_BOUNDARY &&
            (run_probe(d, a.ptr, &pa, after, &e) != 0 || !same(first, after)))
            why = "an instance made under other model parameters changed the results of the "
                  "first one (state shared between instances?)";
        instance_free(c, &b);
        if (!why && d->kind != CC_KIND_BOUNDARY &&
            (run_probe(d, a.ptr, &pa, after, &e) != 0 || !same(first, after)))
            why = "destroying another instance changed the results of the first one";
        /* a boundary instance made after all the others replays the run */
        if (!why && d->kind == CC_KIND_BOUNDARY) {
            instance a3;
            if (instance_make(c, &pa, NULL, 0, &a3, NULL, &e) != 0)
                why = "a third instance failed";
            else if (run_probe(d, a3.ptr, &pa, after, &e) != 0 || !same(first, after))
                why = "an instance made after others replayed a different run (state shared "
                      "between instances?)";
            instance_free(c, &a3);
        }
    }
    instance_free(c, &a2);
    instance_free(c, &a);
    if (why)
        report(c, "instances", 0, "%s%s%s", why, e.message[0] ? ": " : "", e.message);
    else
        report(c, "instances", 1, "instances agree and do not affect each other");

    check_range_ends(c, first);
}

int cc_conformance_run(const cc_plugin_descriptor *d, const cc_conformance_options *options,
                       cc_error *err)
{
    checker c = {.d = d, .o = options};
    if (!d) return cc_error_set(err, "no descriptor");
    if (check_descriptor(&c) != 0 || check_schema(&c) != 0) return c.failed;
    c.config_bytes = d->config_size ? d->config_size : 1;
    if (parse_sets(&c, err) != 0) {
        free(c.sets);
        return -1;
    }
    probe *pr = calloc(5, sizeof *pr);
    if (!pr) {
        free(c.sets);
        return cc_error_set(err, "out of memory");
    }
    run_checks(&c, pr);
    free(pr);
    free(c.sets);
    return c.failed;
}
