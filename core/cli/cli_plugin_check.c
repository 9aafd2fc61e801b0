/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `cellclutch plugin-check PATH.so [--set KEY=VALUE]...`: open a plugin file
 * the way the host does and run the conformance checks
 * (core/cli/plugin_conformance.h) on every descriptor it holds, one PASS or FAIL
 * line per check. Exit 0 when every check passed, 1 when one failed or the
 * file cannot be used as a plugin, 2 on bad arguments. */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "cli_table.h"
#include "plugin_conformance.h"
#include "plugin_registry.h"

typedef struct check_context {
    const char *who; /* "speed_load/hill" */
    size_t passed, failed;
} check_context;

static void print_check(void *context, const char *check, int passed, const char *detail)
{
    check_context *c = context;
    if (passed)
        c->passed++;
    else
        c->failed++;
    printf("%s %s %s: %s\n", passed ? "PASS" : "FAIL", c->who, check, detail);
}

enum { OPT_SET = 256 };

static const cc_cli_option plugin_check_options[] = {
    {"set", OPT_SET, "KEY=VALUE", "a plugin parameter for the instances the checks create", NULL},
    {0}};

const cc_cli_spec cc_cli_plugin_check_spec = {
    "PATH.so [--set KEY=VALUE]...",
    "run the conformance checks on a plugin file, one PASS/FAIL line each",
    plugin_check_options,
    "Exit status 1 when a check fails.\n",
    "plugin-file",
    NULL};

/* Check every descriptor of an opened file; returns the exit code. */
static int check_file(const char *path, cc_plugin_entry_fn entry, const char **sets, size_t n_sets)
{
    int code = CC_EXIT_OK;
    unsigned i = 0;
    for (; i < 256; i++) {
        const cc_plugin_descriptor *d = entry(i);
        if (!d) break;
        /* read the name and kind only once the header says they exist */
        int header_ok = d->abi_major == CC_ABI_MAJOR && d->size >= sizeof(cc_plugin_descriptor);
        const char *kind = header_ok ? cc_kind_name(d->kind) : NULL;
        char who[256];
        if (kind && d->name)
            snprintf(who, sizeof who, "%s/%s", kind, d->name);
        else /* the file's name stands in for what cannot be read */
            snprintf(who, sizeof who, "%s[%u]", strrchr(path, '/') + 1, i);
        printf("plugin-check: %s plugin '%s' in %s\n", kind ? kind : "(unknown kind)",
               header_ok && d->name ? d->name : "?", path);
        check_context ctx = {.who = who};
        cc_conformance_options o = {
            .sets = sets, .n_sets = n_sets, .report = print_check, .context = &ctx};
        cc_error err = {{0}};
        int failed = cc_conformance_run(d, &o, &err);
        if (failed < 0) {
            fprintf(stderr, "cellclutch: plugin-check %s: %s\n", path, err.message);
            return CC_EXIT_USAGE;
        }
        if (failed > 0) {
            printf("FAIL: %s (%s): %zu of %zu checks failed\n", who, path, ctx.failed,
                   ctx.passed + ctx.failed);
            code = CC_EXIT_FAILURE;
        } else {
            printf("PASS: %s (%s): all %zu checks passed\n", who, path, ctx.passed);
        }
    }
    if (i == 0) {
        printf("FAIL ? entry: %s: cc_plugin_entry(0) returned NULL: the file holds no plugin\n",
               path);
        return CC_EXIT_FAILURE;
    }
    return code;
}

int cc_cli_plugin_check(int argc, char **argv)
{
    const char *path = NULL;
    const char **sets = calloc((size_t)argc + 1, sizeof *sets);
    size_t n_sets = 0;
    if (!sets) {
        fprintf(stderr, "cellclutch: out of memory\n");
        return CC_EXIT_FAILURE;
    }
    cc_cli_parser p;
    if (cc_cli_parser_init(&p, "plugin-check", &cc_cli_plugin_check_spec, argc, argv) != 0) {
        free(sets);
        return CC_EXIT_FAILURE;
    }
    const char *value;
    int c;
    while ((c = cc_cli_next(&p, &value)) >= 0)
        if (c == OPT_SET) sets[n_sets++] = value;
    int n_operands = p.n_operands;
    char **operands = p.operands;
    cc_cli_parser_free(&p);
    if (c != CC_CLI_END || n_operands != 1) {
        free(sets);
        if (c != CC_CLI_END) return cc_cli_stop_code(c);
        return n_operands == 0
                   ? cc_cli_usage_error("plugin-check", "no plugin file given")
                   : cc_cli_usage_error("plugin-check", "one plugin file at a time ('%s' and '%s')",
                                        operands[0], operands[1]);
    }
    path = operands[0];
    for (size_t i = 0; i < n_sets; i++)
        if (!strchr(sets[i], '=')) {
            fprintf(stderr, "cellclutch: plugin-check: --set %s: expected KEY=VALUE\n", sets[i]);
            free(sets);
            return CC_EXIT_USAGE;
        }

    /* dlopen would search the library path for a name without '/' */
    char local[4096];
    snprintf(local, sizeof local, "%s%s", strchr(path, '/') ? "" : "./", path);
    struct stat st;
    if (stat(local, &st) != 0 || !S_ISREG(st.st_mode)) {
        fprintf(stderr, "cellclutch: plugin-check: %s: no such file\n", local);
        free(sets);
        return CC_EXIT_USAGE;
    }
    dlerror();
    void *handle = dlopen(local, RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char *msg = dlerror();
        printf("FAIL ? load: cannot open %s: %s\n", local, msg ? msg : "unknown dlopen error");
        free(sets);
        return CC_EXIT_FAILURE;
    }
    dlerror();
    void *sym = dlsym(handle, CC_PLUGIN_ENTRY_SYMBOL);
    int code;
    if (!sym) {
        printf("FAIL ? entry: %s does not export the symbol %s; is it a cellclutch plugin "
               "(CC_PLUGIN_EXPORT)?\n",
               local, CC_PLUGIN_ENTRY_SYMBOL);
        code = CC_EXIT_FAILURE;
    } else {
        cc_plugin_entry_fn entry;
        memcpy(&entry, &sym, sizeof entry);
        code = check_file(local, entry, sets, n_sets);
    }
    fflush(stdout);
    dlclose(handle);
    free(sets);
    return code;
}
