/* Checkpointed runs and their resumption (checkpoint.h).
 *
 * The file: the magic "CCCKPT01", a format version, then fields in native
 * byte order (strings as a 64-bit length and bytes), and last an FNV-1a
 * checksum of everything before it. A run records each sample into the HDF5
 * file and into a sample buffer; at every checkpoint it writes the finished
 * samples' buffers and summaries, the current sample's buffer and its full
 * state. Resuming replays the buffers into a new HDF5 file (the same writer
 * calls in the same order as the first run made) and continues the current
 * sample from its restored state, so the output is the one an uninterrupted
 * run writes. */
#include "checkpoint.h"

#include <errno.h>
#include <signal.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cellclutch/cellclutch.h"
#include "interrupt.h"
#include "output_h5.h"
#include "rng.h"
#include "sample_buffer.h"
#include "sim.h"
#include "temp_file.h"
#include "wall_clock.h"

#define MAGIC          "CCCKPT01"
#define FORMAT_VERSION 2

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
_Static_assert(offsetof(cc_state, boundary) == offsetof(cc_state, order) + sizeof(void *) &&
                   sizeof(cc_state) == offsetof(cc_state, next_id) + sizeof(long),
               "cc_state has fields that the checkpoint does not save");
_Static_assert(sizeof(cc_boundary_state) ==
                   2 * sizeof(int) + 3 * sizeof(double) + 2 * sizeof(int) + sizeof(double),
               "cc_boundary_state has fields that the checkpoint does not save");

/* ---- writing -------------------------------------------------------------- */

typedef struct writer {
    FILE *f;
    uint64_t hash;
    int failed, error;
} writer;

static void hash_bytes(uint64_t *h, const void *p, size_t n)
{
    const unsigned char *b = p;
    for (size_t i = 0; i < n; i++) {
        *h ^= b[i];
        *h *= 0x100000001b3ULL;
    }
}

