/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of the shipped mechanism plugins: a contract every plugin of the
 * static table must meet (descriptor, schema, lifecycle, finite outputs in
 * their documented ranges, no shared state, the same plugin from its .so),
 * then exact checks of each law at its breakpoints (Eq 2, 6, 7, the
 * division threshold, the substrate gradients) and of the boundary events
 * (wall release, ring closure) and create-time errors. */
#include <dlfcn.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cellclutch/cellclutch.h"
#include "paper_params.h"
#include "plugin_registry.h"
#include "test_util.h"

/* ---- fixtures ------------------------------------------------------------ */

/* Another valid parameter set, every value different from the paper's. */
static cc_params other_params(void)
{
    cc_params p = {
        .size = sizeof(cc_params),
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
        .N_front = 7,
    };
    return p;
}

static const char *const kind_names[CC_KIND_COUNT] = {"speed_load", "cil", "division", "boundary",
                                                      "substrate"};

static const size_t kind_ops_size[CC_KIND_COUNT] = {
    sizeof(cc_speed_load_ops), sizeof(cc_cil_ops), sizeof(cc_division_ops), sizeof(cc_boundary_ops),
    sizeof(cc_substrate_ops)};

/* Every plugin this tree ships; the table must hold each of them. */
static const struct {
    const char *kind, *name;
} shipped[] = {
    {"speed_load", "linear_clutch"},
    {"speed_load", "constant"},
    {"speed_load", "hill"},
    {"cil", "relocate"},
    {"cil", "head_stop_only"},
    {"cil", "none"},
    {"division", "tension_threshold"},
    {"division", "constant_rate"},
    {"division", "none"},
    {"boundary", "free"},
    {"boundary", "walls"},
    {"boundary", "ring"},
    {"substrate", "uniform"},
    {"substrate", "gradient_k"},
    {"substrate", "gradient_fd"},
    {"substrate", "stiffness_step"},
};

/* Options a plugin needs beyond its defaults to be created at all (the ring
 * must be told how it closes); the contract suite applies them. */
static const struct {
    const char *kind, *name, *key;
    double value;
} contract_overrides[] = {
    {"boundary", "ring", "close_step", 10},
};

static size_t table_count(void)
{
    size_t n = 0;
    while (cc_static_plugins[n].entry)
        ++n;
    return n;
}

static const cc_plugin_descriptor *find(const char *kind, const char *name)
{
    for (size_t i = 0; cc_static_plugins[i].entry; ++i)
        if (strcmp(cc_static_plugins[i].kind, kind) == 0 &&
            strcmp(cc_static_plugins[i].name, name) == 0)
            return cc_static_plugins[i].entry(0);
    ck_abort_msg("plugin %s/%s is not in the static table", kind, name);
    return NULL;
}

typedef union config_buffer {
    max_align_t align;
    unsigned char bytes[512];
} config_buffer;

static const cc_param_spec *spec_named(const cc_plugin_descriptor *d, const char *key)
{
    for (size_t i = 0; i < d->n_params; ++i)
        if (strcmp(d->params[i].name, key) == 0) return &d->params[i];
    ck_abort_msg("%s has no parameter `%s`", d->name, key);
    return NULL;
}

static void set_value(const cc_param_spec *s, config_buffer *cfg, double value)
{
    unsigned char *at = cfg->bytes + s->offset;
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
        int v = value != 0;
        memcpy(at, &v, sizeof v);
        break;
    }
    default:
        ck_abort_msg("parameter `%s` has an unknown type %d", s->name, (int)s->type);
    }
}

/* Fill a config as the host does when the YAML block is empty: defaults,
 * NAN / CC_PARAM_UNSET_INT for optional keys. */
static void fill_defaults(const cc_plugin_descriptor *d, config_buffer *cfg)
{
    ck_assert_uint_le(d->config_size, sizeof cfg->bytes);
    memset(cfg, 0, sizeof *cfg);
    for (size_t i = 0; i < d->n_params; ++i) {
        const cc_param_spec *s = &d->params[i];
        set_value(s, cfg, (s->flags & CC_PARAM_OPTIONAL) ? NAN : s->default_value);
    }
}

static void set_key(const cc_plugin_descriptor *d, config_buffer *cfg, const char *key,
                    double value)
{
    set_value(spec_named(d, key), cfg, value);
}

static void apply_contract_overrides(const cc_plugin_descriptor *d, config_buffer *cfg)
{
    for (size_t i = 0; i < sizeof contract_overrides / sizeof contract_overrides[0]; ++i)
        if (strcmp(contract_overrides[i].kind, kind_names[d->kind]) == 0 &&
            strcmp(contract_overrides[i].name, d->name) == 0)
            set_key(d, cfg, contract_overrides[i].key, contract_overrides[i].value);
}

/* create as the host calls it; a NULL create makes the config the instance. */
static int make(const cc_plugin_descriptor *d, config_buffer *cfg, const cc_params *p, void **inst,
                cc_error *err)
{
    static const cc_host host = {.size = sizeof(cc_host), .context = NULL, .log = NULL};
    err->message[0] = '\0';
    if (!d->create) {
        *inst = cfg;
        return 0;
    }
    return d->create(cfg, p, &host, inst, err);
}

static void *make_ok(const cc_plugin_descriptor *d, config_buffer *cfg, const cc_params *p)
{
    void *inst = NULL;
    cc_error err;
    int rc = make(d, cfg, p, &inst, &err);
    ck_assert_msg(rc == 0, "%s/%s: create failed: %s", kind_names[d->kind], d->name, err.message);
    return inst;
}

static void unmake(const cc_plugin_descriptor *d, void *inst)
{
    if (d->create && d->destroy) d->destroy(inst);
}

/* Expect create to fail, leave *instance untouched, and name every key. */
static void expect_create_error(const cc_plugin_descriptor *d, config_buffer *cfg, const char *key1,
                                const char *key2)
{
    cc_params p = cc_test_paper_params();
    void *sentinel = &p;
    void *inst = sentinel;
    cc_error err;
    ck_assert_ptr_nonnull(d->create);
    ck_assert_int_ne(make(d, cfg, &p, &inst, &err), 0);
    ck_assert_ptr_eq(inst, sentinel);
    ck_assert_msg(strstr(err.message, key1) != NULL, "message '%s' does not name `%s`", err.message,
                  key1);
    if (key2)
        ck_assert_msg(strstr(err.message, key2) != NULL, "message '%s' does not name `%s`",
                      err.message, key2);
}

/* A cluster of five cells, midpoints 2 L0 + l0 = 15 apart around x = 0. */
enum { NCELLS = 5 };
typedef struct cluster {
    double x[NCELLS], L[NCELLS], T[NCELLS], Fh[NCELLS], tau[NCELLS], k[NCELLS], Fd[NCELLS];
    int p[NCELLS], att[NCELLS];
    long id[NCELLS];
    cc_cells_view view;
} cluster;

