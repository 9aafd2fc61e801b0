/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libcellclutch's models (engine.h): loaded and checked as `cellclutch run`
 * loads them, with the diagnostics returned instead of printed. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "embed.h"
#include "model_warnings.h"
#include "sim.h"

pthread_mutex_t cc_embed_lock = PTHREAD_MUTEX_INITIALIZER;

static char *copy_string(const char *s)
{
    if (!s) return NULL;
    size_t n = strlen(s) + 1;
    char *c = malloc(n);
    if (c) memcpy(c, s, n);
    return c;
}

/* Plugins check their cross-field rules when an instance is made: make
 * sample 0 once so that a refusal is bad input, reported as the loader's. */
static int probe(const cc_model *m, cc_diag *diag)
{
    cc_error err = {{0}};
    cc_sim *sim = cc_sim_create(m, m->seed, 0, 0, &err);
    if (!sim) {
        cc_diag_error(diag, m->source, 0, 0, "%s", err.message);
        return -1;
    }
    cc_sim_free(sim);
    return 0;
}

static void hand_over(cc_diag *diag, cellclutch_messages **messages)
{
    if (messages) *messages = cc_messages_from_text(cc_diag_text(diag));
    cc_diag_free(diag);
}

static int load(const char *path, const char *source, const char *yaml, const char *const *sets,
                size_t n_sets, const char *plugin_path, cellclutch_model **out,
                cellclutch_messages **messages)
{
    if (out) *out = NULL;
    if (messages) *messages = NULL;
    cc_diag diag = {0};
    if (!out || (!path && !yaml) || (n_sets && !sets)) {
        cc_diag_error(&diag, "cellclutch", 0, 0, "cellclutch_model_from_%s: %s is NULL",
                      path || !yaml ? "file" : "text",
                      !out              ? "the model pointer"
                      : n_sets && !sets ? "sets"
                                        : "the model");
        hand_over(&diag, messages);
        return CELLCLUTCH_BAD_INPUT;
    }
    for (size_t i = 0; i < n_sets; i++)
        if (!sets[i]) {
            cc_diag_error(&diag, "cellclutch", 0, 0, "--set %zu is NULL", i);
            hand_over(&diag, messages);
            return CELLCLUTCH_BAD_INPUT;
        }
    cellclutch_model *h = calloc(1, sizeof *h);
    char **set_copy = n_sets ? calloc(n_sets, sizeof *set_copy) : NULL;
    if (!h || (n_sets && !set_copy)) {
        free(h);
        free(set_copy);
        cc_diag_error(&diag, "cellclutch", 0, 0, "out of memory loading a model");
        hand_over(&diag, messages);
        return CELLCLUTCH_FAILED;
    }
    pthread_mutex_lock(&cc_embed_lock);
    h->reg = cc_registry_new_searching(NULL, plugin_path);
    int status = -1;
    if (!h->reg)
        cc_diag_error(&diag, "cellclutch", 0, 0, "out of memory for the plugin registry");
    else if (path)
        status = cc_model_load_file(&h->model, path, sets, n_sets, h->reg, &diag);
    else
        status = cc_model_load_text(&h->model, source ? source : "<text>", yaml, sets, n_sets,
                                    h->reg, &diag);
    if (status == 0) cc_model_warnings(&h->model, &diag);
    if (status == 0 && probe(&h->model, &diag) != 0) {
        cc_model_free(&h->model);
        status = -1;
    }
    pthread_mutex_unlock(&cc_embed_lock);
    int ok = status == 0;
    for (size_t i = 0; ok && i < n_sets; i++)
        ok = (set_copy[i] = copy_string(sets[i])) != NULL;
    h->sets = set_copy;
    h->n_sets = n_sets;
    if (ok && path && !(h->path = copy_string(path))) ok = 0;
    if (status == 0 && !ok) {
        cc_diag_error(&diag, "cellclutch", 0, 0, "out of memory loading a model");
        cc_model_free(&h->model);
        status = -2;
    }
    hand_over(&diag, messages);
    if (status != 0) {
        h->model = (cc_model){0};
        cellclutch_model_free(h);
        return status == -2 ? CELLCLUTCH_FAILED : CELLCLUTCH_BAD_INPUT;
    }
    *out = h;
    return CELLCLUTCH_OK;
}

int cellclutch_model_from_text(const char *source, const char *yaml, const char *const *sets,
                               size_t n_sets, const char *plugin_path, cellclutch_model **model,
                               cellclutch_messages **messages)
{
    if (!yaml) {
        if (model) *model = NULL;
        if (messages) {
            *messages = cc_messages_from_text(NULL);
            if (*messages) cc_messages_add(*messages, "cellclutch_model_from_text: yaml is NULL");
        }
        return CELLCLUTCH_BAD_INPUT;
    }
    return load(NULL, source, yaml, sets, n_sets, plugin_path, model, messages);
}

int cellclutch_model_from_file(const char *path, const char *const *sets, size_t n_sets,
                               const char *plugin_path, cellclutch_model **model,
                               cellclutch_messages **messages)
{
    if (!path) {
        if (model) *model = NULL;
        if (messages) {
            *messages = cc_messages_from_text(NULL);
            if (*messages) cc_messages_add(*messages, "cellclutch_model_from_file: path is NULL");
        }
        return CELLCLUTCH_BAD_INPUT;
    }
    return load(path, NULL, NULL, sets, n_sets, plugin_path, model, messages);
}

const char *cellclutch_default_model_text(void)
{
    return cc_model_default_text();
}

void cellclutch_model_free(cellclutch_model *h)
{
    if (!h) return;
    cc_model_free(&h->model);
    pthread_mutex_lock(&cc_embed_lock);
    cc_registry_free(h->reg);
    pthread_mutex_unlock(&cc_embed_lock);
    for (size_t i = 0; i < h->n_sets; i++)
        free(h->sets[i]);
    free(h->sets);
    free(h->path);
    free(h);
}

const char *cellclutch_model_name(const cellclutch_model *h)
{
    return h ? h->model.name : NULL;
}

const char *cellclutch_model_source(const cellclutch_model *h)
{
    return h ? h->model.source : NULL;
}

long cellclutch_model_steps(const cellclutch_model *h)
{
    return h ? h->model.steps : 0;
}

double cellclutch_model_dt(const cellclutch_model *h)
{
    return h ? h->model.dt : 0;
}

long cellclutch_model_samples(const cellclutch_model *h)
{
    return h ? h->model.samples : 0;
}

unsigned long long cellclutch_model_seed(const cellclutch_model *h)
{
    return h ? h->model.seed : 0;
}

long cellclutch_model_record_every(const cellclutch_model *h)
{
    return h ? h->model.record_every : 0;
}

const char *cellclutch_model_output_path(const cellclutch_model *h)
{
    return h ? h->model.output_path : NULL;
}
