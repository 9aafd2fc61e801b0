/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The checkpoint file (core/io/checkpoint_file.h).
 *
 * The file: the magic "CCCKPT01", a format version, then fields in native
 * byte order (strings as a 64-bit length and bytes), and last the SHA-256
 * of everything before it: the run's identity and options, the finished
 * samples' summaries and buffers, then the current sample's buffer and its
 * full state. Reading checks every length against the bytes left and every
 * string for what it may hold; checkpoint_check.c checks the state against
 * the model. */
#include "checkpoint_file.h"

#include <errno.h>
#include <fcntl.h>
#include <nettle/sha2.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cellclutch/cellclutch.h"
#include "checkpoint_internal.h"
#include "plugin_kinds.h"
#include "rng.h"
#include "sample_buffer.h"
#include "sample_bytes.h"
#include "sha256_file.h"
#include "sim.h"
#include "temp_file.h"

#define MAGIC "CCCKPT01"
#define FORMAT_VERSION                                                                             \
    8 /* 4: the boundary plugin's state block; 5: the provenance; 6: libdeflate's version in it;   \
         7: the adhesions' anchors and displacements on an elastic substrate; 8: the records'      \
         anchors and grid of an elastic substrate (record.h's groups) */
#define DIGEST_SIZE CC_CHECKPOINT_DIGEST_SIZE
_Static_assert(DIGEST_SIZE == SHA256_DIGEST_SIZE, "the checkpoint ends with a SHA-256");
/* Every array of cc_state comes from its lists (state.h); the assertions
 * below fail to compile when cc_state gains a field outside them, so the
 * checkpoint cannot silently miss one. */
#define STATE_CELL_ARRAYS     CC_STATE_CELL_ARRAYS
#define COUNT_ONE(type, name) +1
enum { STATE_ARRAY_COUNT = 0 CC_STATE_CELL_ARRAYS(COUNT_ONE) CC_STATE_ADHESION_ARRAYS(COUNT_ONE) };
#undef COUNT_ONE
/* the cell arrays, then the adhesion arrays, are the pointers from x to order */
_Static_assert(offsetof(cc_state, order) - offsetof(cc_state, x) ==
                   (STATE_ARRAY_COUNT - 1) * sizeof(void *),
               "cc_state has arrays that its lists in state.h do not name");
_Static_assert(offsetof(cc_state, next_id) == offsetof(cc_state, order) + sizeof(void *) &&
                   offsetof(cc_state, layer) ==
                       offsetof(cc_state, boundary) + sizeof(cc_boundary_slot) &&
                   sizeof(cc_state) - (offsetof(cc_state, layer) + sizeof(cc_layer_slot)) <
                       _Alignof(cc_state), /* then only the padding */
               "cc_state has fields that the checkpoint does not save");
/* The layer slot is the substrate plugin's operations, bound again when the
 * sample is restored: nothing of it is saved. */
/* Of the boundary slot the checkpoint saves the state block; the plugin is
 * bound again and its shape described again when the sample is restored. */
_Static_assert(offsetof(cc_boundary_slot, state_size) ==
                       offsetof(cc_boundary_slot, shape) + sizeof(cc_boundary_shape) &&
                   offsetof(cc_boundary_slot, shape) ==
                       offsetof(cc_boundary_slot, instance) + sizeof(void *) &&
                   sizeof(cc_boundary_slot) ==
                       offsetof(cc_boundary_slot, state) + CC_BOUNDARY_STATE_MAX,
               "cc_boundary_slot has fields that the checkpoint does not save");

/* ---- writing -------------------------------------------------------------- */

typedef struct writer {
    FILE *f;
    struct sha256_ctx hash;
    int failed, error;
} writer;

static void put(writer *w, const void *p, size_t n)
{
    if (w->failed || n == 0) return;
    if (fwrite(p, 1, n, w->f) != n) {
        w->failed = 1;
        w->error = errno;
        return;
    }
    sha256_update(&w->hash, n, p);
}

