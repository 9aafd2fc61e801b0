/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of the model loader (core/model/model.c and its helpers): every kind of
 * bad input is reported at its exact FILE:LINE:COL with the words a user
 * needs (the key, the did-you-mean, the expected range, the plugin and its
 * path); an empty file gives the paper's defaults; --set overrides change
 * the loaded values and point into the option text when they are wrong;
 * broken plugin files are refused with their path; a plugin that refuses
 * its configuration does so when the sample is created. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cellclutch/cellclutch.h"
#include "model_load.h"
#include "model_schema.h"
#include "model_warnings.h"
#include "plugin_registry.h"
#include "sim.h"
#include "test_util.h"

#define SRC "m.yaml"

/* ---- helpers ---------------------------------------------------------------- */

static int load(cc_plugin_registry *reg, const char *yaml, const char *const *sets, size_t n_sets,
                cc_model *m, cc_diag *d)
{
    memset(d, 0, sizeof *d);
    return cc_model_load_text(m, SRC, yaml, sets, n_sets, reg, d);
}

/* The first diagnostic line that starts with `where`, copied into buf;
 * fails the test when there is none. */
static const char *find_line(const cc_diag *d, const char *where, char *buf, size_t size)
{
    const char *text = cc_diag_text(d);
    for (const char *line = text; *line;) {
        const char *end = strchr(line, '\n');
        size_t n = end ? (size_t)(end - line) : strlen(line);
        if (strncmp(line, where, strlen(where)) == 0) {
            ck_assert_uint_lt(n, size);
            memcpy(buf, line, n);
            buf[n] = '\0';
            return buf;
        }
        line += n + (end ? 1 : 0);
    }
    ck_abort_msg("no diagnostic starts with \"%s\"; got:\n%s", where, text);
    return NULL;
}

/* Assert that d holds a line starting with `where` that contains every
 * word of the NULL-terminated list. */
static void expect_line_v(const cc_diag *d, const char *where, va_list ap)
{
    char line[4096];
    find_line(d, where, line, sizeof line);
    for (const char *w = va_arg(ap, const char *); w; w = va_arg(ap, const char *))
        ck_assert_msg(strstr(line, w), "\"%s\" lacks \"%s\"", line, w);
}

static void expect_line(const cc_diag *d, const char *where, ...)
{
    va_list ap;
    va_start(ap, where);
    expect_line_v(d, where, ap);
    va_end(ap);
}

/* Load with the built-in plugins and expect exactly one error, at `where`,
 * holding the words that follow (NULL-terminated). */
static void expect_error_sets(const char *yaml, const char *const *sets, size_t n_sets,
                              const char *where, ...)
{
    cc_plugin_registry *reg = cc_registry_new(cc_static_plugins);
    cc_model m;
    cc_diag d;
    int rc = load(reg, yaml, sets, n_sets, &m, &d);
    ck_assert_msg(rc == -1, "loaded although bad:\n%s", yaml);
    ck_assert_msg(d.errors == 1, "%d errors, expected 1:\n%s", d.errors, cc_diag_text(&d));
    ck_assert_ptr_null(m.source); /* a failed load leaves the model zeroed */
    ck_assert_ptr_null(m.mechanism[CC_KIND_CIL].config);
    va_list ap;
    va_start(ap, where);
    expect_line_v(&d, where, ap);
    va_end(ap);
    cc_diag_free(&d);
    cc_registry_free(reg);
}

#define EXPECT_ERROR(yaml, where, ...) expect_error_sets(yaml, NULL, 0, where, __VA_ARGS__, NULL)
#define EXPECT_SET_ERROR(yaml, set, where, ...)                                                    \
    do {                                                                                           \
        const char *const sets_[] = {set};                                                         \
        expect_error_sets(yaml, sets_, 1, where, __VA_ARGS__, NULL);                               \
    } while (0)

/* Load with the built-in plugins; the load must succeed. */
static void load_ok(const char *yaml, const char *const *sets, size_t n_sets, cc_model *m,
                    cc_plugin_registry **reg, cc_diag *d)
{
    *reg = cc_registry_new(cc_static_plugins);
    int rc = load(*reg, yaml, sets, n_sets, m, d);
    ck_assert_msg(rc == 0, "failed to load:\n%s\n%s", yaml, cc_diag_text(d));
    ck_assert_int_eq(d->errors, 0);
}

static void done(cc_model *m, cc_plugin_registry *reg, cc_diag *d)
{
    cc_model_free(m);
    cc_diag_free(d);
    cc_registry_free(reg);
}

static const cc_param_spec *param_spec(const cc_mechanism *mech, const char *name)
{
    for (size_t i = 0; i < mech->descriptor->n_params; i++)
        if (strcmp(mech->descriptor->params[i].name, name) == 0)
            return &mech->descriptor->params[i];
    ck_abort_msg("plugin '%s' has no parameter '%s'", mech->descriptor->name, name);
    return NULL;
}

static double real_param(const cc_mechanism *mech, const char *name)
{
    const cc_param_spec *p = param_spec(mech, name);
    ck_assert_int_eq(p->type, CC_PARAM_REAL);
    return *(const double *)((const char *)mech->config + p->offset);
}

static long int_param(const cc_mechanism *mech, const char *name)
{
    const cc_param_spec *p = param_spec(mech, name);
    ck_assert_int_eq(p->type, CC_PARAM_INT);
    return *(const long *)((const char *)mech->config + p->offset);
}

static int bool_param(const cc_mechanism *mech, const char *name)
{
    const cc_param_spec *p = param_spec(mech, name);
    ck_assert_int_eq(p->type, CC_PARAM_BOOL);
    return *(const int *)((const char *)mech->config + p->offset);
}

static const char *plugin_name(const cc_model *m, cc_kind k)
{
    return m->mechanism[k].descriptor->name;
}

/* ---- unknown keys, at every level ------------------------------------------ */

START_TEST(test_unknown_key_top)
{
    EXPECT_ERROR("cels: {count: 2}\n", SRC ":1:1: error: ", "unknown key 'cels'", "top level",
                 "did you mean 'cells'?");
    /* A field of a block written at the top level says where it belongs. */
    EXPECT_ERROR("name: x\nsteps: 100\n", SRC ":2:1: error: ", "unknown key 'steps'",
                 "belongs in 'run:'");
}
END_TEST

START_TEST(test_unknown_key_params)
{
    EXPECT_ERROR("params:\n  L0: 5\n  Fhs: 1\n", SRC ":3:3: error: ", "unknown key 'Fhs'",
                 "in 'params'", "did you mean 'F_hs'?");
    EXPECT_ERROR("params: {k_c: 1}\n", SRC ":1:10: error: ", "'k_c'", "'k_cc'");
}
END_TEST

START_TEST(test_unknown_key_cells)
{
    EXPECT_ERROR("cells: {cuont: 2}\n", SRC ":1:9: error: ", "unknown key 'cuont'", "in 'cells'",
                 "did you mean 'count'?");
}
END_TEST

START_TEST(test_unknown_key_run)
{
    EXPECT_ERROR("run:\n  steps: 10\n  stpes: 10\n", SRC ":3:3: error: ", "unknown key 'stpes'",
                 "in 'run'", "did you mean 'steps'?");
}
END_TEST

START_TEST(test_unknown_key_output)
{
    EXPECT_ERROR("output:\n  evry: 5\n", SRC ":2:3: error: ", "unknown key 'evry'", "in 'output'",
                 "did you mean 'every'?");
    /* Nothing close: the valid keys are listed. */
    EXPECT_ERROR("output:\n  zzzzzz: 5\n", SRC ":2:3: error: ", "'zzzzzz'", "path", "every",
                 "observables");
}
END_TEST

