/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `cellclutch new-plugin KIND NAME [DIR]`: write DIR/NAME.c, a commented
 * starting file for a plugin of that kind (core/cli/plugin_templates/KIND.c with
 * one example parameter), and say how to build, check and load it. Refuses
 * to overwrite a file; exit 2 on a bad kind, name or folder. */
#define _XOPEN_SOURCE 700 /* realpath */
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "cli_table.h"
#include "plugin_registry.h"
#include "plugin_templates.h"
#include "paths.h"
#include "temp_file.h"

#ifndef CELLCLUTCH_PKGCONFIG_DIR_FROM_BIN
#define CELLCLUTCH_PKGCONFIG_DIR_FROM_BIN "../lib/pkgconfig"
#endif

#define NAME_MAX_LEN 64

static const cc_cli_option new_plugin_options[] = {{0}};

/* The operands, the kinds from the table of kinds. */
static void new_plugin_operands(FILE *out)
{
    char kinds[128];
    fprintf(out, "  KIND   %s\n", cc_kind_list(kinds, sizeof kinds, ", "));
    fputs("  NAME   the plugin's name: a lower-case letter, then [a-z0-9_]\n"
          "  DIR    an existing folder for NAME.c (default: the current folder)\n",
          out);
}

const cc_cli_spec cc_cli_new_plugin_spec = {"KIND NAME [DIR]",
                                            "write DIR/NAME.c, a starting plugin file of KIND",
                                            new_plugin_options,
                                            NULL,
                                            "kinds",
                                            new_plugin_operands};

