/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer harness for the model loader: YAML text and --set overrides ->
 * validated model or diagnostics, never a crash, a leak or undefined
 * behaviour. Input: the YAML text, then optionally a NUL byte followed by
 * NUL-separated `KEY=VALUE` overrides (at most 8). */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "diag.h"
#include "model_load.h"
#include "plugin_registry.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

enum { MAX_SETS = 8 };

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *buf = malloc(size + 1);
    if (!buf) return 0;
    memcpy(buf, data, size);
    buf[size] = '\0';

    const char *sets[MAX_SETS];
    size_t n_sets = 0;
    size_t text_len = strlen(buf);
    for (size_t at = text_len + 1; at < size && n_sets < MAX_SETS;) {
        sets[n_sets++] = buf + at;
        at += strlen(buf + at) + 1;
    }

    static cc_plugin_registry *reg;
    if (!reg) reg = cc_registry_new(cc_static_plugins);

    cc_model model;
    cc_diag diag = {0};
    if (cc_model_load_text(&model, "fuzz.yaml", buf, sets, n_sets, reg, &diag) == 0) {
        /* A model that loads must be one the engine can run. */
        if (!(model.dt > 0) || model.n_cells < 1 || model.samples < 1 || model.record_every < 1 ||
            !(model.spacing > 2 * model.params.L0))
            abort();
        for (int k = 0; k < CC_KIND_COUNT; k++)
            if (!model.mechanism[k].descriptor) abort();
        cc_model_free(&model);
    } else if (diag.errors == 0) {
        abort(); /* a refused model must say why */
    }
    cc_diag_free(&diag);
    free(buf);
    return 0;
}