/* output.compression: the words, a level, and what is refused. */
START_TEST(test_compression_key)
{
    const char *yaml[] = {"output:\n  compression: default\n", "output:\n  compression: fast\n",
                          "output:\n  compression: none\n", "output:\n  compression: 7\n",
                          "name: x\n"};
    const int want[] = {CC_COMPRESSION_DEFAULT, CC_COMPRESSION_FAST, CC_COMPRESSION_NONE, 7,
                        CC_COMPRESSION_DEFAULT};
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++) {
        cc_model m;
        cc_diag d;
        cc_plugin_registry *reg;
        load_ok(yaml[i], NULL, 0, &m, &reg, &d);
        ck_assert_int_eq(m.compression, want[i]);
        done(&m, reg, &d);
    }
    EXPECT_ERROR("output:\n  compression: 13\n", SRC ":2:16: error: ", "'13'", "1 to 12");
    EXPECT_ERROR("output:\n  compression: 0\n", SRC ":2:16: error: ", "'0'", "1 to 12");
    EXPECT_ERROR("output:\n  compression: fastest\n", SRC ":2:16: error: ", "'fastest'",
                 "did you mean 'fast'?");
}
END_TEST

START_TEST(test_unknown_mechanism_kind)
{
    EXPECT_ERROR("mechanisms:\n  divison: none\n", SRC ":2:3: error: ", "unknown key 'divison'",
                 "in 'mechanisms'", "did you mean 'division'?");
}
END_TEST

START_TEST(test_unknown_plugin_parameter)
{
    EXPECT_ERROR("mechanisms:\n  boundary: {plugin: walls, relase_step: 10}\n",
                 SRC ":2:29: error: ", "plugin 'walls'", "boundary", "no parameter 'relase_step'",
                 "did you mean 'release_step'?");
    EXPECT_ERROR("mechanisms:\n  substrate:\n    plugin: gradient_k\n    k0: 0.5\n",
                 SRC ":4:5: error: ", "plugin 'gradient_k'", "'k0'", "did you mean 'k_0'?");
    EXPECT_ERROR("mechanisms:\n  boundary: {plugin: walls, zzzzzz: 1}\n",
                 SRC ":2:29: error: ", "'zzzzzz'", "left", "right", "release_step");
    /* A model parameter put in a plugin's block says where it belongs. */
    EXPECT_ERROR("mechanisms:\n  division: {plugin: tension_threshold, T_s: 2}\n",
                 SRC ":2:41: error: ", "plugin 'tension_threshold'", "'T_s'",
                 "belongs in 'params:'");
}
END_TEST

START_TEST(test_key_in_wrong_block)
{
    EXPECT_ERROR("params: {dt: 0.1}\n", SRC ":1:10: error: ", "unknown key 'dt' in 'params'",
                 "belongs in 'run:'");
    EXPECT_ERROR("run:\n  L0: 4\n", SRC ":2:3: error: ", "'L0' in 'run'", "belongs in 'params:'");
    EXPECT_ERROR("cells:\n  every: 3\n", SRC ":2:3: error: ", "'every' in 'cells'",
                 "belongs in 'output:'");
}
END_TEST

/* ---- types and ranges --------------------------------------------------------- */

START_TEST(test_wrong_type)
{
    EXPECT_ERROR("params: {L0: \"5\"}\n", SRC ":1:14: error: ", "'L0' must be a number",
                 "a string '5'");
    EXPECT_ERROR("params:\n  k: [1, 2]\n", SRC ":2:6: error: ", "'k' must be a number",
                 "a sequence");
    EXPECT_ERROR("run:\n  steps: {a: 1}\n", SRC ":2:10: error: ", "'steps' must be an integer",
                 "a mapping");
    EXPECT_ERROR("params: 5\n", SRC ":1:9: error: ", "'params' must be a mapping", "a number");
    EXPECT_ERROR("cells: {polarity: {a: 1}}\n", SRC ":1:19: error: ", "'polarity'", "a mapping");
    EXPECT_ERROR("run: {seed: -1}\n", SRC ":1:13: error: ", "'seed' must be an integer",
                 "18446744073709551615");
    EXPECT_ERROR("mechanisms:\n  speed_load: [linear_clutch]\n",
                 SRC ":2:15: error: ", "'speed_load' must be a mapping", "a sequence");
    EXPECT_ERROR("- 1\n- 2\n", SRC ":1:1: error: ", "a model must be a mapping", "a sequence");
}
END_TEST

START_TEST(test_out_of_range)
{
    EXPECT_ERROR("params:\n  L0: -1\n", SRC ":2:7: error: ", "'L0' = -1 is out of range",
                 "expected > 0");
    EXPECT_ERROR("params: {r_contr: 1}\n", SRC ":1:19: error: ", "'r_contr' = 1 is out of range",
                 "in (0, 1)");
    EXPECT_ERROR("params: {r_contr: 0}\n", SRC ":1:19: error: ", "'r_contr' = 0", "in (0, 1)");
    EXPECT_ERROR("params: {N_back: 0}\n", SRC ":1:18: error: ", "'N_back' = 0 is out of range",
                 "in [1, 1000000]");
    EXPECT_ERROR("run: {samples: 0}\n", SRC ":1:16: error: ", "'samples' = 0",
                 "in [1, 1000000000]");
    EXPECT_ERROR("mechanisms:\n  substrate: {plugin: gradient_k, k_min: 0}\n",
                 SRC ":2:42: error: ", "'k_min' = 0 is out of range", "> 0");
    /* Plugins read the parameters unchecked (plugin.h): the loader is where
     * a value no law can use is refused. */
    EXPECT_ERROR("params: {T_s: 0}\n", SRC ":1:15: error: ", "'T_s' = 0 is out of range", "> 0");
    EXPECT_ERROR("mechanisms: {cil: {plugin: relocate, F_CIL: 0}}\n",
                 SRC ":1:45: error: ", "'F_CIL' = 0 is out of range", "> 0");
}
END_TEST

START_TEST(test_not_finite)
{
    EXPECT_ERROR("params: {k: .nan}\n", SRC ":1:13: error: ", "'k' must be a finite number",
                 ".nan");
    EXPECT_ERROR("params: {k: .inf}\n", SRC ":1:13: error: ", "'k' must be a finite number",
                 ".inf");
    EXPECT_ERROR("params:\n  F_d: -.inf\n", SRC ":2:8: error: ", "'F_d' must be a finite number");
    EXPECT_ERROR("params: {T_s: 1e999}\n", SRC ":1:15: error: ", "'T_s' must be a finite number");
}
END_TEST

START_TEST(test_non_integer_count)
{
    EXPECT_ERROR("cells: {count: 2.5}\n", SRC ":1:16: error: ", "'count' must be an integer",
                 "2.5");
    EXPECT_ERROR("params:\n  N_front: 9.5\n", SRC ":2:12: error: ", "'N_front' must be an integer");
    EXPECT_ERROR("run: {steps: ten}\n", SRC ":1:14: error: ", "'steps' must be an integer",
                 "a string 'ten'");
    /* An integral value written with an exponent is an integer. */
    cc_model m;
    cc_diag d;
    cc_plugin_registry *reg;
    load_ok("run: {steps: 2e3}\ncells: {count: 3.0}\n", NULL, 0, &m, &reg, &d);
    ck_assert_int_eq(m.steps, 2000);
    ck_assert_int_eq(m.n_cells, 3);
    done(&m, reg, &d);
}
END_TEST

