/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Applying `--set KEY=VALUE` overrides to a model tree (core/model/model_set.h). */
#include "model_set.h"

#include <stdlib.h>
#include <string.h>

#define LABEL_PREFIX_LEN 6 /* strlen("--set ") */

int cc_model_apply_set(cc_ynode **root, const char *set, const char *label, const char *file_origin,
                       cc_diag *d)
{
    const char *eq = strchr(set, '=');
    if (!eq || eq == set) {
        cc_diag_error(d, label, 1, LABEL_PREFIX_LEN + 1,
                      "expected KEY=VALUE with a dotted KEY, e.g. --set params.k=2");
        return -1;
    }
    size_t key_len = (size_t)(eq - set);
    const char *value_text = eq + 1;
    long value_col0 = LABEL_PREFIX_LEN + (long)key_len + 1; /* 0-based column of VALUE */

    cc_ynode *value = NULL;
    if (cc_yaml_parse(value_text, strlen(value_text), label, value_col0, d, &value) != 0) {
        cc_ynode_free(value);
        return -1;
    }
    if (!value) value = cc_ynode_new_scalar("", 1, label, 1, value_col0 + 1);
    if (!value) return -1;

    return cc_model_set_node(root, set, key_len, value, label, 1, LABEL_PREFIX_LEN + 1, file_origin,
                             d);
}

int cc_model_set_node(cc_ynode **root, const char *set, size_t key_len, cc_ynode *value,
                      const char *origin, long line, long col0, const char *file_origin, cc_diag *d)
{
    const char *eq = set + key_len;
    if (*root && (*root)->type != CC_YNODE_MAP && !cc_ynode_is_null(*root)) {
        cc_diag_error(d, origin, line, col0, "cannot apply: the model is %s, not a mapping",
                      cc_ynode_describe(*root));
        cc_ynode_free(value);
        return -1;
    }
    if (!*root || cc_ynode_is_null(*root)) {
        cc_ynode_free(*root);
        *root = cc_ynode_new(CC_YNODE_MAP, origin, line, col0);
        if (!*root) {
            cc_ynode_free(value);
            return -1;
        }
    }

    cc_ynode *map = *root;
    const char *seg = set;
    int depth = 0;
    const char *first_seg = set;
    size_t first_len = 0;
    const char *kind_seg = NULL;
    size_t kind_len = 0;
    for (;;) {
        const char *dot = memchr(seg, '.', (size_t)(eq - seg));
        size_t len = dot ? (size_t)(dot - seg) : (size_t)(eq - seg);
        long col = col0 + (long)(seg - set);
        if (len == 0) {
            cc_diag_error(d, origin, line, col, "empty key in the dotted path '%.*s'", (int)key_len,
                          set);
            cc_ynode_free(value);
            return -1;
        }
        char *name = malloc(len + 1);
        if (!name) {
            cc_ynode_free(value);
            return -1;
        }
        memcpy(name, seg, len);
        name[len] = '\0';
        if (depth == 0) {
            first_seg = seg;
            first_len = len;
        } else if (depth == 1) {
            kind_seg = seg;
            kind_len = len;
        }
        size_t at;
        cc_ynode *child = cc_ynode_get(map, name, &at);
        if (!dot) {
            /* The last segment: put the value here. */
            if (child) {
                int plugin_change =
                    depth == 2 && first_len == 10 && strncmp(first_seg, "mechanisms", 10) == 0 &&
                    strcmp(name, "plugin") == 0 && child->type == CC_YNODE_SCALAR &&
                    value->type == CC_YNODE_SCALAR && strcmp(child->value, value->value) != 0;
                if (plugin_change) {
                    for (size_t i = map->n; i-- > 0;) {
                        if (strcmp(map->keys[i]->value, "plugin") == 0 ||
                            map->keys[i]->origin != file_origin)
                            continue;
                        cc_diag_warning(d, value->origin, value->line, value->col,
                                        "mechanisms.%.*s.plugin changes from '%s' to '%s': "
                                        "ignoring %s (line %ld of %s), given for '%s'",
                                        (int)kind_len, kind_seg, child->value, value->value,
                                        map->keys[i]->value, map->keys[i]->line, file_origin,
                                        child->value);
                        cc_ynode_remove(map, i);
                    }
                    cc_ynode_get(map, name, &at);
                }
                cc_ynode_free(map->items[at]);
                map->items[at] = value;
            } else {
                cc_ynode *key = cc_ynode_new_scalar(name, 1, origin, line, col);
                if (!key || cc_ynode_append(map, key, value) != 0) {
                    cc_ynode_free(key);
                    cc_ynode_free(value);
                    free(name);
                    return -1;
                }
            }
            free(name);
            return 0;
        }
        if (!child || cc_ynode_is_null(child)) {
            cc_ynode *fresh = cc_ynode_new(CC_YNODE_MAP, origin, line, col);
            if (!fresh) {
                free(name);
                cc_ynode_free(value);
                return -1;
            }
            if (child) {
                cc_ynode_free(map->items[at]);
                map->items[at] = fresh;
            } else {
                cc_ynode *key = cc_ynode_new_scalar(name, 1, origin, line, col);
                if (!key || cc_ynode_append(map, key, fresh) != 0) {
                    cc_ynode_free(key);
                    cc_ynode_free(fresh);
                    free(name);
                    cc_ynode_free(value);
                    return -1;
                }
            }
            child = fresh;
        } else if (child->type == CC_YNODE_SCALAR && depth == 1 && first_len == 10 &&
                   strncmp(first_seg, "mechanisms", 10) == 0) {
            /* `KIND: NAME` is short for `KIND: {plugin: NAME}`: expand it in
             * place so that mechanisms.KIND.plugin or a parameter applies. */
            cc_ynode *expanded = cc_ynode_new(CC_YNODE_MAP, child->origin, child->line, child->col);
            cc_ynode *key =
                cc_ynode_new_scalar("plugin", 1, child->origin, child->line, child->col);
            if (!expanded || !key || cc_ynode_append(expanded, key, child) != 0) {
                cc_ynode_free(expanded);
                cc_ynode_free(key);
                free(name);
                cc_ynode_free(value);
                return -1;
            }
            map->items[at] = expanded;
            child = expanded;
        } else if (child->type != CC_YNODE_MAP) {
            cc_diag_error(d, origin, line, col,
                          "cannot set '%.*s': '%.*s' is %s (%s:%ld:%ld), not a mapping",
                          (int)key_len, set, (int)(seg + len - set), set, cc_ynode_describe(child),
                          child->origin, child->line, child->col);
            free(name);
            cc_ynode_free(value);
            return -1;
        }
        free(name);
        map = child;
        seg = dot + 1;
        depth++;
    }
}
