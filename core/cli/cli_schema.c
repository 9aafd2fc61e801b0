/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `cellclutch schema [--plugins]`: the JSON Schema (draft 2020-12) of model
 * files on standard output, generated from the key table and, with
 * --plugins, from the schema of every plugin on the search path
 * (model_schema_json.h), for an editor's yaml-language-server (README
 * "Model files"). */
#include <stdio.h>

#include "cli.h"
#include "cli_table.h"
#include "model_schema_json.h"
#include "plugin_registry.h"

enum { OPT_PLUGINS = 256 };

static const cc_cli_option schema_options[] = {
    {"plugins", OPT_PLUGINS, NULL,
     "each mechanism's plugin is one of the plugins the search path finds,\n"
     "and takes exactly its parameters",
     NULL},
    {0}};

const cc_cli_spec cc_cli_schema_spec = {
    "[--plugins] > cellclutch.schema.json",
    "the JSON Schema (draft 2020-12) of model files, for editors",
    schema_options,
    NULL,
    NULL,
    NULL};

int cc_cli_schema(int argc, char **argv)
{
    int plugins = 0;
    cc_cli_parser p;
    if (cc_cli_parser_init(&p, "schema", &cc_cli_schema_spec, argc, argv) != 0)
        return CC_EXIT_FAILURE;
    const char *value;
    int c;
    while ((c = cc_cli_next(&p, &value)) >= 0)
        if (c == OPT_PLUGINS) plugins = 1;
    int n_operands = p.n_operands;
    const char *extra = n_operands ? p.operands[0] : NULL;
    cc_cli_parser_free(&p);
    if (c != CC_CLI_END) return cc_cli_stop_code(c);
    if (n_operands) return cc_cli_usage_error("schema", "unexpected argument '%s'", extra);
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