START_TEST(test_seed_integer_forms)
{
    /* YAML 1.2: a leading zero is decimal; 0x and 0o are hex and octal; the
     * whole 64-bit range is exact. */
    static const struct {
        const char *text;
        unsigned long long seed;
    } cases[] = {
        {"run: {seed: 010}\n", 10ULL},
        {"run: {seed: 0o17}\n", 15ULL},
        {"run: {seed: 0xff}\n", 255ULL},
        {"run: {seed: 18446744073709551615}\n", 18446744073709551615ULL},
        {"run: {seed: 9007199254740993}\n", 9007199254740993ULL}, /* 2^53 + 1 */
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        cc_model m;
        cc_diag d;
        cc_plugin_registry *reg;
        load_ok(cases[i].text, NULL, 0, &m, &reg, &d);
        ck_assert_msg(m.seed == cases[i].seed, "%s gave %llu", cases[i].text, m.seed);
        done(&m, reg, &d);
    }
    EXPECT_ERROR("run: {seed: 18446744073709551616}\n", SRC ":1:13: error: ", "'seed'");
    EXPECT_ERROR("run: {seed: 0x0x5}\n", SRC ":1:13: error: ", "'seed'", "0x0x5");
    EXPECT_ERROR("run: {seed: 0o8}\n", SRC ":1:13: error: ", "'seed'");
    EXPECT_ERROR("run: {integrator: midstpe}\n", SRC ":1:19: error: ", "'integrator'",
                 "held | midstep", "did you mean 'midstep'");
}
END_TEST

/* ---- plugins ------------------------------------------------------------------ */

START_TEST(test_unknown_plugin_static)
{
    EXPECT_ERROR("mechanisms:\n  cil: {plugin: relocat}\n",
                 SRC ":2:17: error: ", "unknown cil plugin 'relocat'", "relocate", "head_stop_only",
                 "none");
    EXPECT_ERROR("mechanisms: {division: nope}\n",
                 SRC ":1:24: error: ", "unknown division plugin 'nope'", "tension_threshold",
                 "constant_rate");
}
END_TEST

START_TEST(test_unknown_plugin_searched)
{
    unsetenv("CELLCLUTCH_PLUGIN_PATH");
    cc_plugin_registry *reg = cc_registry_new(NULL);
    const char *path = cc_registry_search_path(reg);
    ck_assert_ptr_nonnull(strstr(path, CC_BUILD_PLUGIN_DIR));
    cc_model m;
    cc_diag d;
    ck_assert_int_eq(load(reg, "mechanisms:\n  cil: {plugin: relocat}\n", NULL, 0, &m, &d), -1);
    ck_assert_int_eq(d.errors, 1);
    expect_line(&d, SRC ":2:17: error: ", "unknown cil plugin 'relocat'", "cil/relocat.so", path,
                "CELLCLUTCH_PLUGIN_PATH", "relocate", NULL);
    cc_diag_free(&d);
    cc_registry_free(reg);
}
END_TEST

START_TEST(test_missing_plugin_key)
{
    EXPECT_ERROR("mechanisms:\n  division: {rate: 1}\n",
                 SRC ":2:13: error: ", "'division' has no 'plugin:' key");
    EXPECT_ERROR("mechanisms: {division: ~}\n", SRC ":1:24: error: ", "'division' needs a plugin");
    EXPECT_ERROR("mechanisms: {cil: {plugin: \"\"}}\n",
                 SRC ":1:28: error: ", "'plugin' must be a non-empty string");
}
END_TEST

START_TEST(test_plugin_parameters)
{
    cc_model m;
    cc_diag d;
    cc_plugin_registry *reg;
    load_ok("mechanisms:\n"
            "  boundary: {plugin: walls, left: -40, release_step: 300}\n"
            "  substrate: {plugin: gradient_fd, F_min: 0.1}\n"
            "  division: none\n",
            NULL, 0, &m, &reg, &d);
    const cc_mechanism *walls = &m.mechanism[CC_KIND_BOUNDARY];
    ck_assert_str_eq(plugin_name(&m, CC_KIND_BOUNDARY), "walls");
    ck_assert_str_eq(walls->path, "(built in)");
    ck_assert_double_eq(real_param(walls, "left"), -40);
    ck_assert(isnan(real_param(walls, "right"))); /* optional and unset */
    ck_assert_int_eq(int_param(walls, "release_step"), 300);
    const cc_mechanism *fd = &m.mechanism[CC_KIND_SUBSTRATE];
    ck_assert_str_eq(plugin_name(&m, CC_KIND_SUBSTRATE), "gradient_fd");
    ck_assert_double_eq(real_param(fd, "F_min"), 0.1);
    ck_assert_double_eq(real_param(fd, "F_0"), 0.4);
    ck_assert_double_eq(real_param(fd, "slope"), 0.0015);
    ck_assert_str_eq(plugin_name(&m, CC_KIND_DIVISION), "none");
    done(&m, reg, &d);
    EXPECT_ERROR("mechanisms: {boundary: {plugin: walls, release_step: 2.5}}\n",
                 SRC ":1:54: error: ", "'release_step' must be an integer");
}
END_TEST

/* ---- cells ---------------------------------------------------------------------- */

START_TEST(test_polarity_list)
{
    EXPECT_ERROR("cells:\n  count: 3\n  polarity: [1, -1]\n",
                 SRC ":3:13: error: ", "the polarity list has 2 entries", "'count' is 3");
    EXPECT_ERROR("cells:\n  polarity: [1, 2, -1]\n",
                 SRC ":2:17: error: ", "polarity of cell 1 is 2",
                 "expected 1 (right) or -1 (left)");
    EXPECT_ERROR("cells: {polarity: []}\n", SRC ":1:19: error: ", "'polarity' list is empty");
    EXPECT_ERROR("cells: {polarity: splt}\n", SRC ":1:19: error: ", "'splt'",
                 "did you mean 'split'?");
    EXPECT_ERROR("cells: {polarity: sideways}\n", SRC ":1:19: error: ", "'sideways'",
                 "random | split | all_left | all_right");

    cc_model m;
    cc_diag d;
    cc_plugin_registry *reg;
    /* Without a count the list gives it. */
    load_ok("cells:\n  polarity: [1, -1, -1]\n", NULL, 0, &m, &reg, &d);
    ck_assert_int_eq(m.n_cells, 3);
    ck_assert_int_eq(m.polarity, CC_POLARITY_LIST);
    ck_assert_int_eq(m.polarity_list[0], 1);
    ck_assert_int_eq(m.polarity_list[1], -1);
    ck_assert_int_eq(m.polarity_list[2], -1);
    done(&m, reg, &d);
    load_ok("cells: {count: 4, polarity: split}\n", NULL, 0, &m, &reg, &d);
    ck_assert_int_eq(m.polarity, CC_POLARITY_SPLIT);
    ck_assert_ptr_null(m.polarity_list);
    done(&m, reg, &d);
}
END_TEST

START_TEST(test_spacing_overlap)
{
    EXPECT_ERROR("cells:\n  count: 2\n  spacing: 9.5\n", SRC ":3:12: error: ", "overlap",
                 "spacing 9.5", "expected spacing > 10");
    /* The bound follows L0. */
    EXPECT_ERROR("params: {L0: 6}\ncells: {count: 2, spacing: 11.5}\n",
                 SRC ":2:28: error: ", "2 L0 = 12", "expected spacing > 12");
    cc_model m;
    cc_diag d;
    cc_plugin_registry *reg;
    load_ok("cells: {count: 2, spacing: 10.5}\n", NULL, 0, &m, &reg, &d);
    ck_assert_double_eq(m.spacing, 10.5);
    done(&m, reg, &d);
}
END_TEST

/* ---- YAML ----------------------------------------------------------------------- */

START_TEST(test_duplicate_key)
{
    EXPECT_ERROR("params:\n  k: 1\n  K: 10\n  k: 2\n", SRC ":4:3: error: ", "duplicate key 'k'",
                 "first given at line 2, column 3");
    EXPECT_ERROR("run: {steps: 1}\nrun: {steps: 2}\n", SRC ":2:1: error: ", "duplicate key 'run'",
                 "line 1, column 1");
}
END_TEST

