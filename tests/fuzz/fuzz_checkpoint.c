/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer harness for the checkpoint reader: arbitrary bytes as the body
 * of a checkpoint -> a checkpoint refused with a message, or one whose
 * saved state fits its model and can be replayed and stepped; never a
 * crash, a leak, undefined behaviour or an allocation the bytes do not
 * justify. The harness appends the SHA-256 of the bytes (the corpus holds
 * checkpoints without their last 32 bytes), so that mutations get past the
 * digest to the reader and the validator behind it. */
#define _GNU_SOURCE /* mkstemps */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "checkpoint.h"
#include "checkpoint_internal.h"
#include "diag.h"
#include "model_load.h"
#include "output_h5.h"
#include "plugin_registry.h"
#include "sim.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* A checkpoint that passed its checks: replay its records into an HDF5 file
 * and take a few steps from its state, with the invariants checked. */
static void exercise(cc_checkpoint *c, const cc_model *m)
{
    cc_error err = {{0}};
    char path[] = "/tmp/fuzz_checkpoint_XXXXXX.h5";
    int fd = mkstemps(path, 3);
    if (fd < 0) return;
    close(fd);
    cc_h5 *h5 = cc_h5_create(path, m, c->seed, &err);
    for (long s = 0; h5 && s < c->n_done; s++)
        if (cc_h5_begin_sample(h5, s, &err) != 0 || cc_sbuf_replay(&c->bufs[s], h5, &err) != 0 ||
            cc_h5_end_sample(h5, &c->sums[s], &err) != 0)
            break;
    if (h5) cc_h5_abort(h5);
    unlink(path);
    if (!c->has_current) return;
    cc_sim *sim = cc_ckpt_restore_sim(m, c->seed, c->current, 1, &c->sim, &err);
    if (!sim) abort(); /* checked states restore */
    for (int i = 0; i < 3 && sim->step < m->steps; i++)
        if (cc_sim_step(sim, &err) != 0) break;
    cc_sim_free(sim);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    unsigned char *bytes = malloc(size + CC_CHECKPOINT_DIGEST_SIZE);
    if (!bytes) return 0;
    if (size) memcpy(bytes, data, size);
    cc_checkpoint_seal(bytes, size + CC_CHECKPOINT_DIGEST_SIZE);

    static cc_plugin_registry *reg;
    if (!reg) reg = cc_registry_new(cc_static_plugins);

    cc_error err = {{0}};
    cc_checkpoint *c =
        cc_checkpoint_read_bytes("fuzz.ckpt", bytes, size + CC_CHECKPOINT_DIGEST_SIZE, &err);
    free(bytes);
    if (!c) {
        if (!err.message[0]) abort(); /* a refused checkpoint must say why */
        return 0;
    }
    size_t n_sets;
    const char *const *sets = cc_checkpoint_sets(c, &n_sets);
    cc_model m;
    cc_diag diag = {0};
    if (cc_model_load_text(&m, cc_checkpoint_source(c), cc_checkpoint_text(c), sets, n_sets, reg,
                           &diag) == 0) {
        if (cc_checkpoint_check(c, &m, &err) == 0)
            exercise(c, &m);
        else if (!err.message[0])
            abort();
        cc_checkpoint_check_plugins(c, &m, &err); /* built in here: differs from a file */
        cc_model_free(&m);
    }
    cc_diag_free(&diag);
    cc_checkpoint_free(c);
    return 0;
}
