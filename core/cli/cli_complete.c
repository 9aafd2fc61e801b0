/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `cellclutch __complete keys [MODEL]` and `cellclutch __complete plugins
 * KIND`: the words the completion script (cellclutch --completion) asks
 * for, one a line: the keys --set accepts for MODEL (else the embedded
 * default), and the plugin names of a kind. Also `check --list-keys`. */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "model_load.h"
#include "model_schema.h"
#include "plugin_kinds.h"
#include "plugin_registry.h"

void cc_cli_list_keys(const cc_model *m)
{
    for (size_t b = 0; b < cc_model_n_blocks; b++) {
        const cc_block *block = &cc_model_blocks[b];
        for (size_t f = 0; f < block->n_fields; f++) {
            const char *name = block->fields[f].name;
            /* the top level's blocks are listed by their keys */
            if (!block->name[0] &&
                (cc_model_block(name) || !strcmp(name, "mechanisms") || !strcmp(name, "sweep")))
                continue;
            printf("%s%s%s\n", block->name, block->name[0] ? "." : "", name);
        }
    }
    for (int k = 0; k < CC_KIND_COUNT; k++) {
        const char *kind = cc_kind_name((cc_kind)k);
        printf("mechanisms.%s.plugin\n", kind);
        const cc_plugin_descriptor *d = m ? m->mechanism[k].descriptor : NULL;
        for (size_t i = 0; d && i < d->n_params; i++)
            printf("mechanisms.%s.%s\n", kind, d->params[i].name);
    }
}

static int complete_keys(const char *model_path)
{
    cc_plugin_registry *reg = cc_registry_new(NULL);
    cc_model m;
    cc_diag diag = {0};
    int loaded = model_path && cc_model_load_file(&m, model_path, NULL, 0, reg, &diag) == 0;
    cc_diag_free(&diag);
    if (!loaded) {
        cc_diag d2 = {0};
        loaded =
            cc_model_load_text(&m, "<embedded>", cc_model_default_text(), NULL, 0, reg, &d2) == 0;
        cc_diag_free(&d2);
    }
    cc_cli_list_keys(loaded ? &m : NULL);
    if (loaded) cc_model_free(&m);
    cc_registry_free(reg);
    return CC_EXIT_OK;
}

static int complete_plugins(const char *kind_name)
{
    int k = cc_kind_from_name(kind_name);
    if (k < 0) return CC_EXIT_USAGE;
    cc_plugin_registry *reg = cc_registry_new(NULL);
    const cc_plugin_descriptor *list[256];
    size_t n = cc_registry_list(reg, (cc_kind)k, list, NULL, 256);
    for (size_t i = 0; i < n && i < 256; i++)
        printf("%s\n", list[i]->name);
    cc_registry_free(reg);
    return CC_EXIT_OK;
}

int cc_cli_complete(int argc, char **argv)
{
    if (argc >= 1 && !strcmp(argv[0], "keys") && argc <= 2)
        return complete_keys(argc == 2 ? argv[1] : NULL);
    if (argc == 2 && !strcmp(argv[0], "plugins")) return complete_plugins(argv[1]);
    fprintf(stderr, "usage: cellclutch __complete keys [MODEL.yaml] | plugins KIND\n");
    return CC_EXIT_USAGE;
}
