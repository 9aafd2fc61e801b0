/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Bind a shipped boundary plugin to a bare cc_state, for tests of the
 * equilibrium and of single stages: its parameters set by name (the rest
 * at their defaults), its instance created, its init run on the state's
 * cells and its shape described, as cc_sim_create does. */
#ifndef CC_BOUNDARY_UTIL_H
#define CC_BOUNDARY_UTIL_H

#include <check.h>
#include <math.h>
#include <string.h>

#include "plugin_registry.h"
#include "state.h"

typedef struct cc_test_boundary {
    cc_plugin_registry *reg;
    const cc_plugin_descriptor *d;
    void *instance;
    _Alignas(16) unsigned char config[512];
} cc_test_boundary;

static inline void cc_test_boundary_bind(cc_test_boundary *tb, cc_state *st, const cc_params *P,
                                         const char *name, const char *const *keys,
                                         const double *values, size_t n)
{
    memset(tb, 0, sizeof *tb);
    cc_error err = {{0}};
    tb->reg = cc_registry_new(cc_static_plugins);
    ck_assert_ptr_nonnull(tb->reg);
    tb->d = cc_registry_find(tb->reg, CC_KIND_BOUNDARY, name, NULL, &err);
    ck_assert_msg(tb->d != NULL, "%s", err.message);
    ck_assert_uint_le(tb->d->config_size, sizeof tb->config);
    for (size_t i = 0; i < tb->d->n_params; i++) {
        const cc_param_spec *spec = &tb->d->params[i];
        double v = spec->flags & CC_PARAM_OPTIONAL ? NAN : spec->default_value;
        int given = 0;
        for (size_t k = 0; k < n; k++)
            if (strcmp(keys[k], spec->name) == 0) {
                v = values[k];
                given = 1;
            }
        if (spec->type == CC_PARAM_REAL) {
            memcpy(tb->config + spec->offset, &v, sizeof v);
        } else if (spec->type == CC_PARAM_INT) {
            long iv = !given && (spec->flags & CC_PARAM_OPTIONAL) ? CC_PARAM_UNSET_INT : (long)v;
            memcpy(tb->config + spec->offset, &iv, sizeof iv);
        }
    }
    cc_host host = {.size = sizeof(cc_host)};
    tb->instance = tb->config;
    if (tb->d->create)
        ck_assert_msg(tb->d->create(tb->config, P, &host, &tb->instance, &err) == 0, "%s",
                      err.message);
    const cc_boundary_ops *ops = tb->d->ops;
    cc_boundary_slot *slot = &st->boundary;
    slot->ops = ops;
    slot->instance = tb->instance;
    slot->state_size = ops->state_size;
    memset(slot->state, 0, sizeof slot->state);
    cc_cells_view view = cc_state_view(st, 0, 0.0, 0.01);
    ck_assert_msg(ops->init(tb->instance, &view, slot->state, &err) == 0, "%s", err.message);
    ops->describe(tb->instance, slot->state, &slot->shape);
}

/* The boundary's begin_step at `step`, then its shape; returns its event. */
static inline cc_boundary_event cc_test_boundary_step(cc_test_boundary *tb, cc_state *st, long step)
{
    cc_boundary_slot *slot = &st->boundary;
    cc_cells_view view = cc_state_view(st, step, 0.01 * (double)step, 0.01);
    cc_boundary_event ev = CC_BOUNDARY_NONE;
    if (slot->ops->begin_step) ev = slot->ops->begin_step(tb->instance, &view, slot->state);
    slot->ops->describe(tb->instance, slot->state, &slot->shape);
    return ev;
}

static inline void cc_test_boundary_free(cc_test_boundary *tb)
{
    if (tb->d && tb->d->create && tb->d->destroy) tb->d->destroy(tb->instance);
    cc_registry_free(tb->reg);
    memset(tb, 0, sizeof *tb);
}

#endif
