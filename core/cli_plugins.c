/* `cellclutch plugins [KIND]`: every plugin the search path finds, with its
 * parameters, units, defaults and ranges, generated from its schema. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "plugin_registry.h"

static void print_range(const cc_param_spec *p)
{
    int has_min = isfinite(p->min), has_max = isfinite(p->max);
    if (!has_min && !has_max) {
        printf("any");
        return;
    }
    if (has_min && has_max) {
        printf("%s%g, %g%s", p->flags & CC_PARAM_MIN_EXCLUSIVE ? "(" : "[", p->min, p->max,
               p->flags & CC_PARAM_MAX_EXCLUSIVE ? ")" : "]");
        return;
    }
    if (has_min)
        printf("%s %g", p->flags & CC_PARAM_MIN_EXCLUSIVE ? ">" : ">=", p->min);
    else
        printf("%s %g", p->flags & CC_PARAM_MAX_EXCLUSIVE ? "<" : "<=", p->max);
}

static void print_plugin(const cc_plugin_descriptor *d, const char *path)
{
    printf("  %-18s %s\n", d->name, d->summary);
    printf("  %-18s from %s\n", "", path);
    for (size_t i = 0; i < d->n_params; i++) {
        const cc_param_spec *p = &d->params[i];
        printf("  %-18s   %-14s ", "", p->name);
        if (p->flags & CC_PARAM_OPTIONAL)
            printf("(optional)");
        else if (p->type == CC_PARAM_REAL)
            printf("default %g", p->default_value);
        else
            printf("default %ld", (long)p->default_value);
        printf(" %s, range ", p->unit && p->unit[0] ? p->unit : "(no unit)");
        print_range(p);
        printf(": %s\n", p->help);
    }
}

int cc_cli_plugins(int argc, char **argv)
{
    int only = -1;
    if (argc > 0) {
        only = cc_kind_from_name(argv[0]);
        if (only < 0) {
            fprintf(stderr,
                    "cellclutch: plugins %s: unknown kind; expected one of speed_load, cil, "
                    "division, boundary, substrate\n",
                    argv[0]);
            return CC_EXIT_USAGE;
        }
    }
    cc_plugin_registry *reg = cc_registry_new(NULL);
    for (int k = 0; k < CC_KIND_COUNT; k++) {
        if (only >= 0 && k != only)
            continue;
        const cc_plugin_descriptor *list[256];
        const char *paths[256];
        size_t n = cc_registry_list(reg, (cc_kind)k, list, paths, 256);
        printf("%s:\n", cc_kind_name((cc_kind)k));
        for (size_t i = 0; i < n && i < 256; i++)
            print_plugin(list[i], paths[i]);
    }
    printf("search path: %s\n", cc_registry_search_path(reg));
    cc_registry_free(reg);
    return CC_EXIT_OK;
}