START_TEST(test_syntax_error)
{
    /* The ':' of a key indented deeper than its siblings. */
    EXPECT_ERROR("params:\n  k: 1\n   L0: 5\n", SRC ":3:6: error: ", "YAML syntax error",
                 "mapping values are not allowed");
    /* An unterminated quote: the end of the text, and where the quote began. */
    EXPECT_ERROR("name: \"abc\n", SRC ":2:1: error: ", "YAML syntax error",
                 "quoted scalar at line 1, column 7");
    EXPECT_ERROR("run: {steps: 1\n", SRC ":2:1: error: ", "YAML syntax error",
                 "flow mapping at line 1, column 6");
    /* An alias is refused where it stands; the key it was for is then null. */
    cc_plugin_registry *reg = cc_registry_new(cc_static_plugins);
    cc_model m;
    cc_diag d;
    ck_assert_int_eq(load(reg, "params: {k: 1}\nname: *b\n", NULL, 0, &m, &d), -1);
    expect_line(&d, SRC ":2:7: error: ", "YAML aliases (*b) are not supported", NULL);
    cc_diag_free(&d);
    cc_registry_free(reg);
}
END_TEST

/* ---- defaults --------------------------------------------------------------------- */

static void assert_paper_defaults(const cc_model *m)
{
    const cc_params *P = &m->params;
    ck_assert_double_eq(P->L0, 5);
    ck_assert_double_eq(P->v_f, 5);
    ck_assert_double_eq(P->r_contr, 0.2);
    ck_assert_double_eq(P->T_s, 10);
    ck_assert_double_eq(P->F_hs, 1.5);
    ck_assert_double_eq(P->l0, 5);
    ck_assert_double_eq(P->k_cc, 1);
    ck_assert_double_eq(P->k, 1);
    ck_assert_double_eq(P->K, 10);
    ck_assert_double_eq(P->F_d, 0.75);
    ck_assert_int_eq(P->N_back, 8);
    ck_assert_int_eq(P->N_front, 10);
    ck_assert_uint_eq(P->size, sizeof(cc_params));
    ck_assert_int_eq(m->n_cells, 1);
    ck_assert_double_eq(m->spacing, 15);
    ck_assert_int_eq(m->polarity, CC_POLARITY_RANDOM);
    ck_assert_ptr_null(m->polarity_list);
    ck_assert_int_eq(m->steps, 20000);
    ck_assert_double_eq(m->dt, 0.01);
    ck_assert_uint_eq(m->seed, 1);
    ck_assert_int_eq(m->samples, 1);
    ck_assert_int_eq(m->probability, CC_PROBABILITY_LINEAR);
    ck_assert_ptr_null(m->output_path);
    ck_assert_int_eq(m->record_every, 10);
    ck_assert_uint_eq(m->observables, CC_OBS_ALL | CC_OBS_ANCHORS | CC_OBS_GRID);
    ck_assert_str_eq(plugin_name(m, CC_KIND_SPEED_LOAD), "linear_clutch");
    ck_assert_str_eq(plugin_name(m, CC_KIND_CIL), "relocate");
    ck_assert_str_eq(plugin_name(m, CC_KIND_DIVISION), "none");
    ck_assert_str_eq(plugin_name(m, CC_KIND_BOUNDARY), "free");
    ck_assert_str_eq(plugin_name(m, CC_KIND_SUBSTRATE), "uniform");
    for (int k = 0; k < CC_KIND_COUNT; k++)
        ck_assert_ptr_nonnull(m->mechanism[k].config);
    ck_assert_str_eq(m->sets, "");
}

START_TEST(test_empty_file_defaults)
{
    static const char *const texts[] = {"", "# only a comment\n", "---\n", "~\n",
                                        "params:\ncells:\nrun:\noutput:\nmechanisms:\n"};
    for (size_t i = 0; i < sizeof texts / sizeof texts[0]; i++) {
        cc_model m;
        cc_diag d;
        cc_plugin_registry *reg;
        load_ok(texts[i], NULL, 0, &m, &reg, &d);
        assert_paper_defaults(&m);
        /* What the plugin checks and tests are given as Table 1 is what a
         * model runs with. */
        cc_params P = cc_model_default_params();
        cc_model defaults = m;
        defaults.params = P;
        assert_paper_defaults(&defaults);
        ck_assert_str_eq(m.name, "m"); /* the base name of m.yaml */
        ck_assert_str_eq(m.source, SRC);
        ck_assert_str_eq(m.text, texts[i]);
        ck_assert_int_eq(d.warnings, 0);
        done(&m, reg, &d);
    }
}
END_TEST

/* Combinations: N_back >= N_front and T_div > T_s load, with a warning that
 * says what follows; a cluster too big for memory is refused before any
 * allocation, with the estimate. */
START_TEST(test_combinations)
{
    cc_model m;
    cc_diag d;
    cc_plugin_registry *reg;
    load_ok("params:\n  N_back: 10\n  N_front: 10\n", NULL, 0, &m, &reg, &d);
    ck_assert_int_eq(d.warnings, 1);
    expect_line(&d, SRC ":2:11: warning: ", "N_back = 10 is not below N_front = 10",
                "as many adhesions as the front", NULL);
    done(&m, reg, &d);
    /* The plugin's own warning, from its create, at the place of its key. */
    load_ok("params: {T_s: 10}\nmechanisms: {division: {plugin: tension_threshold, T_div: 12}}\n",
            NULL, 0, &m, &reg, &d);
    ck_assert_int_eq(d.warnings, 0);
    ck_assert_int_eq(cc_model_warnings(&m, &d), 1);
    expect_line(&d, SRC ":2:59: warning: ", "division plugin 'tension_threshold'",
                "T_div = 12 nN exceeds the stall tension", NULL);
    done(&m, reg, &d);
    /* The deprecated spelling: a warning naming the new key, then the same
     * warning of the plugin at the old key's value. */
    load_ok("params: {T_s: 10, T_div: 12}\nmechanisms: {division: tension_threshold}\n", NULL, 0,
            &m, &reg, &d);
    ck_assert_int_eq(d.warnings, 1);
    expect_line(&d, SRC ":1:19: warning: ", "'params.T_div' is deprecated",
                "'mechanisms.division.T_div'", NULL);
    ck_assert_int_eq(cc_model_warnings(&m, &d), 1);
    expect_line(&d, SRC ":1:26: warning: ", "T_div = 12 nN exceeds the stall tension", NULL);
    done(&m, reg, &d);
    EXPECT_ERROR("cells: {count: 10000000}\nparams: {N_back: 400, N_front: 500}\n",
                 SRC ":1:16: error: ", "10000000 cells would need about", "GB of state");
}
END_TEST

/* The rate of the model's division plugin for a cell of tension T. */
static double division_rate_at(const cc_model *m, double T)
{
    const cc_mechanism *mech = &m->mechanism[CC_KIND_DIVISION];
    const cc_plugin_descriptor *desc = mech->descriptor;
    cc_host host = {.size = sizeof host};
    void *inst = mech->config;
    cc_error err = {{0}};
    if (desc->create)
        ck_assert_int_eq(desc->create(mech->config, &m->params, &host, &inst, &err), 0);
    double L = 5, x = 0, rate = -1;
    cc_cells_view v = {.size = sizeof v, .n = 1, .x = &x, .half_length = &L, .tension = &T};
    ((const cc_division_ops *)desc->ops)->rate(inst, &v, &rate);
    if (desc->create && desc->destroy) desc->destroy(inst);
    return rate;
}