static void put_i64(writer *w, int64_t v)
{
    put(w, &v, sizeof v);
}
static void put_u64(writer *w, uint64_t v)
{
    put(w, &v, sizeof v);
}
static void put_f64(writer *w, double v)
{
    put(w, &v, sizeof v);
}

static void put_str(writer *w, const char *s)
{
    uint64_t n = s ? strlen(s) : 0;
    put_u64(w, s ? n : UINT64_MAX); /* UINT64_MAX: no string */
    put(w, s, n);
}

/* The writer as a sink of the serializer of a sample (sample_bytes.h). */
static void sink_put(void *w, const void *p, size_t n)
{
    put(w, p, n);
}

static void put_summary(writer *w, const cc_sample_summary *s)
{
    cc_sample_bytes_put_summary(&(cc_byte_sink){sink_put, w}, s);
}

static void put_buffer(writer *w, const cc_sample_buffer *b)
{
    cc_sample_bytes_put_buffer(&(cc_byte_sink){sink_put, w}, b);
}

static void put_sim(writer *w, const cc_sim *sim)
{
    const cc_state *st = &sim->st;
    put_i64(w, sim->step);
    put_f64(w, sim->time);
    put_summary(w, &sim->totals);
    put_f64(w, sim->cycle_sum);
    put_i64(w, sim->cycle_count);
    const cc_rng *r = cc_rng_of(sim->rng);
    for (int i = 0; i < 4; i++)
        put_u64(w, r->s[i]);
    put_u64(w, st->n);
    put_u64(w, st->A);
    put_i64(w, st->next_id);
    put_u64(w, st->boundary.state_size);
    put(w, st->boundary.state, st->boundary.state_size);
    /* An open chain has one spring fewer than cells: the last slot is
     * never set nor read, and is saved as 0 (springs are saved apart). */
#define PUT_CELL(type, name)                                                                       \
    if (strcmp(#name, "spring") != 0) put(w, st->name, st->n * sizeof(type));
    STATE_CELL_ARRAYS(PUT_CELL)
#undef PUT_CELL
    size_t springs = cc_spring_count(st);
    put(w, st->spring, springs * sizeof *st->spring);
    for (size_t j = springs; j < st->n; j++)
        put_f64(w, 0.0);
#define PUT_ADHESIONS(type, name) put(w, st->name, st->n * st->A * sizeof(type));
    CC_STATE_ADHESION_ARRAYS(PUT_ADHESIONS)
#undef PUT_ADHESIONS
}

static void put_plugins(writer *w, const cc_plugin_identity *plugins)
{
    put_u64(w, CC_KIND_COUNT);
    for (int k = 0; k < CC_KIND_COUNT; k++) {
        put_str(w, plugins[k].name);
        put_str(w, plugins[k].path);
        put(w, plugins[k].sha256, CC_SHA256_SIZE);
    }
}

int cc_checkpoint_write(const char *path, const cc_checkpoint_contents *x, cc_error *err)
{
    cc_temp tmp;
    if (cc_temp_open(&tmp, "checkpoint", path, err) != 0) return -1;
    writer w = {.f = cc_temp_stream(&tmp, err)};
    if (!w.f) {
        cc_temp_discard(&tmp);
        return -1;
    }
    sha256_init(&w.hash);
    put(&w, MAGIC, 8);
    put_u64(&w, FORMAT_VERSION);
    put_str(&w, CELLCLUTCH_VERSION);
    cc_provenance prov;
    cc_provenance_get(&prov);
    put_u64(&w, CC_PROVENANCE_FIELDS);
    for (int i = 0; i < CC_PROVENANCE_FIELDS; i++) {
        put_str(&w, prov.key[i]);
        put_str(&w, prov.value[i]);
    }
    put_str(&w, x->folder);
    put_str(&w, x->model->source);
    put_str(&w, x->model->text);
    put_u64(&w, x->n_sets);
    for (size_t i = 0; i < x->n_sets; i++)
        put_str(&w, x->sets[i]);
    put_u64(&w, x->seed);
    put_i64(&w, x->samples);
    put_i64(&w, x->check_invariants);
    put_str(&w, x->output_path);
    put_str(&w, x->summary_path);
    put_i64(&w, x->every);
    put_f64(&w, x->wall);
    put_plugins(&w, x->plugins);
    put_i64(&w, x->n_done);
    for (long s = 0; s < x->n_done; s++) {
        put_summary(&w, &x->sums[s]);
        put_buffer(&w, &x->bufs[s]);
    }
    const cc_sim *sim = x->sim;
    put_i64(&w, sim ? 1 : 0);
    if (sim) {
        put_i64(&w, sim->sample);
        put_buffer(&w, x->cur);
        put_sim(&w, sim);
    }
    unsigned char digest[DIGEST_SIZE];
    sha256_digest(&w.hash, DIGEST_SIZE, digest);
    put(&w, digest, DIGEST_SIZE);
    int failed = w.failed, e = w.error;
    if (fclose(w.f) != 0 && !failed) {
        failed = 1;
        e = errno;
    }
    int rc = 0;
    if (failed)
        rc = cc_error_set(err, "cannot write checkpoint '%s': %s", path, strerror(e));
    else
        rc = cc_temp_publish(&tmp, err);
    if (failed) cc_temp_discard(&tmp);
    return rc;
}

/* ---- reading -------------------------------------------------------------- */

/* A signed count or flag in [lo, hi]; lo when bad. */
static int64_t get_count(cc_byte_reader *r, const char *field, int64_t lo, int64_t hi)
{
    r->field = field;
    int64_t v = cc_bytes_i64(r);
    if (!r->bad && (v < lo || v > hi))
        cc_bytes_refuse(r, "%lld, expected %lld to %lld", (long long)v, (long long)lo,
                        (long long)hi);
    return r->bad ? lo : v;
}

/* What a string may hold: a name (a path, a --set option: no control
 * characters, which a message would print to the terminal) or a text (the
 * model's YAML: lines and tabs). Neither holds a NUL byte. */
enum { STR_NAME, STR_TEXT };
enum { REQUIRED = 0, MAY_BE_NONE = 1 };

static int allowed_char(unsigned char c, int kind)
{
    if (c >= 0x20 && c != 0x7f) return 1;
    return kind == STR_TEXT && (c == '\n' || c == '\t' || c == '\r');
}

/* A string (malloc'd; NULL for none or when bad). */
static char *get_str(cc_byte_reader *r, const char *field, int kind, int may_be_none)
{
    r->field = field;
    uint64_t n = cc_bytes_u64(r);
    if (r->bad) return NULL;
    if (n == UINT64_MAX) {
        if (!may_be_none) cc_bytes_refuse(r, "missing");
        return NULL;
    }
    if (n > cc_bytes_left(r)) {
        cc_bytes_refuse(r, "a length of %llu bytes, %zu left in the file", (unsigned long long)n,
                        cc_bytes_left(r));
        return NULL;
    }
    char *s = malloc(n + 1);
    if (!s) {
        cc_bytes_refuse(r, "out of memory for %llu bytes", (unsigned long long)n);
        return NULL;
    }
    cc_bytes_get(r, s, n);
    s[n] = '\0';
    for (size_t i = 0; !r->bad && i < n; i++)
        if (!allowed_char((unsigned char)s[i], kind))
            cc_bytes_refuse(r, "byte %zu is %s", i, s[i] ? "a control character" : "NUL");
    if (r->bad) {
        free(s);
        return NULL;
    }
    return s;
}

static void get_boundary(cc_byte_reader *r, cc_saved_sim *v)
{
    v->boundary_state_size = cc_bytes_size(r, "boundary state size", 0, CC_BOUNDARY_STATE_MAX);
    r->field = "boundary state";
    if (!r->bad) cc_bytes_get(r, v->boundary_state, v->boundary_state_size);
}

static void get_sim(cc_byte_reader *r, cc_saved_sim *v)
{
    v->step = (long)get_count(r, "step", 0, INT64_MAX);
    r->field = "time";
    v->time = cc_bytes_f64(r);
    cc_sample_bytes_get_summary(r, &v->totals);
    r->field = "cycle times";
    v->cycle_sum = cc_bytes_f64(r);
    v->cycle_count = (long)get_count(r, "cycle count", 0, INT64_MAX);
    r->field = "random stream";
    for (int i = 0; i < 4; i++)
        v->rng[i] = cc_bytes_u64(r);
    v->n = cc_bytes_size(r, "cells", 1, CC_CKPT_MAX_CELLS);
    v->A = cc_bytes_size(r, "adhesions per cell", 1, CC_CKPT_MAX_A);
    v->next_id = (long)get_count(r, "next cell id", 1, INT64_MAX);
    get_boundary(r, v);
    if (r->bad) return;
        /* n <= 10^7 and A <= 2^20: n A cannot overflow */
#define GET_CELL(type, name)                                                                       \
    if (strcmp(#name, "spring") != 0)                                                              \
        v->name = cc_bytes_array(r, "cell " #name, v->n, sizeof(type));
    STATE_CELL_ARRAYS(GET_CELL)
#undef GET_CELL
    v->spring =
        cc_bytes_array(r, "cell spring", v->n, sizeof *v->spring); /* written after the rest */
#define GET_ADHESIONS(type, name)                                                                  \
    v->name = cc_bytes_array(r, "adhesion " #name, v->n * v->A, sizeof(type));
    CC_STATE_ADHESION_ARRAYS(GET_ADHESIONS)
#undef GET_ADHESIONS
}

static void saved_sim_free(cc_saved_sim *v)
{
#define FREE_ARRAY(type, name) free(v->name);
    STATE_CELL_ARRAYS(FREE_ARRAY)
    CC_STATE_ADHESION_ARRAYS(FREE_ARRAY)
#undef FREE_ARRAY
    memset(v, 0, sizeof *v);
}

void cc_plugin_identities_free(cc_plugin_identity *plugins)
{
    for (int k = 0; k < CC_KIND_COUNT; k++) {
        free(plugins[k].name);
        free(plugins[k].path);
        plugins[k] = (cc_plugin_identity){0};
    }
}

static void get_plugins(cc_byte_reader *r, cc_plugin_identity *plugins)
{
    cc_bytes_size(r, "plugins", CC_KIND_COUNT, CC_KIND_COUNT);
    static const unsigned char zero[CC_SHA256_SIZE];
    for (int k = 0; !r->bad && k < CC_KIND_COUNT; k++) {
        plugins[k].name = get_str(r, "plugin name", STR_NAME, REQUIRED);
        plugins[k].path = get_str(r, "plugin path", STR_NAME, MAY_BE_NONE);
        r->field = "plugin SHA-256";
        cc_bytes_get(r, plugins[k].sha256, CC_SHA256_SIZE);
        if (!r->bad && !plugins[k].path && memcmp(plugins[k].sha256, zero, CC_SHA256_SIZE) != 0)
            cc_bytes_refuse(r, "a built-in %s plugin with a file digest", cc_kind_name((cc_kind)k));
    }
}

void cc_checkpoint_free(cc_checkpoint *c)
{
    if (!c) return;
    free(c->path);
    free(c->folder);
    free(c->source);
    free(c->text);
    for (size_t i = 0; i < c->n_sets; i++)
        free(c->sets[i]);
    free(c->sets);
    free(c->output_path);
    free(c->summary_path);
    for (int i = 0; i < CC_PROVENANCE_FIELDS; i++) {
        free(c->provenance_key[i]);
        free(c->provenance_value[i]);
    }
    cc_plugin_identities_free(c->plugins);
    if (c->bufs)
        for (long s = 0; s < c->n_done; s++)
            cc_sbuf_free(&c->bufs[s]);
    free(c->bufs);
    free(c->sums);
    cc_sbuf_free(&c->cur);
    saved_sim_free(&c->sim);
    free(c);
}

/* The run's identity and options. */
static void get_run(cc_byte_reader *r, cc_checkpoint *c)
{
    c->folder = get_str(r, "folder", STR_NAME, REQUIRED);
    c->source = get_str(r, "model source", STR_NAME, REQUIRED);
    c->text = get_str(r, "model text", STR_TEXT, REQUIRED);
    uint64_t n_sets = cc_bytes_size(r, "--set options", 0, cc_bytes_left(r) / 8);
    if (!r->bad && n_sets && !(c->sets = calloc(n_sets, sizeof *c->sets)))
        cc_bytes_refuse(r, "out of memory");
    for (uint64_t i = 0; !r->bad && i < n_sets; i++) {
        c->sets[i] = get_str(r, "--set option", STR_NAME, REQUIRED);
        c->n_sets = i + 1;
    }
    r->field = "seed";
    c->seed = cc_bytes_u64(r);
    c->samples = (long)get_count(r, "samples", 1, CC_CKPT_MAX_SAMPLES);
    c->check_invariants = (int)get_count(r, "check_invariants", 0, 1);
    c->output_path = get_str(r, "output", STR_NAME, MAY_BE_NONE);
    c->summary_path = get_str(r, "summary", STR_NAME, MAY_BE_NONE);
    c->every = (long)get_count(r, "checkpoint_every", 1, (int64_t)1e15);
    r->field = "wall_seconds";
    c->wall = cc_bytes_f64(r);
    if (!r->bad && !(c->wall >= 0 && c->wall <= 1e15))
        cc_bytes_refuse(r, "%g, expected 0 to 1e15", c->wall);
    get_plugins(r, c->plugins);
}

/* Each finished sample takes at least its summary and four counts. */
enum { FINISHED_SAMPLE_BYTES = CC_SAMPLE_BYTES_LEAST };

static void get_samples(cc_byte_reader *r, cc_checkpoint *c)
{
    uint64_t fit = cc_bytes_left(r) / FINISHED_SAMPLE_BYTES;
    c->n_done = (long)get_count(r, "finished samples", 0,
                                (int64_t)(fit < (uint64_t)c->samples ? fit : (uint64_t)c->samples));
    if (!r->bad && c->n_done &&
        (!(c->sums = calloc((size_t)c->n_done, sizeof *c->sums)) ||
         !(c->bufs = calloc((size_t)c->n_done, sizeof *c->bufs))))
        cc_bytes_refuse(r, "out of memory for %ld samples", c->n_done);
    for (long s = 0; !r->bad && s < c->n_done; s++) {
        r->sample = s;
        cc_sample_bytes_get_summary(r, &c->sums[s]);
        cc_sample_bytes_get_buffer(r, &c->bufs[s]);
    }
    r->sample = -1;
    c->has_current = (int)get_count(r, "current sample", 0, c->n_done < c->samples ? 1 : 0);
    if (r->bad || !c->has_current) return;
    c->current = (long)get_count(r, "current sample index", c->n_done, c->n_done);
    r->sample = c->current;
    cc_sample_bytes_get_buffer(r, &c->cur);
    get_sim(r, &c->sim);
}

/* The magic and the version: refused before the digest is checked, so that
 * a file from another version says so. 0, or -1 with a message. */
static int check_header(const char *name, const unsigned char *bytes, size_t n, cc_error *err)
{
    if (n < 8 + 8 + DIGEST_SIZE || memcmp(bytes, MAGIC, 8) != 0)
        return cc_error_set(err, "'%s' is not a cellclutch checkpoint", name);
    uint64_t version;
    memcpy(&version, bytes + 8, sizeof version);
    if (version != FORMAT_VERSION)
        return cc_error_set(err,
                            "checkpoint '%s' is of format %llu; this is cellclutch %s (format "
                            "%d): resume it with the version that wrote it",
                            name, (unsigned long long)version, CELLCLUTCH_VERSION, FORMAT_VERSION);
    unsigned char digest[DIGEST_SIZE];
    cc_sha256_bytes(bytes, n - DIGEST_SIZE, digest);
    if (memcmp(digest, bytes + n - DIGEST_SIZE, DIGEST_SIZE) != 0)
        return cc_error_set(
            err, "checkpoint '%s' is damaged or truncated (its SHA-256 does not match)", name);
    return 0;
}

void cc_checkpoint_seal(unsigned char *bytes, size_t n)
{
    if (n < DIGEST_SIZE) return;
    cc_sha256_bytes(bytes, n - DIGEST_SIZE, bytes + n - DIGEST_SIZE);
}

cc_checkpoint *cc_checkpoint_read_bytes(const char *name, const unsigned char *bytes, size_t n,
                                        cc_error *err)
{
    if (check_header(name, bytes, n, err) != 0) return NULL;
    cc_checkpoint *c = calloc(1, sizeof *c);
    if (!c || !(c->path = strdup(name))) {
        free(c);
        cc_error_set(err, "out of memory");
        return NULL;
    }
    cc_byte_reader r = {.p = bytes, .n = n - DIGEST_SIZE, .at = 16, .sample = -1};
    char *made_by = get_str(&r, "cellclutch version", STR_NAME, REQUIRED);
    if (!r.bad && strcmp(made_by, CELLCLUTCH_VERSION) != 0) {
        cc_error_set(err,
                     "checkpoint '%s' was written by cellclutch %s; this is cellclutch %s: "
                     "resume it with the version that wrote it",
                     name, made_by, CELLCLUTCH_VERSION);
        free(made_by);
        cc_checkpoint_free(c);
        return NULL;
    }
    free(made_by);
    /* the provenance of the program that wrote it, the fields of provenance.h */
    r.field = "provenance";
    uint64_t n_prov = cc_bytes_u64(&r);
    if (!r.bad && n_prov != CC_PROVENANCE_FIELDS)
        cc_bytes_refuse(&r, "%llu provenance fields where %d", (unsigned long long)n_prov,
                        CC_PROVENANCE_FIELDS);
    for (int i = 0; !r.bad && i < CC_PROVENANCE_FIELDS; i++) {
        c->provenance_key[i] = get_str(&r, "provenance key", STR_NAME, REQUIRED);
        c->provenance_value[i] = get_str(&r, "provenance value", STR_NAME, REQUIRED);
    }
    get_run(&r, c);
    get_samples(&r, c);
    r.field = "end";
    r.sample = -1;
    if (!r.bad && r.at != r.n) cc_bytes_refuse(&r, "%zu bytes after the last field", r.n - r.at);
    if (r.bad) {
        cc_error_set(err, "checkpoint '%s' is refused: %s", name, r.why);
        cc_checkpoint_free(c);
        return NULL;
    }
    return c;
}

/* The whole of a regular file (a device, FIFO or folder is refused before
 * it is read). */
static unsigned char *read_whole(const char *path, size_t *n, cc_error *err)
{
    int fd = open(path, O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) {
        cc_error_set(err, "cannot open checkpoint '%s': %s", path, strerror(errno));
        return NULL;
    }
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        close(fd);
        cc_error_set(err, "checkpoint '%s' is not a regular file", path);
        return NULL;
    }
    size_t size = (size_t)st.st_size, len = 0;
    unsigned char *buf = malloc(size ? size : 1);
    if (!buf) {
        close(fd);
        cc_error_set(err, "cannot read checkpoint '%s': out of memory for %zu bytes", path, size);
        return NULL;
    }
    while (len < size) {
        ssize_t got = read(fd, buf + len, size - len);
        if (got < 0 && errno == EINTR) continue;
        if (got <= 0) break;
        len += (size_t)got;
    }
    int e = errno;
    close(fd);
    if (len != size) {
        free(buf);
        cc_error_set(err, "cannot read checkpoint '%s': %s", path,
                     len < size ? "it shrank while being read" : strerror(e));
        return NULL;
    }
    *n = len;
    return buf;
}

cc_checkpoint *cc_checkpoint_read(const char *path, cc_error *err)
{
    size_t len = 0;
    unsigned char *bytes = read_whole(path, &len, err);
    if (!bytes) return NULL;
    cc_checkpoint *c = cc_checkpoint_read_bytes(path, bytes, len, err);
    free(bytes);
    return c;
}

const char *cc_checkpoint_source(const cc_checkpoint *c)
{
    return c->source;
}
const char *cc_checkpoint_text(const cc_checkpoint *c)
{
    return c->text;
}
const char *cc_checkpoint_folder(const cc_checkpoint *c)
{
    return c->folder;
}
const char *cc_checkpoint_output(const cc_checkpoint *c)
{
    return c->output_path;
}
const char *cc_checkpoint_summary(const cc_checkpoint *c)
{
    return c->summary_path;
}
long cc_checkpoint_sample(const cc_checkpoint *c)
{
    return c->has_current ? c->current : c->n_done;
}
long cc_checkpoint_step(const cc_checkpoint *c)
{
    return c->has_current ? c->sim.step : 0;
}

const char *const *cc_checkpoint_sets(const cc_checkpoint *c, size_t *n)
{
    *n = c->n_sets;
    return (const char *const *)c->sets;
}

/* ---- plugins -------------------------------------------------------------- */

static int built_in(const char *path)
{
    return !path || strcmp(path, "(built in)") == 0;
}

int cc_plugin_identify(const cc_model *m, cc_plugin_identity *out, cc_error *err)
{
    for (int k = 0; k < CC_KIND_COUNT; k++) {
        const cc_mechanism *mech = &m->mechanism[k];
        out[k] = (cc_plugin_identity){0};
        out[k].name = strdup(mech->descriptor ? mech->descriptor->name : "");
        if (!out[k].name) return cc_error_set(err, "out of memory");
        if (built_in(mech->path)) continue;
        if (!(out[k].path = strdup(mech->path))) return cc_error_set(err, "out of memory");
        if (cc_sha256_file("plugin file", mech->path, out[k].sha256, err) != 0) return -1;
    }
    return 0;
}

/* Whether the plugin of kind k that m loaded is the one `was` records. */
static int same_plugin(const cc_model *m, int k, const cc_plugin_identity *was, const char *ckpt,
                       cc_error *err)
{
    const cc_mechanism *mech = &m->mechanism[k];
    const char *kind = cc_kind_name((cc_kind)k);
    const char *name = mech->descriptor ? mech->descriptor->name : "";
    const char *path = built_in(mech->path) ? NULL : mech->path;
    if (strcmp(name, was->name) != 0)
        return cc_error_set(err,
                            "checkpoint '%s': the %s plugin is now '%s' (%s); the run used '%s' "
                            "(%s)",
                            ckpt, kind, name, path ? path : "built in", was->name,
                            was->path ? was->path : "built in");
    if (!path != !was->path)
        return cc_error_set(err,
                            "checkpoint '%s': the %s plugin '%s' is now %s%s; the run used it %s%s",
                            ckpt, kind, name, path ? "loaded from " : "built in", path ? path : "",
                            was->path ? "from " : "built in", was->path ? was->path : "");
    if (!path) return 0;
    unsigned char now[CC_SHA256_SIZE];
    if (cc_sha256_file("plugin file", path, now, err) != 0) return -1;
    if (memcmp(now, was->sha256, CC_SHA256_SIZE) == 0) return 0;
    char hex_now[CC_SHA256_HEX_SIZE], hex_was[CC_SHA256_HEX_SIZE];
    cc_sha256_hex(now, hex_now);
    cc_sha256_hex(was->sha256, hex_was);
    return cc_error_set(err,
                        "checkpoint '%s': the %s plugin '%s' (%s) has changed since the "
                        "checkpoint was written: its SHA-256 differs (now %s, the run's %s); "
                        "resume with the plugin file the run used",
                        ckpt, kind, name, path, hex_now, hex_was);
}

int cc_checkpoint_check_plugins(const cc_checkpoint *c, const cc_model *m, cc_error *err)
{
    for (int k = 0; k < CC_KIND_COUNT; k++)
        if (same_plugin(m, k, &c->plugins[k], c->path, err) != 0) return -1;
    return 0;
}

const char *cc_checkpoint_provenance(const cc_checkpoint *c, const char *key)
{
    for (int i = 0; key && i < CC_PROVENANCE_FIELDS; i++)
        if (c->provenance_key[i] && !strcmp(c->provenance_key[i], key))
            return c->provenance_value[i];
    return NULL;
}