static void put(writer *w, const void *p, size_t n)
{
    if (w->failed || n == 0) return;
    if (fwrite(p, 1, n, w->f) != n) {
        w->failed = 1;
        w->error = errno;
        return;
    }
    hash_bytes(&w->hash, p, n);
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

static void put_summary(writer *w, const cc_sample_summary *s)
{
    put_i64(w, s->sample);
    put_i64(w, s->steps);
    put_f64(w, s->time_final);
    put_i64(w, s->cells_initial);
    put_i64(w, s->cells_final);
    put_f64(w, s->com_initial);
    put_f64(w, s->com_final);
    put_i64(w, s->protrusions);
    put_f64(w, s->mean_cycle_time);
    put_i64(w, s->flips);
    put_f64(w, s->first_flip_time);
    put_i64(w, s->divisions);
}

#define SBUF_FRAME_ARRAYS(X) X(step) X(time) X(n_cells) X(n_springs) X(events_before)
#define SBUF_ROW_ARRAYS(X)                                                                         \
    X(id) X(parent) X(x) X(half_length) X(tension) X(traction) X(head_force) X(polarity) X(attached)

static void put_buffer(writer *w, const cc_sample_buffer *b)
{
    put_u64(w, b->n_frames);
    put_u64(w, b->n_rows);
    put_u64(w, b->n_spring_rows);
    put_u64(w, b->n_events);
#define PUT_FRAME(f) put(w, b->f, b->n_frames * sizeof *b->f);
    SBUF_FRAME_ARRAYS(PUT_FRAME)
#undef PUT_FRAME
#define PUT_ROW(f) put(w, b->f, b->n_rows * sizeof *b->f);
    SBUF_ROW_ARRAYS(PUT_ROW)
#undef PUT_ROW
    put(w, b->spring_tension, b->n_spring_rows * sizeof *b->spring_tension);
    for (size_t e = 0; e < b->n_events; e++) { /* by field: the struct has padding */
        const cc_event *ev = &b->events[e];
        put_i64(w, ev->step);
        put_f64(w, ev->time);
        put_i64(w, ev->kind);
        put_i64(w, ev->cell);
        put_i64(w, ev->other);
    }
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
    const cc_boundary_state *b = &st->boundary;
    put_i64(w, b->wall_left);
    put_i64(w, b->wall_right);
    put_f64(w, b->wall_left_x);
    put_f64(w, b->wall_right_x);
    put_f64(w, b->wall_stiffness);
    put_i64(w, b->ring);
    put_i64(w, b->ring_closed);
    put_f64(w, b->circumference);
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

/* What a running checkpointed run knows: its identity and options, and the
 * finished samples. */
typedef struct run_ctx {
    const cc_model *m;
    cc_run_options o;
    cc_checkpoint_options co;
    char *folder;       /* working folder of the run */
    double wall_before; /* wall seconds of earlier processes of this run */
    double started;
    cc_sample_summary *sums; /* o.samples entries, n_done filled */
    cc_sample_buffer *bufs;  /* the finished samples' records */
    long n_done;
} run_ctx;

/* Write the checkpoint: the finished samples and, when sim is not NULL, the
 * current one with its record so far. */
static int write_checkpoint(const run_ctx *x, const cc_sim *sim, const cc_sample_buffer *cur,
                            const char *h5_tmp, cc_error *err)
{
    const char *path = x->co.path;
    cc_temp tmp;
    if (cc_temp_open(&tmp, "checkpoint", path, err) != 0) return -1;
    writer w = {.f = cc_temp_stream(&tmp, err), .hash = 0xcbf29ce484222325ULL};
    if (!w.f) {
        cc_temp_discard(&tmp);
        return -1;
    }
    put(&w, MAGIC, 8);
    put_u64(&w, FORMAT_VERSION);
    put_str(&w, CELLCLUTCH_VERSION);
    put_str(&w, x->folder);
    put_str(&w, x->m->source);
    put_str(&w, x->m->text);
    put_u64(&w, x->co.n_sets);
    for (size_t i = 0; i < x->co.n_sets; i++)
        put_str(&w, x->co.sets[i]);
    put_u64(&w, x->o.seed);
    put_i64(&w, x->o.samples);
    put_i64(&w, x->o.check_invariants);
    put_str(&w, x->o.output_path);
    put_str(&w, x->o.summary_path);
    put_i64(&w, x->co.every);
    put_str(&w, x->co.path);
    put_str(&w, h5_tmp);
    put_i64(&w, (int64_t)getpid());
    put_f64(&w, x->wall_before + (cc_wall_seconds() - x->started));
    put_i64(&w, x->n_done);
    for (long s = 0; s < x->n_done; s++) {
        put_summary(&w, &x->sums[s]);
        put_buffer(&w, &x->bufs[s]);
    }
    put_i64(&w, sim ? 1 : 0);
    if (sim) {
        put_i64(&w, sim->sample);
        put_buffer(&w, cur);
        put_sim(&w, sim);
    }
    uint64_t hash = w.hash;
    put(&w, &hash, sizeof hash);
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

typedef struct reader {
    const unsigned char *p;
    size_t n, at;
    int bad;
} reader;

static void get(reader *r, void *out, size_t n)
{
    if (r->bad || n > r->n - r->at) {
        r->bad = 1;
        if (out && n) memset(out, 0, n);
        return;
    }
    if (n) memcpy(out, r->p + r->at, n);
    r->at += n;
}

static int64_t get_i64(reader *r)
{
    int64_t v;
    get(r, &v, sizeof v);
    return v;
}

static uint64_t get_u64(reader *r)
{
    uint64_t v;
    get(r, &v, sizeof v);
    return v;
}

static double get_f64(reader *r)
{
    double v;
    get(r, &v, sizeof v);
    return v;
}

/* A string (malloc'd; NULL for none or when bad). */
static char *get_str(reader *r)
{
    uint64_t n = get_u64(r);
    if (r->bad || n == UINT64_MAX) return NULL;
    if (n > r->n - r->at) {
        r->bad = 1;
        return NULL;
    }
    char *s = malloc(n + 1);
    if (!s) {
        r->bad = 1;
        return NULL;
    }
    get(r, s, n);
    s[n] = '\0';
    return s;
}

/* n elements of `size` bytes into a new array (NULL for none). */
static void *get_array(reader *r, size_t n, size_t size)
{
    if (r->bad || n == 0) return NULL;
    if (size && n > (r->n - r->at) / size) {
        r->bad = 1;
        return NULL;
    }
    void *a = malloc(n * size);
    if (!a) {
        r->bad = 1;
        return NULL;
    }
    get(r, a, n * size);
    return a;
}

static void get_summary(reader *r, cc_sample_summary *s)
{
    s->sample = get_i64(r);
    s->steps = get_i64(r);
    s->time_final = get_f64(r);
    s->cells_initial = get_i64(r);
    s->cells_final = get_i64(r);
    s->com_initial = get_f64(r);
    s->com_final = get_f64(r);
    s->protrusions = get_i64(r);
    s->mean_cycle_time = get_f64(r);
    s->flips = get_i64(r);
    s->first_flip_time = get_f64(r);
    s->divisions = get_i64(r);
}

static void get_buffer(reader *r, cc_sample_buffer *b)
{
    memset(b, 0, sizeof *b);
    b->n_frames = b->cap_frames = get_u64(r);
    b->n_rows = b->cap_rows = get_u64(r);
    b->n_spring_rows = b->cap_spring_rows = get_u64(r);
    b->n_events = b->cap_events = get_u64(r);
#define GET_FRAME(f) b->f = get_array(r, b->n_frames, sizeof *b->f);
    SBUF_FRAME_ARRAYS(GET_FRAME)
#undef GET_FRAME
#define GET_ROW(f) b->f = get_array(r, b->n_rows, sizeof *b->f);
    SBUF_ROW_ARRAYS(GET_ROW)
#undef GET_ROW
    b->spring_tension = get_array(r, b->n_spring_rows, sizeof *b->spring_tension);
    if (r->bad || b->n_events > (r->n - r->at) / (5 * 8)) {
        r->bad = 1;
        return;
    }
    if (b->n_events && !(b->events = calloc(b->n_events, sizeof *b->events))) {
        r->bad = 1;
        return;
    }
    for (size_t e = 0; e < b->n_events; e++) {
        cc_event *ev = &b->events[e];
        ev->step = get_i64(r);
        ev->time = get_f64(r);
        ev->kind = (int)get_i64(r);
        ev->cell = get_i64(r);
        ev->other = get_i64(r);
    }
    /* the frame structure must fit the rows */
    size_t rows = 0, springs = 0;
    for (size_t i = 0; !r->bad && i < b->n_frames; i++) {
        rows += b->n_cells[i];
        springs += b->n_springs[i];
        if (b->events_before[i] > b->n_events) r->bad = 1;
    }
    if (rows != b->n_rows || springs != b->n_spring_rows) r->bad = 1;
}

/* The saved state of a sample, as read. */
typedef struct saved_sim {
    long step;
    double time;
    cc_sample_summary totals;
    double cycle_sum;
    long cycle_count;
    uint64_t rng[4];
    size_t n, A;
    long next_id;
    cc_boundary_state boundary;
#define FIELD(type, name) type *name;
    STATE_CELL_ARRAYS(FIELD)
    CC_STATE_ADHESION_ARRAYS(FIELD)
#undef FIELD
} saved_sim;

static void get_sim(reader *r, saved_sim *v)
{
    v->step = get_i64(r);
    v->time = get_f64(r);
    get_summary(r, &v->totals);
    v->cycle_sum = get_f64(r);
    v->cycle_count = get_i64(r);
    for (int i = 0; i < 4; i++)
        v->rng[i] = get_u64(r);
    v->n = get_u64(r);
    v->A = get_u64(r);
    v->next_id = get_i64(r);
    cc_boundary_state *b = &v->boundary;
    b->wall_left = (int)get_i64(r);
    b->wall_right = (int)get_i64(r);
    b->wall_left_x = get_f64(r);
    b->wall_right_x = get_f64(r);
    b->wall_stiffness = get_f64(r);
    b->ring = (int)get_i64(r);
    b->ring_closed = (int)get_i64(r);
    b->circumference = get_f64(r);
    if (v->A == 0 || v->A > 1u << 20 || v->n > (r->n - r->at) / v->A) {
        r->bad = 1;
        return;
    }
#define GET_CELL(type, name)                                                                       \
    if (strcmp(#name, "spring") != 0) v->name = get_array(r, v->n, sizeof(type));
    STATE_CELL_ARRAYS(GET_CELL)
#undef GET_CELL
    v->spring = get_array(r, v->n, sizeof *v->spring);
#define GET_ADHESIONS(type, name) v->name = get_array(r, v->n * v->A, sizeof(type));
    CC_STATE_ADHESION_ARRAYS(GET_ADHESIONS)
#undef GET_ADHESIONS
}

static void saved_sim_free(saved_sim *v)
{
#define FREE_ARRAY(type, name) free(v->name);
    STATE_CELL_ARRAYS(FREE_ARRAY)
    CC_STATE_ADHESION_ARRAYS(FREE_ARRAY)
#undef FREE_ARRAY
}

struct cc_checkpoint {
    char *path;
    char *folder, *source, *text;
    char **sets;
    size_t n_sets;
    unsigned long long seed;
    long samples;
    int check_invariants;
    char *output_path, *summary_path, *checkpoint_path, *h5_tmp;
    long every;
    long pid;
    double wall;
    long n_done;
    cc_sample_summary *sums; /* samples entries */
    cc_sample_buffer *bufs;  /* samples entries */
    int has_current;
    long current;
    cc_sample_buffer cur;
    saved_sim sim;
};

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
    free(c->checkpoint_path);
    free(c->h5_tmp);
    if (c->bufs)
        for (long s = 0; s < c->samples; s++)
            cc_sbuf_free(&c->bufs[s]);
    free(c->bufs);
    free(c->sums);
    cc_sbuf_free(&c->cur);
    saved_sim_free(&c->sim);
    free(c);
}

static unsigned char *slurp(const char *path, size_t *n, cc_error *err)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        cc_error_set(err, "cannot open checkpoint '%s': %s", path, strerror(errno));
        return NULL;
    }
    size_t cap = 1 << 16, len = 0;
    unsigned char *buf = malloc(cap);
    while (buf) {
        if (len == cap) {
            unsigned char *q = realloc(buf, cap *= 2);
            if (!q) {
                free(buf);
                buf = NULL;
                break;
            }
            buf = q;
        }
        size_t got = fread(buf + len, 1, cap - len, f);
        len += got;
        if (got == 0) break;
    }
    int bad = ferror(f);
    fclose(f);
    if (!buf || bad) {
        free(buf);
        cc_error_set(err, "cannot read checkpoint '%s': %s", path,
                     bad ? "read error" : "out of memory");
        return NULL;
    }
    *n = len;
    return buf;
}

cc_checkpoint *cc_checkpoint_read(const char *path, cc_error *err)
{
    size_t len = 0;
    unsigned char *bytes = slurp(path, &len, err);
    if (!bytes) return NULL;
    if (len < 8 + 8 || memcmp(bytes, MAGIC, 8) != 0) {
        free(bytes);
        cc_error_set(err, "'%s' is not a cellclutch checkpoint", path);
        return NULL;
    }
    uint64_t want, hash = 0xcbf29ce484222325ULL;
    memcpy(&want, bytes + len - 8, 8);
    hash_bytes(&hash, bytes, len - 8);
    if (hash != want) {
        free(bytes);
        cc_error_set(err, "checkpoint '%s' is damaged or truncated (its checksum does not match)",
                     path);
        return NULL;
    }
    reader r = {.p = bytes, .n = len - 8, .at = 8};
    cc_checkpoint *c = calloc(1, sizeof *c);
    if (!c) {
        free(bytes);
        cc_error_set(err, "out of memory");
        return NULL;
    }
    c->path = strdup(path);
    uint64_t version = get_u64(&r);
    char *made_by = get_str(&r);
    if (version != FORMAT_VERSION || !made_by || strcmp(made_by, CELLCLUTCH_VERSION) != 0) {
        cc_error_set(err,
                     "checkpoint '%s' was written by cellclutch %s (format %llu); this is "
                     "cellclutch %s (format %d): resume it with the version that wrote it",
                     path, made_by ? made_by : "?", (unsigned long long)version, CELLCLUTCH_VERSION,
                     FORMAT_VERSION);
        free(made_by);
        free(bytes);
        cc_checkpoint_free(c);
        return NULL;
    }
    free(made_by);
    c->folder = get_str(&r);
    c->source = get_str(&r);
    c->text = get_str(&r);
    uint64_t n_sets = get_u64(&r);
    if (n_sets > r.n - r.at) r.bad = 1;
    if (!r.bad && n_sets && !(c->sets = calloc(n_sets, sizeof *c->sets))) r.bad = 1;
    for (uint64_t i = 0; !r.bad && i < n_sets; i++) {
        c->sets[i] = get_str(&r);
        c->n_sets = i + 1;
    }
    c->seed = get_u64(&r);
    c->samples = get_i64(&r);
    c->check_invariants = (int)get_i64(&r);
    c->output_path = get_str(&r);
    c->summary_path = get_str(&r);
    c->every = get_i64(&r);
    c->checkpoint_path = get_str(&r);
    c->h5_tmp = get_str(&r);
    c->pid = get_i64(&r);
    c->wall = get_f64(&r);
    c->n_done = get_i64(&r);
    if (!r.bad && (c->samples < 1 || c->samples > (long)(r.n - r.at) + 1 || c->n_done < 0 ||
                   c->n_done > c->samples || !c->folder || !c->source || !c->text ||
                   !c->checkpoint_path || c->every < 1))
        r.bad = 1;
    if (!r.bad && (!(c->sums = calloc((size_t)c->samples, sizeof *c->sums)) ||
                   !(c->bufs = calloc((size_t)c->samples, sizeof *c->bufs))))
        r.bad = 1;
    for (long s = 0; !r.bad && s < c->n_done; s++) {
        get_summary(&r, &c->sums[s]);
        get_buffer(&r, &c->bufs[s]);
    }
    c->has_current = (int)get_i64(&r);
    if (!r.bad && c->has_current) {
        c->current = get_i64(&r);
        get_buffer(&r, &c->cur);
        get_sim(&r, &c->sim);
        if (c->current != c->n_done) r.bad = 1;
    }
    if (!r.bad && r.at != r.n) r.bad = 1;
    free(bytes);
    if (r.bad) {
        cc_error_set(err, "checkpoint '%s' is damaged (its fields do not fit together)", path);
        cc_checkpoint_free(c);
        return NULL;
    }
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

/* ---- running -------------------------------------------------------------- */

/* Make sample `sample`'s sim and set its state to the saved one. */
static cc_sim *restore_sim(const run_ctx *x, long sample, const saved_sim *v, cc_error *err)
{
    cc_sim *sim = cc_sim_create(x->m, x->o.seed, sample, x->o.check_invariants, err);
    if (!sim) return NULL;
    cc_state *st = &sim->st;
    if (v->A != st->A) {
        cc_sim_free(sim);
        cc_error_set(err, "the checkpoint's cells have %zu adhesions, the model's %zu", v->A,
                     st->A);
        return NULL;
    }
    if (cc_state_reserve(st, v->n ? v->n : 1) != 0 || cc_sim_reserve(sim) != 0) {
        cc_sim_free(sim);
        cc_error_set(err, "out of memory for %zu cells", v->n);
        return NULL;
    }
    st->n = v->n;
#define COPY_CELL(type, name)                                                                      \
    if (v->n) memcpy(st->name, v->name, v->n * sizeof(type));
    STATE_CELL_ARRAYS(COPY_CELL)
#undef COPY_CELL
#define COPY_ADHESIONS(type, name)                                                                 \
    if (v->n) memcpy(st->name, v->name, v->n * v->A * sizeof(type));
    CC_STATE_ADHESION_ARRAYS(COPY_ADHESIONS)
#undef COPY_ADHESIONS
    /* The adhesion order is indexed by the hot loops: refuse one that is not
     * a permutation with the attached adhesions first. */
    for (size_t j = 0; j < st->n; j++) {
        size_t A = st->A, attached = (size_t)st->attached[j];
        for (size_t k = 0; k < A; k++) {
            unsigned i = st->order[j * A + k];
            if (attached > A || i >= A || st->att[j * A + i] != (k < attached)) {
                cc_sim_free(sim);
                cc_error_set(err, "the checkpoint's adhesion order of cell %zu is damaged", j);
                return NULL;
            }
        }
    }
    st->next_id = v->next_id;
    st->boundary = v->boundary;
    sim->step = v->step;
    sim->time = v->time;
    sim->totals = v->totals;
    sim->cycle_sum = v->cycle_sum;
    sim->cycle_count = v->cycle_count;
    cc_rng *rng = cc_rng_of(sim->rng);
    for (int i = 0; i < 4; i++)
        rng->s[i] = v->rng[i];
    return sim;
}

/* Run samples from x->n_done on (the first from `sim` and its record `cur`
 * when given), writing into h5. Returns 0, CC_RUN_INTERRUPTED or -1. */
static int run_samples(run_ctx *x, cc_h5 *h5, cc_sim *sim, cc_sample_buffer *cur, size_t *written,
                       cc_error *err)
{
    const char *h5_tmp = NULL; /* no longer recorded: resume removes no file it did not create */
    cc_sample_buffer fresh = {0};
    int recording = h5 != NULL;
    int rc = 0;
    *written = (size_t)x->n_done;
    for (long s = x->n_done; s < x->o.samples; s++) {
        if (!sim) {
            if (cc_interrupt_signal) {
                rc = write_checkpoint(x, NULL, NULL, h5_tmp, err) != 0 ? -1 : CC_RUN_INTERRUPTED;
                break;
            }
            if (!(sim = cc_sim_create(x->m, x->o.seed, s, x->o.check_invariants, err))) {
                rc = -1;
                break;
            }
            cur = &fresh;
            if ((h5 && cc_h5_begin_sample(h5, s, err) != 0) ||
                cc_run_first_frame(sim, h5, recording ? cur : NULL, err) != 0) {
                rc = -1;
                break;
            }
        } else if (h5 && (cc_h5_begin_sample(h5, s, err) != 0 || cc_sbuf_replay(cur, h5, err))) {
            rc = -1;
            break;
        }
        for (;;) {
            rc = cc_run_steps(sim, h5, recording ? cur : NULL, NULL, x->co.every, err);
            if (rc == CC_RUN_PAUSED || rc == CC_RUN_INTERRUPTED) {
                if (write_checkpoint(x, sim, cur, h5_tmp, err) != 0) rc = -1;
            }
            if (rc != CC_RUN_PAUSED) break;
        }
        if (rc < 0) break;
        cc_sample_summary summary;
        cc_sim_summary(sim, &summary);
        if (h5 && cc_h5_end_sample(h5, &summary, err) != 0) {
            rc = -1;
            break;
        }
        x->sums[s] = summary;
        *written = (size_t)s + 1;
        cc_sim_free(sim);
        sim = NULL;
        if (rc == CC_RUN_INTERRUPTED) {
            cc_sbuf_free(cur);
            break;
        }
        x->bufs[s] = *cur; /* kept for the later checkpoints */
        memset(cur, 0, sizeof *cur);
        x->n_done = s + 1;
    }
    cc_sim_free(sim);
    cc_sbuf_free(&fresh);
    return rc;
}

static char *current_folder(void)
{
    size_t n = 256;
    for (;;) {
        char *buf = malloc(n);
        if (!buf) return NULL;
        if (getcwd(buf, n)) return buf;
        free(buf);
        if (errno != ERANGE) return NULL;
        n *= 2;
    }
}

/* Finish: the outputs, the checkpoint removed when the run completed, and
 * the result. */
static int finish(run_ctx *x, cc_h5 *h5, int rc, size_t written, cc_run_result *result,
                  cc_error *err)
{
    if (rc < 0) {
        cc_run_abandon(h5, err);
        return -1;
    }
    double wall = x->wall_before + (cc_wall_seconds() - x->started);
    int sig = rc == CC_RUN_INTERRUPTED ? (int)cc_interrupt_signal : 0;
    if (cc_run_finish(x->m, &x->o, h5, x->sums, written, sig, wall, err) != 0) return -1;
    if (!sig) unlink(x->co.path);
    cc_sample_summary *copy = malloc((written ? written : 1) * sizeof *copy);
    if (!copy) return cc_error_set(err, "out of memory");
    memcpy(copy, x->sums, written * sizeof *copy);
    long steps = 0;
    for (size_t s = 0; s < written; s++)
        steps += copy[s].steps;
    *result = (cc_run_result){.samples = copy,
                              .n_samples = (long)written,
                              .wall_seconds = wall,
                              .steps_per_second = wall > 0 ? (double)steps / wall : 0,
                              .signal = sig};
    return sig ? CC_RUN_INTERRUPTED : 0;
}

static void ctx_free(run_ctx *x)
{
    if (x->bufs)
        for (long s = 0; s < x->o.samples; s++)
            cc_sbuf_free(&x->bufs[s]);
    free(x->bufs);
    free(x->sums);
    free(x->folder);
}

int cc_checkpoint_run(const cc_model *m, const cc_run_options *o, const cc_checkpoint_options *co,
                      cc_run_result *result, cc_error *err)
{
    *result = (cc_run_result){0};
    run_ctx x = {.m = m, .o = *o, .co = *co, .started = cc_wall_seconds()};
    x.folder = current_folder();
    x.sums = calloc((size_t)o->samples, sizeof *x.sums);
    x.bufs = calloc((size_t)o->samples, sizeof *x.bufs);
    if (!x.folder || !x.sums || !x.bufs) {
        ctx_free(&x);
        return cc_error_set(err, "out of memory");
    }
    cc_h5 *h5 = NULL;
    if (o->output_path && !(h5 = cc_h5_create(o->output_path, m, o->seed, err))) {
        ctx_free(&x);
        return -1;
    }
    size_t written = 0;
    cc_interrupt_install();
    int rc = run_samples(&x, h5, NULL, NULL, &written, err);
    cc_interrupt_restore();
    rc = finish(&x, h5, rc, written, result, err);
    ctx_free(&x);
    return rc;
}

int cc_checkpoint_resume(const cc_model *m, cc_checkpoint *c, int progress, cc_run_result *result,
                         cc_error *err)
{
    (void)progress;
    *result = (cc_run_result){0};
    run_ctx x = {.m = m, .started = cc_wall_seconds(), .wall_before = c->wall};
    x.o = (cc_run_options){.output_path = c->output_path,
                           .summary_path = c->summary_path,
                           .seed = c->seed,
                           .samples = c->samples,
                           .check_invariants = c->check_invariants,
                           .threads = 1};
    x.co = (cc_checkpoint_options){.every = c->every,
                                   .path = c->checkpoint_path,
                                   .sets = (const char *const *)c->sets,
                                   .n_sets = c->n_sets};
    x.folder = strdup(c->folder);
    if (!x.folder) return cc_error_set(err, "out of memory");
    /* the finished samples move into the run */
    x.sums = c->sums;
    x.bufs = c->bufs;
    c->sums = NULL;
    c->bufs = NULL;
    x.n_done = c->n_done;
    cc_h5 *h5 = NULL;
    int rc = 0;
    if (x.o.output_path && !(h5 = cc_h5_create(x.o.output_path, m, x.o.seed, err))) rc = -1;
    for (long s = 0; rc == 0 && h5 && s < x.n_done; s++) {
        if (cc_h5_begin_sample(h5, s, err) != 0 || cc_sbuf_replay(&x.bufs[s], h5, err) != 0 ||
            cc_h5_end_sample(h5, &x.sums[s], err) != 0)
            rc = -1;
    }
    cc_sim *sim = NULL;
    if (rc == 0 && c->has_current && !(sim = restore_sim(&x, c->current, &c->sim, err))) rc = -1;
    size_t written = (size_t)x.n_done;
    if (rc == 0) {
        cc_interrupt_install();
        rc = run_samples(&x, h5, sim, c->has_current ? &c->cur : NULL, &written, err);
        cc_interrupt_restore();
    } else {
        cc_sim_free(sim);
    }
    if (rc < 0 && !h5) {
        ctx_free(&x);
        return -1;
    }
    rc = finish(&x, h5, rc, written, result, err);
    ctx_free(&x);
    return rc;
}