START_TEST(test_computed_defaults)
{
    cc_model m;
    cc_diag d;
    cc_plugin_registry *reg;
    /* T_div = 0.99 T_s (computed by the plugin's create) and spacing = 2 L0
     * + l0, from the values given. */
    load_ok("params: {T_s: 20, L0: 4, l0: 3}\ncells: {count: 2}\nmechanisms: {division: "
            "tension_threshold}\n",
            NULL, 0, &m, &reg, &d);
    ck_assert_double_eq(division_rate_at(&m, 19.8 * (1 + 1e-9)), 1);
    ck_assert_double_eq(division_rate_at(&m, 19.8 * (1 - 1e-9)), 0);
    ck_assert_double_eq(m.spacing, 11);
    done(&m, reg, &d);
    /* Given values are kept. */
    load_ok("params: {T_s: 20}\ncells: {spacing: 30}\nmechanisms: {division: {plugin: "
            "tension_threshold, T_div: 5, k_div: 0.25}}\n",
            NULL, 0, &m, &reg, &d);
    ck_assert_double_eq(division_rate_at(&m, 5), 0.25);
    ck_assert_double_eq(division_rate_at(&m, 4.99), 0);
    ck_assert_double_eq(m.spacing, 30);
    done(&m, reg, &d);
    /* The same through --set, in the new spelling and in the old one. */
    const char *const sets[] = {"params.T_s=4", "params.l0=10",
                                "mechanisms.division.plugin=tension_threshold",
                                "mechanisms.division.k_div=3"};
    load_ok("", sets, 4, &m, &reg, &d);
    ck_assert_double_eq(division_rate_at(&m, 3.96 * (1 + 1e-9)), 3);
    ck_assert_double_eq(division_rate_at(&m, 3.96 * (1 - 1e-9)), 0);
    ck_assert_double_eq(m.spacing, 20);
    ck_assert_int_eq(d.warnings, 0);
    done(&m, reg, &d);
    const char *const old[] = {"mechanisms.division.plugin=tension_threshold", "params.k_div=3"};
    load_ok("", old, 2, &m, &reg, &d);
    ck_assert_double_eq(division_rate_at(&m, 10), 3);
    ck_assert_int_eq(d.warnings, 1);
    expect_line(&d, "--set params.k_div=3", "'params.k_div' is deprecated",
                "'mechanisms.division.k_div'", NULL);
    done(&m, reg, &d);
    /* An old key the chosen plugin does not declare says which plugin takes it. */
    EXPECT_ERROR("params: {K_prime: 2}\nmechanisms: {cil: head_stop_only}\n",
                 SRC ":1:10: error: ", "'params.K_prime' is no longer a model parameter",
                 "mechanisms.cil.K_prime",
                 "cil plugin 'head_stop_only' takes no parameter 'K_prime'");
    /* An old key from --set overrides the new key of the file. */
    const char *const over[] = {"params.T_div=12"};
    load_ok("mechanisms: {division: {plugin: tension_threshold, T_div: 4}}\n", over, 1, &m, &reg,
            &d);
    ck_assert_double_eq(division_rate_at(&m, 11.9), 0);
    ck_assert_double_eq(division_rate_at(&m, 12), 1);
    done(&m, reg, &d);
    /* Given in both places of the file. */
    EXPECT_ERROR("params: {K_prime: 2}\nmechanisms: {cil: {plugin: relocate, K_prime: 3}}\n",
                 SRC ":1:10: error: ", "both given");
}
END_TEST

START_TEST(test_several_errors_one_pass)
{
    cc_plugin_registry *reg = cc_registry_new(cc_static_plugins);
    cc_model m;
    cc_diag d;
    const char *yaml = "params:\n"
                       "  Fhs: 1\n"
                       "  L0: -2\n"
                       "run:\n"
                       "  steps: 1.5\n"
                       "cells: {count: 0}\n"
                       "mechanisms:\n"
                       "  cil: nosuch\n";
    ck_assert_int_eq(load(reg, yaml, NULL, 0, &m, &d), -1);
    ck_assert_msg(d.errors == 5, "%d errors:\n%s", d.errors, cc_diag_text(&d));
    expect_line(&d, SRC ":2:3: error: ", "'Fhs'", "'F_hs'", NULL);
    expect_line(&d, SRC ":3:7: error: ", "'L0' = -2", NULL);
    expect_line(&d, SRC ":5:10: error: ", "'steps' must be an integer", NULL);
    expect_line(&d, SRC ":6:16: error: ", "'count' = 0", NULL);
    expect_line(&d, SRC ":8:8: error: ", "unknown cil plugin 'nosuch'", NULL);
    /* A duplicate key does not stop the rest of the checks. */
    cc_diag_free(&d);
    ck_assert_int_eq(load(reg, "run: {steps: 1, steps: 2}\nparams: {k: -1}\n", NULL, 0, &m, &d),
                     -1);
    ck_assert_int_eq(d.errors, 2);
    expect_line(&d, SRC ":1:17: error: ", "duplicate key 'steps'", NULL);
    expect_line(&d, SRC ":2:13: error: ", "'k' = -1", NULL);
    cc_diag_free(&d);
    cc_registry_free(reg);
}
END_TEST

/* ---- model files -------------------------------------------------------------------- */

START_TEST(test_load_files)
{
    cc_plugin_registry *reg = cc_registry_new(cc_static_plugins);
    cc_model m;
    cc_diag d = {0};
    ck_assert_int_eq(
        cc_model_load_file(&m, CC_SOURCE_DIR "/models/two_cells_head_on.yaml", NULL, 0, reg, &d),
        0);
    ck_assert_str_eq(m.name, "two_cells_head_on");
    ck_assert_int_eq(m.n_cells, 2);
    ck_assert_int_eq(m.polarity, CC_POLARITY_LIST);
    ck_assert_int_eq(m.polarity_list[0], 1);
    ck_assert_int_eq(m.polarity_list[1], -1);
    ck_assert_int_eq(m.steps, 10000);
    cc_model_free(&m);
    ck_assert_int_eq(
        cc_model_load_file(&m, CC_SOURCE_DIR "/models/cluster50_random.yaml", NULL, 0, reg, &d), 0);
    ck_assert_int_eq(m.n_cells, 50);
    ck_assert_int_eq(m.polarity, CC_POLARITY_RANDOM);
    cc_model_free(&m);
    ck_assert_int_eq(d.errors, 0);

    /* The embedded default is the 50-cell cluster. */
    ck_assert_int_eq(
        cc_model_load_text(&m, "<embedded>", cc_model_default_text(), NULL, 0, reg, &d), 0);
    ck_assert_int_eq(m.n_cells, 50);
    cc_model_free(&m);

    ck_assert_int_eq(cc_model_load_file(&m, "/nonexistent/x.yaml", NULL, 0, reg, &d), -1);
    expect_line(&d, "/nonexistent/x.yaml: error: ", "cannot open the model file", NULL);
    ck_assert_ptr_null(m.source);
    cc_diag_free(&d);

    /* Errors in a file name the file. */
    char path[] = "/tmp/check_model_XXXXXX";
    int fd = mkstemp(path);
    ck_assert_int_ge(fd, 0);
    FILE *f = fdopen(fd, "w");
    fputs("name: bad\nparams:\n  v_f: 0\n", f);
    fclose(f);
    ck_assert_int_eq(cc_model_load_file(&m, path, NULL, 0, reg, &d), -1);
    char where[128];
    snprintf(where, sizeof where, "%s:3:8: error: ", path);
    expect_line(&d, where, "'v_f' = 0 is out of range", NULL);
    remove(path);
    cc_diag_free(&d);
    cc_registry_free(reg);
}
END_TEST

/* ---- --set -------------------------------------------------------------------------- */

