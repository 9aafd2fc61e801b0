/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libcellclutch's plugin listing (engine.h): every plugin the search path
 * finds, with its parameter schema, as one JSON document (what `cellclutch
 * plugins` prints as a table), for bindings that want the schemas as data. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "embed.h"
#include "json_writer.h"
#include "plugin_kinds.h"

void cellclutch_text_free(char *text)
{
    free(text);
}

/* A bound of a range, or null when there is none. */
static void json_bound(cc_json *j, const char *key, double v)
{
    cc_json_key(j, key);
    if (isfinite(v))
        cc_json_double(j, v);
    else
        cc_json_null(j);
}

static void json_plugin(cc_json *j, const cc_plugin_descriptor *d, const char *path)
{
    cc_json_begin_object(j);
    cc_json_key(j, "kind");
    cc_json_string(j, cc_kind_name(d->kind));
    cc_json_key(j, "name");
    cc_json_string(j, d->name);
    cc_json_key(j, "summary");
    cc_json_string(j, d->summary);
    cc_json_key(j, "path");
    cc_json_string(j, path);
    cc_json_key(j, "params");
    cc_json_begin_array(j);
    for (size_t i = 0; i < d->n_params; i++) {
        const cc_param_spec *p = &d->params[i];
        cc_json_begin_object(j);
        cc_json_key(j, "name");
        cc_json_string(j, p->name);
        cc_json_key(j, "type");
        cc_json_string(j, p->type == CC_PARAM_REAL  ? "real"
                          : p->type == CC_PARAM_INT ? "integer"
                                                    : "boolean");
        cc_json_key(j, "unit");
        cc_json_string(j, p->unit ? p->unit : "");
        cc_json_key(j, "optional");
        cc_json_bool(j, (p->flags & CC_PARAM_OPTIONAL) != 0);
        cc_json_key(j, "default");
        if (p->flags & CC_PARAM_OPTIONAL)
            cc_json_null(j);
        else
            cc_json_double(j, p->default_value);
        json_bound(j, "min", p->min);
        json_bound(j, "max", p->max);
        cc_json_key(j, "min_exclusive");
        cc_json_bool(j, (p->flags & CC_PARAM_MIN_EXCLUSIVE) != 0);
        cc_json_key(j, "max_exclusive");
        cc_json_bool(j, (p->flags & CC_PARAM_MAX_EXCLUSIVE) != 0);
        cc_json_key(j, "help");
        cc_json_string(j, p->help);
        cc_json_end_object(j);
    }
    cc_json_end_array(j);
    cc_json_end_object(j);
}

int cellclutch_plugins_json(const char *kind, const char *plugin_path, char **json,
                            cellclutch_messages **messages)
{
    if (messages) *messages = cc_messages_from_text(NULL);
    if (!json) return CELLCLUTCH_BAD_INPUT;
    *json = NULL;
    int only = -1;
    if (kind) {
        only = cc_kind_from_name(kind);
        if (only < 0) {
            char kinds[128], line[256];
            snprintf(line, sizeof line, "unknown plugin kind '%.60s'; expected one of %s", kind,
                     cc_kind_list(kinds, sizeof kinds, ", "));
            if (messages && *messages) cc_messages_add(*messages, line);
            return CELLCLUTCH_BAD_INPUT;
        }
    }
    char *buf = NULL;
    size_t size = 0;
    FILE *out = open_memstream(&buf, &size);
    if (!out) {
        if (messages && *messages) cc_messages_add(*messages, "out of memory listing plugins");
        return CELLCLUTCH_FAILED;
    }
    pthread_mutex_lock(&cc_embed_lock);
    cc_plugin_registry *reg = cc_registry_new_searching(NULL, plugin_path);
    cc_json j;
    cc_json_init(&j, out);
    cc_json_begin_object(&j);
    cc_json_key(&j, "search_path");
    cc_json_string(&j, reg ? cc_registry_search_path(reg) : NULL);
    cc_json_key(&j, "plugins");
    cc_json_begin_array(&j);
    for (int k = 0; reg && k < CC_KIND_COUNT; k++) {
        if (only >= 0 && k != only) continue;
        const cc_plugin_descriptor *list[256];
        const char *paths[256];
        size_t n = cc_registry_list(reg, (cc_kind)k, list, paths, 256);
        for (size_t i = 0; i < n && i < 256; i++)
            json_plugin(&j, list[i], paths[i]);
    }
    cc_json_end_array(&j);
    cc_json_end_object(&j);
    int failed = cc_json_failed(&j) || !reg;
    cc_registry_free(reg);
    pthread_mutex_unlock(&cc_embed_lock);
    if (fclose(out) != 0) failed = 1;
    if (failed) {
        free(buf);
        if (messages && *messages) cc_messages_add(*messages, "out of memory listing plugins");
        return CELLCLUTCH_FAILED;
    }
    *json = buf;
    return CELLCLUTCH_OK;
}