/* NULL when valid, else why not. */
static const char *name_problem(const char *name)
{
    if (!*name) return "it is empty";
    if (strlen(name) > NAME_MAX_LEN) return "it is longer than 64 characters";
    if (!(name[0] >= 'a' && name[0] <= 'z'))
        return "it must start with a lower-case letter (it also names C identifiers)";
    for (const char *p = name; *p; p++)
        if (!((*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9') || *p == '_'))
            return "use only a-z, 0-9 and '_'";
    return NULL;
}

/* The template with every `template_name` replaced by name (malloc'd). */
static char *instantiate(const char *text, const char *name)
{
    const char *tag = CC_PLUGIN_TEMPLATE_NAME;
    size_t tag_len = strlen(tag), name_len = strlen(name), count = 0;
    for (const char *p = strstr(text, tag); p; p = strstr(p + tag_len, tag))
        count++;
    size_t len = strlen(text) + count * name_len + 1;
    char *out = malloc(len);
    if (!out) return NULL;
    char *w = out;
    for (const char *p = text;;) {
        const char *hit = strstr(p, tag);
        size_t n = hit ? (size_t)(hit - p) : strlen(p);
        memcpy(w, p, n);
        w += n;
        if (!hit) break;
        memcpy(w, name, name_len);
        w += name_len;
        p = hit + tag_len;
    }
    *w = '\0';
    return out;
}

/* Create `path` (which must not exist: O_EXCL, no link followed) holding
 * `text`; on a failed write remove it, when it is still the file created.
 * An exit code. */
static int write_new_file(const char *path, const char *text)
{
    cc_error err = {{0}};
    if (cc_output_target_check("plugin file", path, &err) != 0) {
        fprintf(stderr, "cellclutch: new-plugin: %s\n", err.message);
        return CC_EXIT_USAGE;
    }
    int fd = open(path, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) {
        int e = errno;
        if (e == EEXIST)
            fprintf(stderr, "cellclutch: new-plugin: %s already exists; not overwriting it\n",
                    path);
        else
            fprintf(stderr, "cellclutch: new-plugin: cannot create %s: %s\n", path, strerror(e));
        return CC_EXIT_USAGE;
    }
    struct stat created;
    int known = fstat(fd, &created) == 0;
    FILE *f = fdopen(fd, "w");
    int ok = f && fputs(text, f) >= 0 && fflush(f) == 0;
    int e = errno;
    if (f) {
        if (fclose(f) != 0 && ok) {
            ok = 0;
            e = errno;
        }
    } else {
        close(fd);
    }
    if (ok) return CC_EXIT_OK;
    fprintf(stderr, "cellclutch: new-plugin: writing %s failed: %s\n", path, strerror(e));
    struct stat now;
    if (known && lstat(path, &now) == 0 && now.st_dev == created.st_dev &&
        now.st_ino == created.st_ino)
        unlink(path);
    return CC_EXIT_FAILURE;
}

/* The folder holding cellclutch.pc of this installation, or NULL. */
static char *installed_pkgconfig_dir(void)
{
    char *exe = cc_exe_dir();
    if (!exe) return NULL;
    char path[8192], pc[8300];
    snprintf(path, sizeof path, "%s/%s", exe, CELLCLUTCH_PKGCONFIG_DIR_FROM_BIN);
    free(exe);
    snprintf(pc, sizeof pc, "%s/cellclutch.pc", path);
    char *real = realpath(path, NULL);
    if (!real || access(pc, R_OK) != 0) {
        free(real);
        return NULL;
    }
    return real;
}

int cc_cli_new_plugin(int argc, char **argv)
{
    cc_cli_parser p;
    if (cc_cli_parser_init(&p, "new-plugin", &cc_cli_new_plugin_spec, argc, argv) != 0)
        return CC_EXIT_FAILURE;
    const char *value;
    int c;
    while ((c = cc_cli_next(&p, &value)) >= 0) {
    }
    int n = p.n_operands;
    char **ops = p.operands;
    cc_cli_parser_free(&p);
    if (c != CC_CLI_END) return cc_cli_stop_code(c);
    if (n < 2 || n > 3) return cc_cli_usage_error("new-plugin", "expected KIND NAME [DIR]");
    const char *kind = ops[0], *name = ops[1], *dir = n > 2 ? ops[2] : ".";
    int k = cc_kind_from_name(kind);
    const char *text = k >= 0 ? cc_plugin_template(kind) : NULL;
    if (!text) {
        char kinds[128];
        fprintf(stderr, "cellclutch: new-plugin: unknown kind '%s'; expected one of %s\n", kind,
                cc_kind_list(kinds, sizeof kinds, ", "));
        return CC_EXIT_USAGE;
    }
    const char *why = name_problem(name);
    if (why) {
        fprintf(stderr, "cellclutch: new-plugin: '%s' is not a valid plugin name: %s\n", name, why);
        return CC_EXIT_USAGE;
    }
    struct stat st;
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
        fprintf(stderr, "cellclutch: new-plugin: %s is not an existing folder\n", dir);
        return CC_EXIT_USAGE;
    }
    char path[4200];
    snprintf(path, sizeof path, "%s/%s.c", dir, name);
    char *source = instantiate(text, name);
    if (!source) {
        fprintf(stderr, "cellclutch: out of memory\n");
        return CC_EXIT_FAILURE;
    }
    int rc = write_new_file(path, source);
    free(source);
    if (rc != CC_EXIT_OK) return rc;

    /* A plugin of that name on the search path would be found first. */
    cc_plugin_registry *reg = cc_registry_new(NULL);
    const char *found = NULL;
    cc_error err = {{0}};
    if (reg && cc_registry_find(reg, (cc_kind)k, name, &found, &err) && found)
        fprintf(stderr,
                "cellclutch: new-plugin: warning: a %s plugin '%s' already exists (%s) and is "
                "found by name before CELLCLUTCH_PLUGIN_PATH; load yours by its path, or "
                "choose another name\n",
                kind, name, found);
    cc_registry_free(reg);

    printf("wrote %s: a %s plugin '%s' to edit (one example parameter in its schema)\n", path, kind,
           name);
    char *abs = realpath(dir, NULL);
    const char *where = abs ? abs : dir;
    char *pc = installed_pkgconfig_dir();
    printf("build it (in %s) against the installed headers:\n", dir);
    if (pc) printf("  export PKG_CONFIG_PATH=%s${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}\n", pc);
    free(pc);
    printf("  cc -shared -fPIC $(pkg-config --cflags cellclutch) %s.c -o %s.so\n", name, name);
    printf("check it:\n  cellclutch plugin-check %s/%s.so\n", where, name);
    printf("load it by name, from its folder on CELLCLUTCH_PLUGIN_PATH:\n"
           "  CELLCLUTCH_PLUGIN_PATH=%s cellclutch run --set mechanisms.%s.plugin=%s\n",
           where, kind, name);
    printf("or by its path in a model file:\n  mechanisms:\n    %s: {plugin: %s/%s.so}\n", kind,
           where, name);
    free(abs);
    return CC_EXIT_OK;
}