START_TEST(test_set_overrides)
{
    cc_model m;
    cc_diag d;
    cc_plugin_registry *reg;
    const char *yaml = "params: {k: 1, T_s: 10}\n"
                       "cells: {count: 2, polarity: [1, -1]}\n"
                       "run: {steps: 100, detach_probability: linear}\n"
                       "output: {every: 5}\n"
                       "mechanisms:\n"
                       "  boundary: {plugin: walls, release_step: 50}\n";
    const char *const sets[] = {"params.k=2.5",
                                "params.N_back=4",
                                "cells.polarity=[1, 1, -1]",
                                "cells.count=3",
                                "run.steps=200",
                                "run.detach_probability=exact",
                                "run.integrator=midstep",
                                "run.seed=42",
                                "output.every=1",
                                "output.substrate=[grid]",
                                "output.observables=[events]",
                                "mechanisms.boundary.release_step=7",
                                "mechanisms.boundary.right=80",
                                "mechanisms.substrate.plugin=gradient_k",
                                "mechanisms.substrate.slope=0.01"};
    load_ok(yaml, sets, sizeof sets / sizeof sets[0], &m, &reg, &d);
    ck_assert_double_eq(m.params.k, 2.5);
    ck_assert_double_eq(m.params.T_s, 10);
    ck_assert_int_eq(m.params.N_back, 4);
    ck_assert_int_eq(m.n_cells, 3);
    ck_assert_int_eq(m.polarity_list[1], 1);
    ck_assert_int_eq(m.polarity_list[2], -1);
    ck_assert_int_eq(m.steps, 200);
    ck_assert_int_eq(m.probability, CC_PROBABILITY_EXACT);
    ck_assert_int_eq(m.integrator, CC_INTEGRATOR_MIDSTEP);
    ck_assert_uint_eq(m.seed, 42);
    ck_assert_int_eq(m.record_every, 1);
    /* each list sets its own bits and leaves the other's */
    ck_assert_uint_eq(m.observables, CC_OBS_EVENTS | CC_OBS_GRID);
    ck_assert_str_eq(plugin_name(&m, CC_KIND_BOUNDARY), "walls");
    ck_assert_int_eq(int_param(&m.mechanism[CC_KIND_BOUNDARY], "release_step"), 7);
    ck_assert_double_eq(real_param(&m.mechanism[CC_KIND_BOUNDARY], "right"), 80);
    ck_assert_str_eq(plugin_name(&m, CC_KIND_SUBSTRATE), "gradient_k");
    ck_assert_double_eq(real_param(&m.mechanism[CC_KIND_SUBSTRATE], "slope"), 0.01);
    ck_assert_double_eq(real_param(&m.mechanism[CC_KIND_SUBSTRATE], "k_0"), 0.4);
    ck_assert_int_eq(d.warnings, 0);
    done(&m, reg, &d);
}
END_TEST

START_TEST(test_set_swaps_plugin)
{
    cc_model m;
    cc_diag d;
    cc_plugin_registry *reg;
    const char *const to_threshold[] = {"mechanisms.division.plugin=tension_threshold"};
    /* The long form, the shorthand `division: none`, and no block at all. */
    static const char *const texts[] = {"mechanisms:\n  division: {plugin: none}\n",
                                        "mechanisms:\n  division: none\n", ""};
    for (size_t i = 0; i < sizeof texts / sizeof texts[0]; i++) {
        load_ok(texts[i], to_threshold, 1, &m, &reg, &d);
        ck_assert_str_eq(plugin_name(&m, CC_KIND_DIVISION), "tension_threshold");
        ck_assert_str_eq(plugin_name(&m, CC_KIND_CIL), "relocate");
        done(&m, reg, &d);
    }
    /* Swapping drops the old plugin's parameters from the file, with a
     * warning that names them, and takes the new one's. */
    const char *const to_ring[] = {"mechanisms.boundary.plugin=ring",
                                   "mechanisms.boundary.close_step=50"};
    load_ok("mechanisms:\n  boundary: {plugin: walls, release_step: 100}\n", to_ring, 2, &m, &reg,
            &d);
    ck_assert_str_eq(plugin_name(&m, CC_KIND_BOUNDARY), "ring");
    ck_assert_int_eq(int_param(&m.mechanism[CC_KIND_BOUNDARY], "close_step"), 50);
    ck_assert_int_eq(d.warnings, 1);
    expect_line(&d, "--set mechanisms.boundary.plugin=ring:1:34: warning: ", "'walls' to 'ring'",
                "release_step", "line 2 of " SRC, NULL);
    done(&m, reg, &d);
    /* A parameter of the shorthand's plugin through --set. */
    const char *const release[] = {"mechanisms.boundary.release_step=9"};
    load_ok("mechanisms: {boundary: walls}\n", release, 1, &m, &reg, &d);
    ck_assert_str_eq(plugin_name(&m, CC_KIND_BOUNDARY), "walls");
    ck_assert_int_eq(int_param(&m.mechanism[CC_KIND_BOUNDARY], "release_step"), 9);
    done(&m, reg, &d);
    /* Setting the whole kind to a name. */
    const char *const whole[] = {"mechanisms.cil=none"};
    load_ok("mechanisms:\n  cil: {plugin: relocate}\n", whole, 1, &m, &reg, &d);
    ck_assert_str_eq(plugin_name(&m, CC_KIND_CIL), "none");
    done(&m, reg, &d);
}
END_TEST

START_TEST(test_set_errors)
{
    EXPECT_SET_ERROR("", "params.k", "--set params.k:1:7: error: ", "expected KEY=VALUE");
    EXPECT_SET_ERROR("", "=3", "--set =3:1:7: error: ", "expected KEY=VALUE");
    EXPECT_SET_ERROR("", "params..k=3", "--set params..k=3:1:14: error: ", "empty key");
    EXPECT_SET_ERROR("", "params.Fhs=1", "--set params.Fhs=1:1:14: error: ", "unknown key 'Fhs'",
                     "did you mean 'F_hs'?");
    EXPECT_SET_ERROR("run: {steps: 5}\n", "run.stpes=5",
                     "--set run.stpes=5:1:11: error: ", "unknown key 'stpes'",
                     "did you mean 'steps'?");
    EXPECT_SET_ERROR("", "params.dt=0.1", "--set params.dt=0.1:1:14: error: ", "'dt'",
                     "belongs in 'run:'");
    EXPECT_SET_ERROR("", "mechanisms.divison.plugin=none",
                     "--set mechanisms.divison.plugin=none:1:18: error: ", "'divison'",
                     "did you mean 'division'?");
    EXPECT_SET_ERROR("params: {L0: 5}\n", "params.L0=-1",
                     "--set params.L0=-1:1:17: error: ", "'L0' = -1 is out of range", "> 0");
    EXPECT_SET_ERROR("", "params.L0=\"5\"",
                     "--set params.L0=\"5\":1:17: error: ", "'L0' must be a number");
    EXPECT_SET_ERROR("", "params.k=", "--set params.k=:1:16: error: ", "'k' must be a number",
                     "null");
    EXPECT_SET_ERROR(
        "", "mechanisms.cil.plugin=nosuch",
        "--set mechanisms.cil.plugin=nosuch:1:29: error: ", "unknown cil plugin 'nosuch'");
    EXPECT_SET_ERROR("", "cells.count=3.5",
                     "--set cells.count=3.5:1:19: error: ", "'count' must be an integer");
    /* A syntax error in the value points inside the option. */
    EXPECT_SET_ERROR("", "params.k=[1", "--set params.k=[1:1:18: error: ", "YAML syntax error",
                     "line 1, column 16");
    /* Setting below a scalar names the scalar's place in the file (which
     * is itself reported as not a mapping). */
    cc_plugin_registry *reg = cc_registry_new(cc_static_plugins);
    cc_model m;
    cc_diag d;
    const char *const below[] = {"params.k=1"};
    ck_assert_int_eq(load(reg, "params: 5\n", below, 1, &m, &d), -1);
    ck_assert_int_eq(d.errors, 2);
    expect_line(&d, "--set params.k=1:1:7: error: ",
                "'params' is a number (" SRC ":1:9), not a mapping", NULL);
    cc_diag_free(&d);
    cc_registry_free(reg);
    /* An override that breaks a cross-field rule is reported at its value. */
    EXPECT_SET_ERROR("cells: {count: 2}\n", "cells.spacing=4",
                     "--set cells.spacing=4:1:21: error: ", "overlap");
}
END_TEST