static void cluster_init(cluster *c)
{
    static const double T[NCELLS] = {-3, 0, 5, 9.9, 20};
    static const double Fh[NCELLS] = {-3, -1.5, -0.75, 0, 1};
    memset(c, 0, sizeof *c);
    for (int j = 0; j < NCELLS; ++j) {
        c->x[j] = 15.0 * (j - 2);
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

static void set_step(cluster *c, long step)
{
    c->view.step = step;
    c->view.time = (double)step * c->view.dt;
}

static double left_end(const cluster *c)
{
    return c->x[0] - c->L[0];
}
static double right_end(const cluster *c)
{
    return c->x[NCELLS - 1] + c->L[NCELLS - 1];
}

/* A boundary's state block as the host hands it to init: zeroed. */
typedef struct boundary_block {
    _Alignas(16) unsigned char bytes[CC_BOUNDARY_STATE_MAX];
} boundary_block;

static boundary_block fresh_state(void)
{
    boundary_block s;
    memset(&s, 0, sizeof s);
    return s;
}

/* The shape the boundary describes from its state. */
static cc_boundary_shape shape_of(const cc_plugin_descriptor *d, const void *inst,
                                  const boundary_block *s)
{
    cc_boundary_shape sh;
    memset(&sh, 0xff, sizeof sh); /* describe must set every field */
    ((const cc_boundary_ops *)d->ops)->describe(inst, s->bytes, &sh);
    return sh;
}

/* ---- the contract: every plugin of the static table --------------------- */

#define SENTINEL  (-12345.0)
#define PROBE_MAX 2048

static const double probe_tension[] = {-1e300, -10, -1, 0, 1e-12, 1, 5, 9.9, 10, 10.5, 20, 1e300};
static const double probe_head[] = {-1e300, -10, -1.5, -1, -0.75, -1e-12, 0, 1e-12, 1, 1e300};
static const double probe_compression[] = {1e-300, 1e-12, 0.5, 1.5, 15, 1e3, 1e6, 1e300};
static const double probe_x[] = {-1e300, -1e6, -1e3, -100, 0, 100, 1e3, 1e6, 1e300};
#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

typedef struct probe {
    double v[PROBE_MAX];
    size_t n;
} probe;

static void probe_put(probe *pr, double v)
{
    ck_assert_uint_lt(pr->n, PROBE_MAX);
    pr->v[pr->n++] = v;
}

/* Run every operation of the instance on the standard inputs, assert each
 * output is finite and in its documented range and that nothing past n is
 * written, and record the outputs. */
static void run_probe(const cc_plugin_descriptor *d, void *inst, const cc_params *p, probe *pr)
{
    const char *who = d->name;
    double out[32], out2[32];
    pr->n = 0;
    switch (d->kind) {
    case CC_KIND_SPEED_LOAD: {
        const cc_speed_load_ops *ops = d->ops;
        ck_assert_msg(ops->speed != NULL, "%s: speed is required", who);
        size_t n = COUNT(probe_tension);
        out[n] = SENTINEL;
        ops->speed(inst, n, probe_tension, out);
        ck_assert_double_eq(out[n], SENTINEL);
        for (size_t j = 0; j < n; ++j) {
            ck_assert_msg(isfinite(out[j]) && out[j] >= 0 && out[j] <= p->v_f,
                          "%s: f(%g) = %g outside [0, v_f]", who, probe_tension[j], out[j]);
            probe_put(pr, out[j]);
        }
        break;
    }
    case CC_KIND_CIL: {
        const cc_cil_ops *ops = d->ops;
        if (ops->head_factor) {
            size_t n = COUNT(probe_head);
            out[n] = SENTINEL;
            ops->head_factor(inst, n, probe_head, out);
            ck_assert_double_eq(out[n], SENTINEL);
            for (size_t j = 0; j < n; ++j) {
                ck_assert_msg(isfinite(out[j]) && out[j] >= 0 && out[j] <= 1,
                              "%s: g(%g) = %g outside [0, 1]", who, probe_head[j], out[j]);
                probe_put(pr, out[j]);
            }
        }
        if (ops->relocation_rate) {
            size_t n = COUNT(probe_compression);
            out[n] = SENTINEL;
            ops->relocation_rate(inst, n, probe_compression, out);
            ck_assert_double_eq(out[n], SENTINEL);
            for (size_t q = 0; q < n; ++q) {
                ck_assert_msg(isfinite(out[q]) && out[q] >= 0, "%s: rate(%g) = %g", who,
                              probe_compression[q], out[q]);
                probe_put(pr, out[q]);
            }
        }
        break;
    }
    case CC_KIND_DIVISION: {
        const cc_division_ops *ops = d->ops;
        if (ops->rate) {
            cluster c;
            cluster_init(&c);
            out[NCELLS] = SENTINEL;
            ops->rate(inst, &c.view, out);
            ck_assert_double_eq(out[NCELLS], SENTINEL);
            for (size_t j = 0; j < NCELLS; ++j) {
                ck_assert_msg(isfinite(out[j]) && out[j] >= 0, "%s: rate[%zu] = %g", who, j,
                              out[j]);
                probe_put(pr, out[j]);
            }
        }
        break;
    }
    case CC_KIND_SUBSTRATE: {
        const cc_substrate_ops *ops = d->ops;
        ck_assert_msg(ops->evaluate != NULL, "%s: evaluate is required", who);
        size_t n = COUNT(probe_x);
        out[n] = out2[n] = SENTINEL;
        ops->evaluate(inst, n, probe_x, out, out2);
        ck_assert_double_eq(out[n], SENTINEL);
        ck_assert_double_eq(out2[n], SENTINEL);
        for (size_t j = 0; j < n; ++j) {
            ck_assert_msg(isfinite(out[j]) && out[j] > 0, "%s: k(%g) = %g", who, probe_x[j],
                          out[j]);
            ck_assert_msg(isfinite(out2[j]) && out2[j] > 0, "%s: F_d(%g) = %g", who, probe_x[j],
                          out2[j]);
            if (ops->flags & CC_SUBSTRATE_UNIFORM) {
                ck_assert_double_eq(out[j], out[0]);
                ck_assert_double_eq(out2[j], out2[0]);
            }
            probe_put(pr, out[j]);
            probe_put(pr, out2[j]);
        }
        break;
    }
    case CC_KIND_BOUNDARY: {
        const cc_boundary_ops *ops = d->ops;
        ck_assert_msg(ops->init != NULL, "%s: init is required", who);
        cluster c;
        cluster_init(&c);
        (void)p;
        ck_assert_msg(ops->describe != NULL, "%s: describe is required", who);
        ck_assert_uint_le(ops->state_size, CC_BOUNDARY_STATE_MAX);
        boundary_block s = fresh_state();
        cc_error err = {{0}};
        ck_assert_msg(ops->init(inst, &c.view, s.bytes, &err) == 0, "%s: init failed: %s", who,
                      err.message);
        for (long step = 0; step <= 40; ++step) {
            if (step > 0 && ops->begin_step) {
                set_step(&c, step);
                /* the cluster creeps outwards: gaps and wall contacts change */
                c.x[0] -= 0.25;
                c.x[NCELLS - 1] += 0.25;
                cc_boundary_event e = ops->begin_step(inst, &c.view, s.bytes);
                ck_assert_msg(e == CC_BOUNDARY_NONE || e == CC_BOUNDARY_WALLS_RELEASED ||
                                  e == CC_BOUNDARY_RING_CLOSED || e == CC_BOUNDARY_MOVED,
                              "%s: unknown event %d", who, (int)e);
                probe_put(pr, (double)e);
            }
            cc_boundary_shape sh = shape_of(d, inst, &s);
            ck_assert(sh.closed == 0 || sh.closed == 1);
            ck_assert(isnan(sh.period) || (isfinite(sh.period) && sh.period > 0));
            if (sh.closed) ck_assert(isfinite(sh.period));
            ck_assert(sh.left <= sh.right);
            ck_assert(sh.protrude_left < sh.protrude_right);
            ck_assert(isfinite(sh.stiffness) && sh.stiffness >= 0);
            double left = 0, right = 0;
            if (ops->end_forces) ops->end_forces(inst, s.bytes, &c.view, &left, &right);
            ck_assert(isfinite(left) && isfinite(right));
            probe_put(pr, sh.closed);
            probe_put(pr, isnan(sh.period) ? -1 : sh.period);
            probe_put(pr, isfinite(sh.left) ? sh.left : 0);
            probe_put(pr, isfinite(sh.right) ? sh.right : 0);
            probe_put(pr, isfinite(sh.protrude_left) ? sh.protrude_left : 0);
            probe_put(pr, isfinite(sh.protrude_right) ? sh.protrude_right : 0);
            probe_put(pr, sh.stiffness);
            probe_put(pr, left);
            probe_put(pr, right);
        }
        break;
    }
    default:
        ck_abort_msg("%s: unknown kind %d", who, (int)d->kind);
    }
}

static int name_ok(const char *s)
{
    if (!s || !*s) return 0;
    for (; *s; ++s)
        if (!((*s >= 'a' && *s <= 'z') || (*s >= '0' && *s <= '9') || *s == '_')) return 0;
    return 1;
}

/* Parameter keys follow the model's symbols (F_d, T_s): letters, digits and
 * '_', starting with a letter. */
static int key_ok(const char *s)
{
    if (!s || !((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z'))) return 0;
    for (; *s; ++s)
        if (!((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') || (*s >= '0' && *s <= '9') ||
              *s == '_'))
            return 0;
    return 1;
}

static size_t type_size(cc_param_type t)
{
    switch (t) {
    case CC_PARAM_REAL:
        return sizeof(double);
    case CC_PARAM_INT:
        return sizeof(long);
    case CC_PARAM_BOOL:
        return sizeof(int);
    default:
        return 0;
    }
}

static void check_schema(const cc_plugin_descriptor *d)
{
    ck_assert_msg(d->n_params == 0 || d->params != NULL, "%s: n_params without params", d->name);
    for (size_t i = 0; i < d->n_params; ++i) {
        const cc_param_spec *s = &d->params[i];
        ck_assert_msg(key_ok(s->name), "%s: bad parameter name", d->name);
        for (size_t k = 0; k < i; ++k)
            ck_assert_msg(strcmp(s->name, d->params[k].name) != 0, "%s: `%s` declared twice",
                          d->name, s->name);
        size_t w = type_size(s->type);
        ck_assert_msg(w > 0, "%s: `%s` has an unknown type", d->name, s->name);
        ck_assert_msg(s->offset + w <= d->config_size, "%s: `%s` lies outside the config", d->name,
                      s->name);
        ck_assert_msg(s->offset % w == 0, "%s: `%s` is misaligned", d->name, s->name);
        for (size_t k = 0; k < i; ++k) {
            const cc_param_spec *o = &d->params[k];
            int overlap = s->offset < o->offset + type_size(o->type) && o->offset < s->offset + w;
            ck_assert_msg(!overlap, "%s: `%s` overlaps `%s`", d->name, s->name, o->name);
        }
        ck_assert_msg(!isnan(s->min) && !isnan(s->max) && s->min <= s->max,
                      "%s: `%s` has a bad range", d->name, s->name);
        ck_assert_msg(s->unit != NULL, "%s: `%s` has no unit string", d->name, s->name);
        ck_assert_msg(s->help && *s->help, "%s: `%s` has no help", d->name, s->name);
        if (!(s->flags & CC_PARAM_OPTIONAL)) {
            double v = s->default_value;
            int lo = (s->flags & CC_PARAM_MIN_EXCLUSIVE) ? v > s->min : v >= s->min;
            int hi = (s->flags & CC_PARAM_MAX_EXCLUSIVE) ? v < s->max : v <= s->max;
            ck_assert_msg(isfinite(v) && lo && hi, "%s: default of `%s` (%g) outside its range",
                          d->name, s->name, v);
            if (s->type != CC_PARAM_REAL)
                ck_assert_msg(v == floor(v), "%s: default of `%s` is not whole", d->name, s->name);
        }
    }
}

START_TEST(test_contract)
{
    const cc_static_plugin *row = &cc_static_plugins[_i];
    ck_assert_ptr_nonnull(row->entry);
    const cc_plugin_descriptor *d = row->entry(0);
    ck_assert_msg(d != NULL, "%s/%s: entry(0) is NULL", row->kind, row->name);
    ck_assert_msg(row->entry(1) == NULL, "%s/%s: entry(1) is not NULL", row->kind, row->name);
    ck_assert_uint_eq(d->abi_major, CC_ABI_MAJOR);
    ck_assert_uint_ge(d->size, sizeof(cc_plugin_descriptor));
    ck_assert_int_ge((int)d->kind, 0);
    ck_assert_int_lt((int)d->kind, CC_KIND_COUNT);
    ck_assert_str_eq(kind_names[d->kind], row->kind);
    ck_assert_str_eq(d->name, row->name);
    ck_assert(name_ok(d->name));
    ck_assert_msg(d->summary && *d->summary, "%s: empty summary", d->name);
    ck_assert_msg(strchr(d->summary, '\n') == NULL, "%s: summary is not one line", d->name);
    check_schema(d);
    ck_assert_ptr_nonnull(d->ops);
    ck_assert_uint_ge(*(const size_t *)d->ops, kind_ops_size[d->kind]);
    if (!d->create) ck_assert_msg(d->destroy == NULL, "%s: destroy without create", d->name);

    /* Create with defaults and probe the operations. */
    cc_params pa = cc_test_paper_params(), pb = other_params();
    config_buffer ca, cb;
    fill_defaults(d, &ca);
    apply_contract_overrides(d, &ca);
    cb = ca;
    void *a = make_ok(d, &ca, &pa);
    probe first, again, other, after;
    run_probe(d, a, &pa, &first);
    run_probe(d, a, &pa, &again);
    ck_assert_uint_eq(first.n, again.n);
    ck_assert_msg(memcmp(first.v, again.v, first.n * sizeof first.v[0]) == 0,
                  "%s: the same call gave different results (hidden state)", d->name);

    /* A second instance, made from other model parameters, must not change
     * what the first one computes. */
    void *b = make_ok(d, &cb, &pb);
    if (d->create) ck_assert_ptr_ne(a, b);
    run_probe(d, b, &pb, &other);
    run_probe(d, a, &pa, &after);
    ck_assert_uint_eq(first.n, after.n);
    ck_assert_msg(memcmp(first.v, after.v, first.n * sizeof first.v[0]) == 0,
                  "%s: a second instance changed the first one's results", d->name);
    unmake(d, b);
    run_probe(d, a, &pa, &after);
    ck_assert_msg(memcmp(first.v, after.v, first.n * sizeof first.v[0]) == 0,
                  "%s: destroying a second instance changed the first one", d->name);
    unmake(d, a);
}
END_TEST

START_TEST(test_table_holds_every_shipped_plugin)
{
    ck_assert_uint_ge(table_count(), COUNT(shipped));
    for (size_t i = 0; i < COUNT(shipped); ++i) {
        const cc_plugin_descriptor *d = find(shipped[i].kind, shipped[i].name);
        ck_assert_ptr_nonnull(d);
        ck_assert_str_eq(kind_names[d->kind], shipped[i].kind);
    }
    /* names are unique within a kind */
    for (size_t i = 0; cc_static_plugins[i].entry; ++i)
        for (size_t k = 0; k < i; ++k)
            ck_assert(strcmp(cc_static_plugins[i].kind, cc_static_plugins[k].kind) != 0 ||
                      strcmp(cc_static_plugins[i].name, cc_static_plugins[k].name) != 0);
}
END_TEST

/* Each shared object exports the entry point and describes the same plugin
 * as its static twin. */
START_TEST(test_shared_objects_match_static_table)
{
    const cc_static_plugin *row = &cc_static_plugins[_i];
    char path[4096];
    snprintf(path, sizeof path, "%s/%s/%s.so", CC_BUILD_PLUGIN_DIR, row->kind, row->name);
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    ck_assert_msg(h != NULL, "dlopen %s: %s", path, dlerror());
    cc_plugin_entry_fn entry;
    void *sym = dlsym(h, CC_PLUGIN_ENTRY_SYMBOL);
    ck_assert_msg(sym != NULL, "%s does not export %s", path, CC_PLUGIN_ENTRY_SYMBOL);
    memcpy(&entry, &sym, sizeof entry);
    const cc_plugin_descriptor *so = entry(0), *st = row->entry(0);
    ck_assert_ptr_nonnull(so);
    ck_assert_ptr_null(entry(1));
    ck_assert_uint_eq(so->abi_major, st->abi_major);
    ck_assert_int_eq((int)so->kind, (int)st->kind);
    ck_assert_str_eq(so->name, st->name);
    ck_assert_uint_eq(so->n_params, st->n_params);
    ck_assert_uint_eq(so->config_size, st->config_size);
    for (size_t i = 0; i < so->n_params; ++i)
        ck_assert_str_eq(so->params[i].name, st->params[i].name);
    /* Internal names stay hidden: only the entry point is visible. */
    char internal[256];
    snprintf(internal, sizeof internal, "%s_descriptor", row->name);
    ck_assert_ptr_null(dlsym(h, internal));
    dlclose(h);
}
END_TEST

/* ---- speed_load ------------------------------------------------------------ */

static void speeds(const char *name, const cc_params *p, size_t n, const double *T, double *f)
{
    const cc_plugin_descriptor *d = find("speed_load", name);
    config_buffer cfg;
    fill_defaults(d, &cfg);
    void *inst = make_ok(d, &cfg, p);
    ((const cc_speed_load_ops *)d->ops)->speed(inst, n, T, f);
    unmake(d, inst);
}

START_TEST(test_linear_clutch_breakpoints)
{
    cc_params p = cc_test_paper_params(); /* v_f = 5, T_s = 10 */
    const double T[] = {-1, 0, 5, 10, 20, 2.5, 10 - 1e-9};
    double f[COUNT(T)];
    speeds("linear_clutch", &p, COUNT(T), T, f);
    ck_assert_double_eq(f[0], 5);   /* T < 0: free speed */
    ck_assert_double_eq(f[1], 5);   /* T = 0 */
    ck_assert_double_eq(f[2], 2.5); /* T = T_s / 2: v_f / 2 */
    ck_assert_double_eq(f[3], 0);   /* T = T_s: stalled */
    ck_assert_double_eq(f[4], 0);   /* beyond the stall */
    ck_assert_double_eq_tol(f[5], 3.75, 1e-15);
    ck_assert(f[6] > 0 && f[6] < 1e-8); /* continuous at T_s */

    /* v_f and T_s come from the model parameters */
    p.v_f = 3;
    p.T_s = 8;
    const double T2[] = {-1, 4, 8};
    double f2[3];
    speeds("linear_clutch", &p, 3, T2, f2);
    ck_assert_double_eq(f2[0], 3);
    ck_assert_double_eq(f2[1], 1.5);
    ck_assert_double_eq(f2[2], 0);
}
END_TEST

START_TEST(test_constant_speed)
{
    cc_params p = cc_test_paper_params();
    p.v_f = 3;
    const double T[] = {-100, 0, 5, 10, 1e6};
    double f[COUNT(T)];
    speeds("constant", &p, COUNT(T), T, f);
    for (size_t j = 0; j < COUNT(T); ++j)
        ck_assert_double_eq(f[j], 3);
}
END_TEST

/* Hill-type law: v_f (1 - u) / (1 + c u), u = T/T_s, between the free speed
 * and the stall; c = 0 is Eq 2 exactly. */
START_TEST(test_hill_breakpoints)
{
    const cc_plugin_descriptor *d = find("speed_load", "hill");
    ck_assert_double_eq(spec_named(d, "c")->default_value, 4);
    cc_params p = cc_test_paper_params(); /* v_f = 5, T_s = 10 */
    const double T[] = {-1, 0, 5, 2.5, 10, 20, 10 - 1e-9};
    double f[COUNT(T)];
    speeds("hill", &p, COUNT(T), T, f);
    ck_assert_double_eq(f[0], 5);
    ck_assert_double_eq(f[1], 5);
    ck_assert_double_eq_tol(f[2], 5 * 0.5 / 3.0, 1e-15);  /* u = 1/2: (1/2) / (1 + 2) */
    ck_assert_double_eq_tol(f[3], 5 * 0.75 / 2.0, 1e-15); /* u = 1/4: (3/4) / (1 + 1) */
    ck_assert_double_eq(f[4], 0);
    ck_assert_double_eq(f[5], 0);
    ck_assert(f[6] > 0 && f[6] < 1e-8); /* continuous at T_s */

    /* c = 0 reproduces linear_clutch bit for bit */
    config_buffer cfg;
    fill_defaults(d, &cfg);
    set_key(d, &cfg, "c", 0);
    void *inst = make_ok(d, &cfg, &p);
    double g[COUNT(T)], lin[COUNT(T)];
    ((const cc_speed_load_ops *)d->ops)->speed(inst, COUNT(T), T, g);
    unmake(d, inst);
    speeds("linear_clutch", &p, COUNT(T), T, lin);
    for (size_t j = 0; j < COUNT(T); ++j)
        ck_assert_double_eq(g[j], lin[j]);

    /* a larger c is slower at every load between 0 and T_s */
    set_key(d, &cfg, "c", 10);
    inst = make_ok(d, &cfg, &p);
    ((const cc_speed_load_ops *)d->ops)->speed(inst, COUNT(T), T, g);
    unmake(d, inst);
    ck_assert(g[2] < f[2] && g[3] < f[3]);
    ck_assert_double_eq(g[0], 5);
}
END_TEST

/* ---- cil -------------------------------------------------------------------- */

static void head_factors(const char *name, const cc_params *p, size_t n, const double *F, double *g)
{
    const cc_plugin_descriptor *d = find("cil", name);
    config_buffer cfg;
    fill_defaults(d, &cfg);
    void *inst = make_ok(d, &cfg, p);
    const cc_cil_ops *ops = d->ops;
    ck_assert_ptr_nonnull(ops->head_factor);
    ops->head_factor(inst, n, F, g);
    unmake(d, inst);
}

static void check_eq6(const char *name)
{
    cc_params p = cc_test_paper_params(); /* F_hs = 1.5 */
    const double F[] = {1, 0, -0.75, -1.5, -3, -1.5 + 1e-9, -1e-300};
    double g[COUNT(F)];
    head_factors(name, &p, COUNT(F), F, g);
    ck_assert_double_eq(g[0], 1);   /* tensile front */
    ck_assert_double_eq(g[1], 1);   /* free front */
    ck_assert_double_eq(g[2], 0.5); /* half of F_hs */
    ck_assert_double_eq(g[3], 0);   /* F_h = -F_hs: stopped */
    ck_assert_double_eq(g[4], 0);   /* beyond */
    ck_assert(g[5] > 0 && g[5] < 1e-8);
    ck_assert_double_eq_tol(g[6], 1, 1e-15);

    p.F_hs = 1; /* F_hs comes from the model parameters */
    const double F2[] = {-0.75, -1};
    double g2[2];
    head_factors(name, &p, 2, F2, g2);
    ck_assert_double_eq(g2[0], 0.25);
    ck_assert_double_eq(g2[1], 0);
}

START_TEST(test_relocate_head_factor)
{
    check_eq6("relocate");
}
END_TEST

START_TEST(test_head_stop_only_head_factor)
{
    check_eq6("head_stop_only");
    const cc_cil_ops *ops = find("cil", "head_stop_only")->ops;
    ck_assert_ptr_null(ops->relocation_rate);
}
END_TEST

START_TEST(test_cil_none_has_no_stage)
{
    const cc_plugin_descriptor *d = find("cil", "none");
    const cc_cil_ops *ops = d->ops;
    ck_assert_ptr_null(ops->head_factor);
    ck_assert_ptr_null(ops->relocation_rate);
    ck_assert_uint_eq(d->n_params, 0);
}
END_TEST

static void relocation_rates(const cc_params *p, double K_prime, double F_CIL, size_t n,
                             const double *c, double *r)
{
    const cc_plugin_descriptor *d = find("cil", "relocate");
    config_buffer cfg;
    fill_defaults(d, &cfg);
    set_key(d, &cfg, "K_prime", K_prime);
    set_key(d, &cfg, "F_CIL", F_CIL);
    void *inst = make_ok(d, &cfg, p);
    const cc_cil_ops *ops = d->ops;
    ck_assert_ptr_nonnull(ops->relocation_rate);
    ops->relocation_rate(inst, n, c, r);
    unmake(d, inst);
}

START_TEST(test_relocate_eq7)
{
    cc_params p = cc_test_paper_params();
    const double c[] = {0, 1.5, 3, 0.75};
    double r[COUNT(c)];
    relocation_rates(&p, 2, 1.5, COUNT(c), c, r);
    ck_assert_double_eq(r[0], 2);                       /* K' at no compression */
    ck_assert_double_eq_tol(r[1], 2 * exp(1.0), 1e-14); /* K' e at F_CIL */
    ck_assert_double_eq_tol(r[2], 2 * exp(2.0), 1e-13); /* K' e^2 at 2 F_CIL */
    ck_assert_double_eq_tol(r[3], 2 * exp(0.5), 1e-14);
    ck_assert(r[0] < r[3] && r[3] < r[1] && r[1] < r[2]); /* rises with compression */
}
END_TEST

START_TEST(test_relocate_overflow_guard)
{
    cc_params p = cc_test_paper_params();
    const double c[] = {1e4, 1e300, DBL_MAX};
    double r[COUNT(c)];
    relocation_rates(&p, 1, 1.5, COUNT(c), c, r);
    for (size_t q = 0; q < COUNT(c); ++q) {
        ck_assert(isfinite(r[q]));
        ck_assert_double_eq_tol(r[q] / exp(700.0), 1, 1e-12); /* the documented cap */
    }
    /* even a huge prefactor stays finite */
    relocation_rates(&p, 1e300, 1.5, COUNT(c), c, r);
    for (size_t q = 0; q < COUNT(c); ++q)
        ck_assert_double_eq(r[q], DBL_MAX);
}
END_TEST

/* ---- division ------------------------------------------------------------- */

static void division_rates(const char *name, const cc_params *p, double k_div, size_t n,
                           const double *T, double *rate)
{
    const cc_plugin_descriptor *d = find("division", name);
    config_buffer cfg;
    fill_defaults(d, &cfg);
    set_key(d, &cfg, "k_div", k_div);
    void *inst = make_ok(d, &cfg, p);
    cluster c;
    cluster_init(&c);
    ck_assert_uint_le(n, NCELLS);
    memcpy(c.T, T, n * sizeof T[0]);
    c.view.n = n;
    ((const cc_division_ops *)d->ops)->rate(inst, &c.view, rate);
    unmake(d, inst);
}

START_TEST(test_tension_threshold)
{
    cc_params p = cc_test_paper_params(); /* T_div defaults to 0.99 T_s = 9.9 */
    const double T[] = {9.9 - 1e-12, 9.9, 9.9 + 1e-12, -5, 1e3};
    double r[COUNT(T)];
    division_rates("tension_threshold", &p, 0.7, COUNT(T), T, r);
    ck_assert_double_eq(r[0], 0);
    ck_assert_double_eq(r[1], 0.7);
    ck_assert_double_eq(r[2], 0.7);
    ck_assert_double_eq(r[3], 0);
    ck_assert_double_eq(r[4], 0.7);
}
END_TEST

START_TEST(test_constant_rate_and_none)
{
    cc_params p = cc_test_paper_params();
    const double T[] = {-5, 0, 9.9, 100};
    double r[COUNT(T)];
    division_rates("constant_rate", &p, 0.3, COUNT(T), T, r);
    for (size_t j = 0; j < COUNT(T); ++j)
        ck_assert_double_eq(r[j], 0.3);
    ck_assert_ptr_null(((const cc_division_ops *)find("division", "none")->ops)->rate);
}
END_TEST

/* ---- substrate ------------------------------------------------------------ */

static void substrate_values(const char *name, const cc_params *p, config_buffer *cfg, size_t n,
                             const double *x, double *k, double *Fd)
{
    const cc_plugin_descriptor *d = find("substrate", name);
    void *inst = make_ok(d, cfg, p);
    ((const cc_substrate_ops *)d->ops)->evaluate(inst, n, x, k, Fd);
    unmake(d, inst);
}

START_TEST(test_uniform_substrate)
{
    const cc_plugin_descriptor *d = find("substrate", "uniform");
    ck_assert(((const cc_substrate_ops *)d->ops)->flags & CC_SUBSTRATE_UNIFORM);
    cc_params p = cc_test_paper_params();
    p.k = 2.5;
    p.F_d = 0.6;
    config_buffer cfg;
    fill_defaults(d, &cfg);
    const double x[] = {-1e3, 0, 7, 1e3};
    double k[4], Fd[4];
    substrate_values("uniform", &p, &cfg, 4, x, k, Fd);
    for (int j = 0; j < 4; ++j) {
        ck_assert_double_eq(k[j], 2.5);
        ck_assert_double_eq(Fd[j], 0.6);
    }
}
END_TEST

START_TEST(test_gradient_k)
{
    const cc_plugin_descriptor *d = find("substrate", "gradient_k");
    ck_assert(!(((const cc_substrate_ops *)d->ops)->flags & CC_SUBSTRATE_UNIFORM));
    ck_assert_double_eq(spec_named(d, "slope")->default_value, 1.5e-3);
    ck_assert_double_eq(spec_named(d, "k_min")->default_value, 0.2);
    ck_assert_double_eq(spec_named(d, "k_0")->default_value, 0.4);
    cc_params p = cc_test_paper_params();
    p.F_d = 0.6;
    config_buffer cfg;
    fill_defaults(d, &cfg);
    const double x[] = {-1e4, 100, 0, -400.0 / 3.0 - 1, -100};
    double k[COUNT(x)], Fd[COUNT(x)];
    substrate_values("gradient_k", &p, &cfg, COUNT(x), x, k, Fd);
    ck_assert_double_eq(k[0], 0.2); /* far left: clamped to k_min */
    ck_assert_double_eq_tol(k[1], 0.4 + 1.5e-3 * 100, 1e-15);
    ck_assert_double_eq(k[2], 0.4);
    ck_assert_double_eq(k[3], 0.2); /* just past the crossover x = -133.3 */
    ck_assert_double_eq_tol(k[4], 0.25, 1e-15);
    for (size_t j = 0; j < COUNT(x); ++j)
        ck_assert_double_eq(Fd[j], 0.6);

    /* the options are read: a falling gradient and another floor */
    set_key(d, &cfg, "slope", -0.01);
    set_key(d, &cfg, "k_min", 0.1);
    set_key(d, &cfg, "k_0", 1);
    const double x2[] = {100, 50, -50};
    double k2[3], Fd2[3];
    substrate_values("gradient_k", &p, &cfg, 3, x2, k2, Fd2);
    ck_assert_double_eq(k2[0], 0.1);
    ck_assert_double_eq_tol(k2[1], 0.5, 1e-15);
    ck_assert_double_eq_tol(k2[2], 1.5, 1e-15);
}
END_TEST

START_TEST(test_stiffness_step)
{
    const cc_plugin_descriptor *d = find("substrate", "stiffness_step");
    ck_assert(!(((const cc_substrate_ops *)d->ops)->flags & CC_SUBSTRATE_UNIFORM));
    cc_params p = cc_test_paper_params();
    p.F_d = 0.6;
    config_buffer cfg;
    fill_defaults(d, &cfg); /* x_step 0, k_left 0.5, k_right 2 */
    const double x[] = {-1e300, -1e-12, 0, 1e-12, 1e300};
    double k[COUNT(x)], Fd[COUNT(x)];
    substrate_values("stiffness_step", &p, &cfg, COUNT(x), x, k, Fd);
    ck_assert_double_eq(k[0], 0.5);
    ck_assert_double_eq(k[1], 0.5);
    ck_assert_double_eq(k[2], 2); /* at the step: the right side's */
    ck_assert_double_eq(k[3], 2);
    ck_assert_double_eq(k[4], 2);
    for (size_t j = 0; j < COUNT(x); ++j)
        ck_assert_double_eq(Fd[j], 0.6);

    set_key(d, &cfg, "x_step", -30);
    set_key(d, &cfg, "k_left", 3);
    set_key(d, &cfg, "k_right", 0.25);
    const double x2[] = {-31, -30, 0};
    double k2[3], Fd2[3];
    substrate_values("stiffness_step", &p, &cfg, 3, x2, k2, Fd2);
    ck_assert_double_eq(k2[0], 3);
    ck_assert_double_eq(k2[1], 0.25);
    ck_assert_double_eq(k2[2], 0.25);
}
END_TEST

START_TEST(test_gradient_fd)
{
    const cc_plugin_descriptor *d = find("substrate", "gradient_fd");
    ck_assert(!(((const cc_substrate_ops *)d->ops)->flags & CC_SUBSTRATE_UNIFORM));
    cc_params p = cc_test_paper_params();
    p.k = 3;
    config_buffer cfg;
    fill_defaults(d, &cfg);
    const double x[] = {-1e4, 100, 0};
    double k[3], Fd[3];
    substrate_values("gradient_fd", &p, &cfg, 3, x, k, Fd);
    ck_assert_double_eq(Fd[0], 0.2);
    ck_assert_double_eq_tol(Fd[1], 0.55, 1e-15);
    ck_assert_double_eq(Fd[2], 0.4);
    for (int j = 0; j < 3; ++j)
        ck_assert_double_eq(k[j], 3);
}
END_TEST

/* ---- boundary: walls ------------------------------------------------------ */

START_TEST(test_free_boundary)
{
    const cc_plugin_descriptor *d = find("boundary", "free");
    const cc_boundary_ops *ops = d->ops;
    ck_assert_ptr_null(ops->begin_step);
    cluster c;
    cluster_init(&c);
    boundary_block s = fresh_state();
    cc_error err;
    ck_assert_uint_eq(ops->state_size, 0);
    ck_assert_int_eq(ops->init(NULL, &c.view, s.bytes, &err), 0);
    cc_boundary_shape sh = shape_of(d, NULL, &s);
    ck_assert_int_eq(sh.closed, 0);
    ck_assert(isnan(sh.period));
    ck_assert(isinf(sh.left) && isinf(sh.right) && isinf(sh.protrude_left) &&
              isinf(sh.protrude_right));
    ck_assert_double_eq(sh.stiffness, 0);
    ck_assert_ptr_null(ops->assemble);
    ck_assert_ptr_null(ops->end_forces);
}
END_TEST

START_TEST(test_walls_default_positions)
{
    const cc_plugin_descriptor *d = find("boundary", "walls");
    const cc_boundary_ops *ops = d->ops;
    cc_params p = cc_test_paper_params();
    config_buffer cfg;
    fill_defaults(d, &cfg);
    set_key(d, &cfg, "k_w", 7);
    void *inst = make_ok(d, &cfg, &p);
    cluster c;
    cluster_init(&c);
    c.x[0] = -31; /* asymmetric, so each wall must use its own end */
    c.L[NCELLS - 1] = 4;
    boundary_block s = fresh_state();
    cc_error err;
    ck_assert_int_eq(ops->init(inst, &c.view, s.bytes, &err), 0);
    cc_boundary_shape sh = shape_of(d, inst, &s);
    ck_assert_double_eq(sh.left, -36);    /* a_0 = x_0 - L_0 */
    ck_assert_double_eq(sh.right, 34);    /* b_{N-1} = x_{N-1} + L_{N-1} */
    ck_assert_double_eq(sh.stiffness, 7); /* mechanisms.boundary.k_w */
    ck_assert_double_eq(sh.protrude_right, 34 + p.F_hs / 7);
    ck_assert_int_eq(sh.closed, 0);
    ck_assert(isnan(sh.period));
    /* never released without a release_step */
    for (long step = 0; step < 1000; ++step) {
        set_step(&c, step);
        ck_assert_int_eq(ops->begin_step(inst, &c.view, s.bytes), CC_BOUNDARY_NONE);
    }
    sh = shape_of(d, inst, &s);
    ck_assert(isfinite(sh.left) && isfinite(sh.right));
    unmake(d, inst);
}
END_TEST

START_TEST(test_walls_given_positions_and_release)
{
    const cc_plugin_descriptor *d = find("boundary", "walls");
    const cc_boundary_ops *ops = d->ops;
    cc_params p = cc_test_paper_params();
    config_buffer cfg;
    fill_defaults(d, &cfg);
    set_key(d, &cfg, "left", -20); /* inside the cluster: compresses it */
    set_key(d, &cfg, "release_step", 5);
    void *inst = make_ok(d, &cfg, &p);
    cluster c;
    cluster_init(&c);
    boundary_block s = fresh_state();
    cc_error err;
    ck_assert_int_eq(ops->init(inst, &c.view, s.bytes, &err), 0);
    ck_assert_double_eq(shape_of(d, inst, &s).left, -20);
    ck_assert_double_eq(shape_of(d, inst, &s).right, 35);
    for (long step = 0; step < 20; ++step) {
        set_step(&c, step);
        cc_boundary_event e = ops->begin_step(inst, &c.view, s.bytes);
        if (step == 5) {
            ck_assert_int_eq(e, CC_BOUNDARY_WALLS_RELEASED);
        } else {
            ck_assert_int_eq(e, CC_BOUNDARY_NONE);
        }
        ck_assert_int_eq(isfinite(shape_of(d, inst, &s).left), step < 5);
        ck_assert_int_eq(isfinite(shape_of(d, inst, &s).right), step < 5);
    }
    unmake(d, inst);

    /* release at step 0: the walls go before the first step runs */
    set_key(d, &cfg, "release_step", 0);
    inst = make_ok(d, &cfg, &p);
    s = fresh_state();
    ck_assert_int_eq(ops->init(inst, &c.view, s.bytes, &err), 0);
    set_step(&c, 0);
    ck_assert_int_eq(ops->begin_step(inst, &c.view, s.bytes), CC_BOUNDARY_WALLS_RELEASED);
    unmake(d, inst);
}
END_TEST

START_TEST(test_walls_errors)
{
    const cc_plugin_descriptor *d = find("boundary", "walls");
    config_buffer cfg;
    fill_defaults(d, &cfg);
    set_key(d, &cfg, "left", 3);
    set_key(d, &cfg, "right", 3);
    expect_create_error(d, &cfg, "left", "right");
    set_key(d, &cfg, "left", 5);
    expect_create_error(d, &cfg, "left", "right");

    /* a given left wall right of the default right wall: refused at init */
    fill_defaults(d, &cfg);
    set_key(d, &cfg, "left", 100);
    cc_params p = cc_test_paper_params();
    void *inst = make_ok(d, &cfg, &p);
    cluster c;
    cluster_init(&c);
    boundary_block s = fresh_state();
    cc_error err = {{0}};
    ck_assert_int_ne(((const cc_boundary_ops *)d->ops)->init(inst, &c.view, s.bytes, &err), 0);
    ck_assert_ptr_nonnull(strstr(err.message, "left"));
    ck_assert_ptr_nonnull(strstr(err.message, "right"));
    unmake(d, inst);
}
END_TEST

/* ---- boundary: ring ------------------------------------------------------- */

START_TEST(test_ring_close_step)
{
    const cc_plugin_descriptor *d = find("boundary", "ring");
    const cc_boundary_ops *ops = d->ops;
    cc_params p = cc_test_paper_params();
    p.l0 = 4;
    config_buffer cfg;
    fill_defaults(d, &cfg);
    set_key(d, &cfg, "close_step", 7);
    void *inst = make_ok(d, &cfg, &p);
    cluster c;
    cluster_init(&c);
    c.L[0] = 4;
    c.x[NCELLS - 1] = 31;
    c.L[NCELLS - 1] = 3;
    boundary_block s = fresh_state();
    cc_error err;
    ck_assert_int_eq(ops->init(inst, &c.view, s.bytes, &err), 0);
    ck_assert_int_eq(shape_of(d, inst, &s).closed, 0);
    ck_assert(isnan(shape_of(d, inst, &s).period));
    for (long step = 0; step < 7; ++step) {
        set_step(&c, step);
        ck_assert_int_eq(ops->begin_step(inst, &c.view, s.bytes), CC_BOUNDARY_NONE);
        ck_assert_int_eq(shape_of(d, inst, &s).closed, 0);
        ck_assert(isnan(shape_of(d, inst, &s).period));
    }
    c.x[0] -= 2; /* the ends move before closing: C must use the current ones */
    set_step(&c, 7);
    ck_assert_int_eq(ops->begin_step(inst, &c.view, s.bytes), CC_BOUNDARY_RING_CLOSED);
    ck_assert_int_eq(shape_of(d, inst, &s).closed, 1);
    double a0 = left_end(&c), b = right_end(&c);
    ck_assert_double_eq(a0, -36);
    ck_assert_double_eq(b, 34);
    ck_assert_double_eq_tol(shape_of(d, inst, &s).period, 34 + 4 + 36, 1e-12);
    /* the closing spring starts at rest: extension (a_0 + C) - b_{N-1} - l0 = 0 */
    ck_assert_double_eq_tol((a0 + shape_of(d, inst, &s).period) - b - p.l0, 0, 1e-12);
    double C = shape_of(d, inst, &s).period;
    for (long step = 8; step < 30; ++step) { /* never reopens, C stays */
        set_step(&c, step);
        c.x[NCELLS - 1] -= 1;
        ck_assert_int_eq(ops->begin_step(inst, &c.view, s.bytes), CC_BOUNDARY_NONE);
        ck_assert_int_eq(shape_of(d, inst, &s).closed, 1);
        ck_assert_double_eq(shape_of(d, inst, &s).period, C);
    }
    unmake(d, inst);
}
END_TEST

START_TEST(test_ring_circumference)
{
    const cc_plugin_descriptor *d = find("boundary", "ring");
    const cc_boundary_ops *ops = d->ops;
    cc_params p = cc_test_paper_params(); /* l0 = 5 */
    cluster c;
    cluster_init(&c); /* a_0 = -35, b_{N-1} = 35 */
    config_buffer cfg;
    fill_defaults(d, &cfg);
    set_key(d, &cfg, "circumference", 70 + 5 + 3); /* seam gap l0 + 3 */
    void *inst = make_ok(d, &cfg, &p);
    boundary_block s = fresh_state();
    cc_error err;
    ck_assert_int_eq(ops->init(inst, &c.view, s.bytes, &err), 0);
    ck_assert_int_eq(shape_of(d, inst, &s).closed, 0);
    ck_assert_double_eq(shape_of(d, inst, &s).period, 78);
    /* the last cell creeps right by 1 per step: gap l0+3, l0+2, l0+1, l0 */
    for (long step = 0; step < 3; ++step) {
        set_step(&c, step);
        ck_assert_int_eq(ops->begin_step(inst, &c.view, s.bytes), CC_BOUNDARY_NONE);
        ck_assert_int_eq(shape_of(d, inst, &s).closed, 0);
        c.x[NCELLS - 1] += 1;
    }
    double x_last = c.x[NCELLS - 1];
    c.x[NCELLS - 1] = x_last - 1e-9; /* gap l0 + 1e-9: still open */
    set_step(&c, 3);
    ck_assert_int_eq(ops->begin_step(inst, &c.view, s.bytes), CC_BOUNDARY_NONE);
    ck_assert_int_eq(shape_of(d, inst, &s).closed, 0);
    c.x[NCELLS - 1] = x_last; /* gap exactly l0: closes */
    set_step(&c, 4);
    ck_assert_double_eq((left_end(&c) + 78) - right_end(&c), p.l0);
    ck_assert_int_eq(ops->begin_step(inst, &c.view, s.bytes), CC_BOUNDARY_RING_CLOSED);
    ck_assert_int_eq(shape_of(d, inst, &s).closed, 1);
    ck_assert_double_eq(shape_of(d, inst, &s).period, 78);
    c.x[NCELLS - 1] -= 10; /* opening the gap again does not reopen it */
    set_step(&c, 5);
    ck_assert_int_eq(ops->begin_step(inst, &c.view, s.bytes), CC_BOUNDARY_NONE);
    ck_assert_int_eq(shape_of(d, inst, &s).closed, 1);
    unmake(d, inst);

    /* a gap already below l0 closes at the first step */
    cluster_init(&c);
    set_key(d, &cfg, "circumference", 72);
    inst = make_ok(d, &cfg, &p);
    s = fresh_state();
    ck_assert_int_eq(ops->init(inst, &c.view, s.bytes, &err), 0);
    ck_assert_int_eq(ops->begin_step(inst, &c.view, s.bytes), CC_BOUNDARY_RING_CLOSED);
    unmake(d, inst);

    /* a circumference shorter than the cluster is refused at init */
    set_key(d, &cfg, "circumference", 69);
    inst = make_ok(d, &cfg, &p);
    s = fresh_state();
    err.message[0] = '\0';
    ck_assert_int_ne(ops->init(inst, &c.view, s.bytes, &err), 0);
    ck_assert_ptr_nonnull(strstr(err.message, "circumference"));
    unmake(d, inst);
}
END_TEST

START_TEST(test_ring_errors)
{
    const cc_plugin_descriptor *d = find("boundary", "ring");
    config_buffer cfg;
    fill_defaults(d, &cfg); /* neither */
    expect_create_error(d, &cfg, "close_step", "circumference");
    set_key(d, &cfg, "close_step", 5);
    set_key(d, &cfg, "circumference", 100); /* both */
    expect_create_error(d, &cfg, "close_step", "circumference");
}
END_TEST

/* ---- suite -------------------------------------------------------------- */

static Suite *plugins_suite(void)
{
    Suite *s = suite_create("plugins");
    int n = (int)table_count();

    TCase *tc = tcase_create("contract");
    tcase_add_test(tc, test_table_holds_every_shipped_plugin);
    tcase_add_loop_test(tc, test_contract, 0, n);
    tcase_add_loop_test(tc, test_shared_objects_match_static_table, 0, n);
    suite_add_tcase(s, tc);

    tc = tcase_create("laws");
    tcase_add_test(tc, test_linear_clutch_breakpoints);
    tcase_add_test(tc, test_constant_speed);
    tcase_add_test(tc, test_hill_breakpoints);
    tcase_add_test(tc, test_relocate_head_factor);
    tcase_add_test(tc, test_head_stop_only_head_factor);
    tcase_add_test(tc, test_cil_none_has_no_stage);
    tcase_add_test(tc, test_relocate_eq7);
    tcase_add_test(tc, test_relocate_overflow_guard);
    tcase_add_test(tc, test_tension_threshold);
    tcase_add_test(tc, test_constant_rate_and_none);
    tcase_add_test(tc, test_uniform_substrate);
    tcase_add_test(tc, test_gradient_k);
    tcase_add_test(tc, test_gradient_fd);
    tcase_add_test(tc, test_stiffness_step);
    suite_add_tcase(s, tc);

    tc = tcase_create("boundaries");
    tcase_add_test(tc, test_free_boundary);
    tcase_add_test(tc, test_walls_default_positions);
    tcase_add_test(tc, test_walls_given_positions_and_release);
    tcase_add_test(tc, test_walls_errors);
    tcase_add_test(tc, test_ring_close_step);
    tcase_add_test(tc, test_ring_circumference);
    tcase_add_test(tc, test_ring_errors);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(plugins_suite)
