/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libcellclutch's versions, status words and message lists (engine.h). */
#include <stdlib.h>
#include <string.h>

#include "cellclutch/cellclutch.h"
#include "embed.h"

const char *cellclutch_version(void)
{
    return CELLCLUTCH_VERSION;
}

int cellclutch_api_major(void)
{
    return CELLCLUTCH_API_MAJOR;
}

const char *cellclutch_status_string(int status)
{
    switch (status) {
    case CELLCLUTCH_OK:
        return "ok";
    case CELLCLUTCH_STOPPED:
        return "stopped";
    case CELLCLUTCH_BAD_INPUT:
        return "bad input";
    case CELLCLUTCH_FAILED:
        return "failed";
    default:
        return "unknown";
    }
}

int cc_messages_add(cellclutch_messages *m, const char *line)
{
    char **lines = realloc(m->lines, (m->n + 1) * sizeof *lines);
    if (!lines) return -1;
    m->lines = lines;
    size_t len = strlen(line);
    char *copy = malloc(len + 1);
    if (!copy) return -1;
    memcpy(copy, line, len + 1);
    m->lines[m->n++] = copy;
    return 0;
}

cellclutch_messages *cc_messages_from_text(const char *text)
{
    cellclutch_messages *m = calloc(1, sizeof *m);
    if (!m) return NULL;
    const char *p = text ? text : "";
    while (*p) {
        const char *nl = strchr(p, '\n');
        size_t len = nl ? (size_t)(nl - p) : strlen(p);
        char *line = malloc(len + 1);
        if (!line) break;
        memcpy(line, p, len);
        line[len] = '\0';
        cc_messages_add(m, line);
        free(line);
        p += len + (nl ? 1 : 0);
    }
    return m;
}

size_t cellclutch_messages_count(const cellclutch_messages *m)
{
    return m ? m->n : 0;
}

const char *cellclutch_message(const cellclutch_messages *m, size_t i)
{
    return m && i < m->n ? m->lines[i] : NULL;
}

void cellclutch_messages_free(cellclutch_messages *m)
{
    if (!m) return;
    for (size_t i = 0; i < m->n; i++)
        free(m->lines[i]);
    free(m->lines);
    free(m);
}

int cc_embed_exit_code(int status)
{
    return status == CELLCLUTCH_BAD_INPUT ? 2 : status == CELLCLUTCH_OK ? 0 : 1;
}