/* ---- broken plugin files (dlopen) ---------------------------------------------------- */

/* Load a speed_load plugin named by `spec` with the searching registry and
 * expect one error at its value that holds every word given. */
static void expect_plugin_error(const char *spec, ...)
{
    unsetenv("CELLCLUTCH_PLUGIN_PATH");
    cc_plugin_registry *reg = cc_registry_new(NULL);
    char yaml[1024];
    snprintf(yaml, sizeof yaml, "mechanisms:\n  speed_load:\n    plugin: %s\n", spec);
    cc_model m;
    cc_diag d;
    ck_assert_int_eq(load(reg, yaml, NULL, 0, &m, &d), -1);
    ck_assert_msg(d.errors == 1, "%d errors:\n%s", d.errors, cc_diag_text(&d));
    va_list ap;
    va_start(ap, spec);
    expect_line_v(&d, SRC ":3:13: error: ", ap);
    va_end(ap);
    cc_diag_free(&d);
    cc_registry_free(reg);
}

#define TP CC_TEST_PLUGIN_DIR "/"

START_TEST(test_plugin_file_missing)
{
    expect_plugin_error(TP "missing.so", "speed_load plugin '" TP "missing.so'",
                        "file " TP "missing.so not found", NULL);
}
END_TEST

START_TEST(test_plugin_no_entry)
{
    expect_plugin_error(TP "no_entry.so", "speed_load plugin '" TP "no_entry.so'",
                        TP "no_entry.so does not export the symbol cc_plugin_entry", NULL);
}
END_TEST

START_TEST(test_plugin_abi_mismatch)
{
    expect_plugin_error(TP "abi_mismatch.so", "speed_load plugin '" TP "abi_mismatch.so'",
                        TP "abi_mismatch.so was built for ABI 99", "ABI 2", NULL);
    /* Found by name on the search path (the test executable's plugins/
     * folder), the message gives the file it found. */
    expect_plugin_error("abi_mismatch", "speed_load plugin 'abi_mismatch'",
                        TP "abi_mismatch.so was built for ABI 99", NULL);
}
END_TEST

START_TEST(test_plugin_wrong_kind)
{
    expect_plugin_error(TP "wrong_kind.so", "speed_load plugin '" TP "wrong_kind.so'",
                        TP "wrong_kind.so is a cil plugin ('wrong_kind'), not a speed_load plugin",
                        NULL);
}
END_TEST

START_TEST(test_plugin_bad_schema)
{
    expect_plugin_error(TP "bad_schema.so", "speed_load plugin '" TP "bad_schema.so'",
                        TP "bad_schema.so has an invalid schema", "'gain'", "default 20", "[0, 10]",
                        NULL);
    expect_plugin_error(TP "small_descriptor.so", "speed_load plugin '" TP "small_descriptor.so'",
                        TP "small_descriptor.so has a descriptor of 16 bytes", NULL);
    /* An operation table below the kind's ABI 2.0 minimum: refused with the
     * plugin, its path and both sizes. */
    char sizes[128];
    snprintf(sizes, sizeof sizes, "operation table of %zu bytes is smaller than the %zu",
             offsetof(cc_speed_load_ops, speed), (size_t)CC_SPEED_LOAD_OPS_SIZE_V2_0);
    expect_plugin_error(TP "short_ops_table.so", TP "short_ops_table.so",
                        "speed_load plugin 'short_ops_table'", sizes, NULL);
}
END_TEST

START_TEST(test_plugin_file_parameters)
{
    /* A sound plugin from a file: its schema validates its block. */
    unsetenv("CELLCLUTCH_PLUGIN_PATH");
    cc_plugin_registry *reg = cc_registry_new(NULL);
    cc_model m;
    cc_diag d;
    ck_assert_int_eq(
        load(reg, "mechanisms:\n  speed_load: {plugin: " TP "test_speed.so, gain: 2, clamp: off}\n",
             NULL, 0, &m, &d),
        0);
    const cc_mechanism *sl = &m.mechanism[CC_KIND_SPEED_LOAD];
    ck_assert_str_eq(sl->descriptor->name, "test_speed");
    ck_assert_str_eq(sl->path, TP "test_speed.so");
    ck_assert_double_eq(real_param(sl, "gain"), 2);
    ck_assert_int_eq(bool_param(sl, "clamp"), 0);
    ck_assert_int_eq(int_param(sl, "order"), CC_PARAM_UNSET_INT);
    /* The shipped plugins come from the build's plugin folder. */
    ck_assert_str_eq(m.mechanism[CC_KIND_CIL].path, CC_BUILD_PLUGIN_DIR "/cil/relocate.so");
    cc_model_free(&m);
    cc_diag_free(&d);

    const char *line2 = "  speed_load: {plugin: " TP "test_speed.so, gain: 0, clamp: 2}\n";
    char yaml[1024], where[64];
    snprintf(yaml, sizeof yaml, "mechanisms:\n%s", line2);
    ck_assert_int_eq(load(reg, yaml, NULL, 0, &m, &d), -1);
    ck_assert_int_eq(d.errors, 2);
    snprintf(where, sizeof where, SRC ":2:%d: error: ", (int)(strstr(line2, "0,") - line2) + 1);
    expect_line(&d, where, "'gain' = 0 is out of range", "in (0, 10]", NULL);
    snprintf(where, sizeof where, SRC ":2:%d: error: ", (int)(strstr(line2, "2}") - line2) + 1);
    expect_line(&d, where, "'clamp' of plugin 'test_speed' must be true or false", NULL);
    cc_diag_free(&d);
    /* path.so:name picks one descriptor of a file holding several. */
    ck_assert_int_eq(load(reg, "mechanisms: {speed_load: " TP "test_speed.so:test_speed_env}\n",
                          NULL, 0, &m, &d),
                     0);
    ck_assert_str_eq(m.mechanism[CC_KIND_SPEED_LOAD].descriptor->name, "test_speed_env");
    cc_model_free(&m);
    cc_diag_free(&d);
    cc_registry_free(reg);
}
END_TEST

START_TEST(test_plugin_create_fails)
{
    /* The schema is sound, so the model loads; create refuses it when the
     * sample is made, and the message names the plugin, its file and why. */
    unsetenv("CELLCLUTCH_PLUGIN_PATH");
    cc_plugin_registry *reg = cc_registry_new(NULL);
    cc_model m;
    cc_diag d;
    ck_assert_int_eq(load(reg,
                          "mechanisms:\n  speed_load: {plugin: " TP "create_fails.so, limit: 3}\n",
                          NULL, 0, &m, &d),
                     0);
    cc_error err = {{0}};
    cc_sim *sim = cc_sim_create(&m, m.seed, 0, 0, &err);
    ck_assert_ptr_null(sim);
    ck_assert_ptr_nonnull(strstr(err.message, "speed_load plugin 'create_fails'"));
    ck_assert_ptr_nonnull(strstr(err.message, TP "create_fails.so"));
    ck_assert_ptr_nonnull(strstr(err.message, "limit 3 must exceed T_s"));
    cc_model_free(&m);
    cc_diag_free(&d);
    cc_registry_free(reg);

    /* A shipped plugin's cross-field rule works the same way. */
    cc_plugin_registry *sreg;
    load_ok("cells: {count: 3}\n"
            "mechanisms: {boundary: {plugin: ring, close_step: 5, circumference: 100}}\n",
            NULL, 0, &m, &sreg, &d);
    sim = cc_sim_create(&m, m.seed, 0, 0, &err);
    ck_assert_ptr_null(sim);
    ck_assert_ptr_nonnull(strstr(err.message, "boundary plugin 'ring'"));
    ck_assert_ptr_nonnull(strstr(err.message, "create failed"));
    done(&m, sreg, &d);
}
END_TEST

