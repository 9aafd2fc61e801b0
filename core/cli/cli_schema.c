/* `cellclutch schema [--plugins]`: the JSON Schema (draft 2020-12) of model
 * files on standard output, generated from the key table and, with
 * --plugins, from the schema of every plugin on the search path
 * (model_schema_json.h), for an editor's yaml-language-server (README
 * "Model files"). */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "model_schema_json.h"
#include "plugin_registry.h"

static const char schema_usage[] =
    "usage: cellclutch schema [--plugins] > cellclutch.schema.json\n"
    "  the JSON Schema of model files; with --plugins each mechanism's plugin is one of the\n"
    "  plugins found on the search path and takes exactly its parameters\n";

int cc_cli_schema(int argc, char **argv)
{
    int plugins = 0;
    for (int i = 0; i < argc; i++) {
        if (!strcmp(argv[i], "--plugins")) {
            plugins = 1;
        } else if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            fputs(schema_usage, stdout);
            return CC_EXIT_OK;
        } else {
            fprintf(stderr, "cellclutch schema: unknown argument '%s'\n%s", argv[i], schema_usage);
            return CC_EXIT_USAGE;
        }
    }
    cc_plugin_registry *reg = plugins ? cc_registry_new(NULL) : NULL;
    if (plugins && !reg) {
        fputs("cellclutch schema: out of memory\n", stderr);
        return CC_EXIT_FAILURE;
    }
    cc_error err = {{0}};
    int rc = cc_model_schema_json(stdout, reg, &err);
    cc_registry_free(reg);
    if (rc != 0) {
        fprintf(stderr, "cellclutch %s\n", err.message);
        return CC_EXIT_FAILURE;
    }
    return CC_EXIT_OK;
}
