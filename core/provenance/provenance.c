/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The provenance fields (provenance.h). This room links GSL, HDF5,
 * libyaml and libdeflate only to ask their versions. */
#include "provenance.h"

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_version.h>
#include <hdf5.h>
#include <libdeflate.h>
#include <yaml.h>

void cc_provenance_get(cc_provenance *p)
{
    unsigned maj = 0, min = 0, rel = 0;
    snprintf(p->gsl, sizeof p->gsl, "%s", gsl_version);
    if (H5get_libversion(&maj, &min, &rel) >= 0)
        snprintf(p->hdf5, sizeof p->hdf5, "%u.%u.%u", maj, min, rel);
    else
        snprintf(p->hdf5, sizeof p->hdf5, "unknown");
    snprintf(p->libyaml, sizeof p->libyaml, "%s", yaml_get_version_string());
    /* libdeflate has no run-time version call: the version it was built
     * against */
    snprintf(p->libdeflate, sizeof p->libdeflate, "%s", LIBDEFLATE_VERSION_STRING);
    static const char *const keys[CC_PROVENANCE_FIELDS] = {
        "build_commit",   "build_tree_modified", "build_type",
        "build_compiler", "build_flags",         "gsl_version",
        "hdf5_version",   "libyaml_version",     "libdeflate_version"};
    const char *values[CC_PROVENANCE_FIELDS] = {cc_build_commit, cc_build_tree_modified,
                                                cc_build_type,   cc_build_compiler,
                                                cc_build_flags,  p->gsl,
                                                p->hdf5,         p->libyaml,
                                                p->libdeflate};
    for (int i = 0; i < CC_PROVENANCE_FIELDS; i++) {
        p->key[i] = keys[i];
        p->value[i] = values[i][0] ? values[i] : "unknown";
    }
}

/* The digests computed so far, by path. */
#define CACHE_SIZE 64
static struct {
    char *path;
    char hex[CC_SHA256_HEX_SIZE];
} cache[CACHE_SIZE];
static size_t cache_used;
static pthread_mutex_t cache_lock = PTHREAD_MUTEX_INITIALIZER;

void cc_provenance_plugin_sha256(const char *path, char hex[CC_SHA256_HEX_SIZE])
{
    if (!path || !path[0] || path[0] == '(') { /* "(built in)": the static table */
        snprintf(hex, CC_SHA256_HEX_SIZE, "%s", path && path[0] ? "built in" : "unknown");
        return;
    }
    pthread_mutex_lock(&cache_lock);
    for (size_t i = 0; i < cache_used; i++)
        if (!strcmp(cache[i].path, path)) {
            memcpy(hex, cache[i].hex, CC_SHA256_HEX_SIZE);
            pthread_mutex_unlock(&cache_lock);
            return;
        }
    unsigned char digest[CC_SHA256_SIZE];
    cc_error err;
    if (cc_sha256_file("plugin file", path, digest, &err) != 0) {
        snprintf(hex, CC_SHA256_HEX_SIZE, "unknown");
    } else {
        cc_sha256_hex(digest, hex);
        char *copy = cache_used < CACHE_SIZE ? strdup(path) : NULL;
        if (copy) {
            cache[cache_used].path = copy;
            memcpy(cache[cache_used].hex, hex, CC_SHA256_HEX_SIZE);
            cache_used++;
        }
    }
    pthread_mutex_unlock(&cache_lock);
}