/* ---- hostile model text ------------------------------------------------------ */

/* Write `len` bytes of `text` to a new temporary file; its path, malloc'd. */
static char *write_temp_model(const char *text, size_t len)
{
    char *path = strdup("/tmp/check_model_XXXXXX");
    int fd = mkstemp(path);
    ck_assert_int_ge(fd, 0);
    FILE *f = fdopen(fd, "wb");
    ck_assert_uint_eq(fwrite(text, 1, len, f), len);
    ck_assert_int_eq(fclose(f), 0);
    return path;
}

/* cc_model_read_file on those bytes: the text, or NULL with d's first line
 * starting with the path and holding `want`. */
static char *read_bytes(const char *text, size_t len, const char *where, const char *want)
{
    char *path = write_temp_model(text, len);
    cc_diag d = {0};
    char *got = cc_model_read_file(path, &d);
    if (want) {
        ck_assert_ptr_null(got);
        char prefix[256];
        snprintf(prefix, sizeof prefix, "%s%s", path, where);
        expect_line(&d, prefix, want, NULL);
    }
    cc_diag_free(&d);
    unlink(path);
    free(path);
    return got;
}

START_TEST(test_model_size_limit)
{
    size_t limit = CC_MODEL_MAX_BYTES;
    char *big = malloc(limit + 1);
    memset(big, '#', limit + 1);
    memcpy(big, "name: big\n", 10);
    char *at = read_bytes(big, limit, "", NULL);
    ck_assert_ptr_nonnull(at);
    ck_assert_uint_eq(strlen(at), limit);
    free(at);
    big[limit - 1] = '\n'; /* the byte past the limit starts line 3 */
    ck_assert_ptr_null(read_bytes(big, limit + 1, ":3:1: error: ", "larger than 67108864 bytes"));
    free(big);
}
END_TEST

START_TEST(test_bad_bytes_positioned)
{
    /* a NUL byte: its line and column */
    static const char nul[] = "name: ok\nrun:\n  st\0eps: 10\n";
    ck_assert_ptr_null(read_bytes(nul, sizeof nul - 1, ":3:5: error: ", "a NUL byte"));

    /* invalid UTF-8 and a control character: the column counts characters */
    EXPECT_ERROR("name: ok\nrun:\n  steps: 10 # caf\xc3\xa9 \xff\n",
                 SRC ":3:20: error: ", "invalid leading UTF-8 octet", "0xFF",
                 "expected UTF-8 text");
    EXPECT_ERROR("run:\n  steps: 1\x01\n", SRC ":2:11: error: ", "control characters", "0x01");
    EXPECT_SET_ERROR("", "name=ab\xfe", "--set name=ab\xfe:1:14: error: ", "UTF-8");
}
END_TEST

START_TEST(test_name_is_a_file_name)
{
    EXPECT_ERROR("name: ../../x\n", SRC ":1:7: error: ", "'name' is not a plain file name",
                 "contains '/'", "cellclutch-out/NAME.h5");
    EXPECT_ERROR("name: ..\n", SRC ":1:7: error: ", "names a folder");
    EXPECT_ERROR("name: \".\"\n", SRC ":1:7: error: ", "names a folder");
    EXPECT_ERROR("name: \"a\\tb\"\n", SRC ":1:7: error: ", "control character");
    EXPECT_ERROR("name: \"a\\e[31mb\"\n", SRC ":1:7: error: ", "control character");
    EXPECT_SET_ERROR("", "name=/etc/x", "--set name=/etc/x:1:12: error: ", "contains '/'");
    char long_name[300] = "name: ";
    memset(long_name + 6, 'a', 201);
    strcpy(long_name + 207, "\n");
    EXPECT_ERROR(long_name, SRC ":1:7: error: ", "longer than 200 bytes");
    /* plain names, dots inside them included, are fine */
    cc_model m;
    cc_plugin_registry *reg;
    cc_diag d;
    load_ok("name: fig6..v2.final\n", NULL, 0, &m, &reg, &d);
    ck_assert_str_eq(m.name, "fig6..v2.final");
    done(&m, reg, &d);
}
END_TEST

static Suite *model_suite(void)
{
    Suite *s = suite_create("model");
    TCase *keys = tcase_create("keys");
    tcase_add_test(keys, test_unknown_key_top);
    tcase_add_test(keys, test_unknown_key_params);
    tcase_add_test(keys, test_unknown_key_cells);
    tcase_add_test(keys, test_unknown_key_run);
    tcase_add_test(keys, test_unknown_key_output);
    tcase_add_test(keys, test_compression_key);
    tcase_add_test(keys, test_unknown_mechanism_kind);
    tcase_add_test(keys, test_unknown_plugin_parameter);
    tcase_add_test(keys, test_key_in_wrong_block);
    suite_add_tcase(s, keys);

    TCase *values = tcase_create("values");
    tcase_add_test(values, test_wrong_type);
    tcase_add_test(values, test_out_of_range);
    tcase_add_test(values, test_not_finite);
    tcase_add_test(values, test_non_integer_count);
    tcase_add_test(values, test_seed_integer_forms);
    tcase_add_test(values, test_polarity_list);
    tcase_add_test(values, test_spacing_overlap);
    suite_add_tcase(s, values);

    TCase *yaml = tcase_create("yaml");
    tcase_add_test(yaml, test_duplicate_key);
    tcase_add_test(yaml, test_syntax_error);
    tcase_add_test(yaml, test_several_errors_one_pass);
    tcase_add_test(yaml, test_load_files);
    tcase_add_test(yaml, test_model_size_limit);
    tcase_add_test(yaml, test_bad_bytes_positioned);
    tcase_add_test(yaml, test_name_is_a_file_name);
    suite_add_tcase(s, yaml);

    TCase *defaults = tcase_create("defaults");
    tcase_add_test(defaults, test_empty_file_defaults);
    tcase_add_test(defaults, test_computed_defaults);
    tcase_add_test(defaults, test_combinations);
    suite_add_tcase(s, defaults);

    TCase *set = tcase_create("set");
    tcase_add_test(set, test_set_overrides);
    tcase_add_test(set, test_set_swaps_plugin);
    tcase_add_test(set, test_set_errors);
    suite_add_tcase(s, set);

    TCase *plugins = tcase_create("plugins");
    tcase_add_test(plugins, test_unknown_plugin_static);
    tcase_add_test(plugins, test_unknown_plugin_searched);
    tcase_add_test(plugins, test_missing_plugin_key);
    tcase_add_test(plugins, test_plugin_parameters);
    tcase_add_test(plugins, test_plugin_file_missing);
    tcase_add_test(plugins, test_plugin_no_entry);
    tcase_add_test(plugins, test_plugin_abi_mismatch);
    tcase_add_test(plugins, test_plugin_wrong_kind);
    tcase_add_test(plugins, test_plugin_bad_schema);
    tcase_add_test(plugins, test_plugin_file_parameters);
    tcase_add_test(plugins, test_plugin_create_fails);
    suite_add_tcase(s, plugins);
    return s;
}

CC_TEST_MAIN(model_suite)
