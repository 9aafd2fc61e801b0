/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Hostile checkpoints (core/run/checkpoint.h, core/cli/cli_resume.c): a real
 * checkpoint is altered field by field and sealed again with the right
 * SHA-256 (which anyone can compute), and `cellclutch resume` must refuse
 * it with exit 2 and a message naming the checkpoint and the field, or,
 * where a stored path was altered, must neither write, remove nor enter
 * the path stored. Also: a plugin file changed since the checkpoint, and
 * resume's own outputs colliding with the checkpoint or being a device. */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "checkpoint.h"
#include "checkpoint_file.h"
#include "provenance.h"
#include "scratch_folder.h"
#include "test_util.h"

/* Run a shell command in dir, its output into dir/log (replaced); its exit status. */
static int sh(const char *cmd)
{
    char full[4096];
    snprintf(full, sizeof full, "cd %s && { %s ; } >log 2>&1", dir, cmd);
    int rc = system(full);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128 + WTERMSIG(rc);
}

/* Whether dir/log holds `text`. */
static int logged(const char *text)
{
    char path[512];
    snprintf(path, sizeof path, "%s/log", dir);
    FILE *f = fopen(path, "rb");
    if (!f) return 0;
    static char buf[1 << 16];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    return strstr(buf, text) != NULL;
}

#define ASSERT_LOGGED(text) ck_assert_msg(logged(text), "expected in the log: %s", text)

/* ---- a real checkpoint ------------------------------------------------------- */

/* `cellclutch run` of two cells in dir with these extra arguments, stopped
 * by SIGINT once its first checkpoint `ckpt` exists. */
static void interrupted_run(const char *ckpt, const char *const *extra)
{
    const char *argv[32] = {CC_EXE,
                            "run",
                            CC_SOURCE_DIR "/models/two_cells_head_on.yaml",
                            "--set",
                            "run.steps=50000",
                            "--set",
                            "output.every=1000",
                            "--checkpoint-every",
                            "1000",
                            "-q"};
    int n = 10;
    for (; *extra && n < 31; extra++)
        argv[n++] = *extra;
    argv[n] = NULL;
    pid_t pid = fork();
    ck_assert(pid >= 0);
    if (pid == 0) {
        if (chdir(dir) != 0) _exit(99);
        int fd = open("run.log", O_WRONLY | O_CREAT | O_APPEND, 0644);
        if (fd >= 0) {
            dup2(fd, 1);
            dup2(fd, 2);
        }
        execv(CC_EXE, (char *const *)argv);
        _exit(98);
    }
    for (int i = 0; i < 6000 && !exists(at(ckpt)); i++)
        sleep_ms(10);
    ck_assert_msg(exists(at(ckpt)), "no checkpoint %s", ckpt);
    kill(pid, SIGINT);
    int status;
    ck_assert(waitpid(pid, &status, 0) == pid);
    ck_assert_msg(WIFEXITED(status) && WEXITSTATUS(status) == 130,
                  "the run was not stopped by SIGINT (make it longer)");
}

typedef struct bytes {
    unsigned char *p;
    size_t n;
} bytes;

static bytes load(const char *name)
{
    FILE *f = fopen(at(name), "rb");
    ck_assert_ptr_nonnull(f);
    fseek(f, 0, SEEK_END);
    bytes b = {.n = (size_t)ftell(f)};
    fseek(f, 0, SEEK_SET);
    b.p = malloc(b.n);
    ck_assert_int_eq(fread(b.p, 1, b.n, f), b.n);
    fclose(f);
    return b;
}

static void save(const char *name, const bytes *b, int seal)
{
    if (seal) cc_checkpoint_seal(b->p, b->n);
    FILE *f = fopen(at(name), "wb");
    ck_assert_ptr_nonnull(f);
    ck_assert_int_eq(fwrite(b->p, 1, b->n, f), b->n);
    fclose(f);
}

/* Where the fields are (format 8, io/checkpoint_file.c). */
typedef struct layout {
    size_t version, made_by, provenance, folder, samples, output, summary, plugin_sha, n_done;
    size_t cur_frames, cur_n_cells, step, rng, n, A, boundary, x, L, p, sum_r;
    uint64_t cells, adhesions;
} layout;

static uint64_t u64_at(const bytes *b, size_t o)
{
    uint64_t v;
    memcpy(&v, b->p + o, 8);
    return v;
}

static size_t skip_str(const bytes *b, size_t o)
{
    uint64_t n = u64_at(b, o);
    return o + 8 + (n == UINT64_MAX ? 0 : n);
}

static size_t skip_buffer(const bytes *b, size_t o)
{
    /* frames, the rows of cells, springs, anchors and grid, events; per
     * frame step, time, events before and the four groups' rows */
    uint64_t f = u64_at(b, o), r = u64_at(b, o + 8), sr = u64_at(b, o + 16);
    uint64_t ar = u64_at(b, o + 24), gr = u64_at(b, o + 32), e = u64_at(b, o + 40);
    /* a row of each group: record.h's columns */
    return o + 48 + f * 56 + r * 80 + sr * 8 + ar * 32 + gr * 16 + e * 40;
}

static layout find_fields(const bytes *b)
{
    layout l = {.version = 8, .made_by = 16};
    size_t o = skip_str(b, l.made_by);
    l.provenance = o; /* a count, then that many key and value strings */
    uint64_t fields = u64_at(b, o);
    o += 8;
    for (uint64_t i = 0; i < 2 * fields; i++)
        o = skip_str(b, o);
    l.folder = o;
    o = skip_str(b, skip_str(b, skip_str(b, o))); /* folder, source, text */
    uint64_t sets = u64_at(b, o);
    o += 8;
    for (uint64_t i = 0; i < sets; i++)
        o = skip_str(b, o);
    l.samples = o + 8;
    l.output = o + 24;
    l.summary = skip_str(b, l.output);
    o = skip_str(b, l.summary) + 16 + 8; /* every, wall, plugin count */
    for (int k = 0; k < 5; k++) {
        o = skip_str(b, skip_str(b, o));
        if (k == 2) l.plugin_sha = o; /* the division plugin */
        o += 32;
    }
    l.n_done = o;
    ck_assert_msg(u64_at(b, o) == 0 && u64_at(b, o + 8) == 1,
                  "the fixture should stop inside its first sample");
    l.cur_frames = o + 24;
    l.cur_n_cells = l.cur_frames + 48 + u64_at(b, l.cur_frames) * 24;
    l.step = skip_buffer(b, l.cur_frames);
    l.rng = l.step + 16 + 96 + 16;
    l.n = l.rng + 32;
    l.A = l.n + 8;
    l.cells = u64_at(b, l.n);
    l.adhesions = u64_at(b, l.A);
    l.boundary = l.A + 16; /* after next_id: the boundary's state size, then its bytes */
    l.x = l.boundary + 8 + u64_at(b, l.boundary);
    l.L = l.x + l.cells * 8;
    l.p = l.L + l.cells * 8;
    /* then id, parent, k, F_d, tension, head_force, traction, attached,
     * last_protrusion, sum_ref, sum_s, sum_r (the spring comes last) */
    l.sum_r = l.p + l.cells * (4 + 8 + 8 + 8 + 8 + 8 + 8 + 8 + 4 + 8 + 8 + 8);
    return l;
}

static void put_u64(bytes *b, size_t o, uint64_t v)
{
    memcpy(b->p + o, &v, 8);
}

static void put_f64(bytes *b, size_t o, double v)
{
    memcpy(b->p + o, &v, 8);
}

static void put_i32(bytes *b, size_t o, int v)
{
    memcpy(b->p + o, &v, 4);
}

/* Replace the string at o by s (NULL: none). */
static void put_str(bytes *b, size_t o, const char *s)
{
    size_t end = skip_str(b, o), len = s ? strlen(s) : 0;
    size_t n = o + 8 + len + (b->n - end);
    unsigned char *q = malloc(n);
    memcpy(q, b->p, o);
    uint64_t field = s ? len : UINT64_MAX;
    memcpy(q + o, &field, 8);
    if (len) memcpy(q + o + 8, s, len);
    memcpy(q + o + 8 + len, b->p + end, b->n - end);
    free(b->p);
    b->p = q;
    b->n = n;
}

static const char *const base_args[] = {"-o", "base.h5", "--summary", "base.json", NULL};

/* ---- altered values ---------------------------------------------------------- */

typedef void (*alter_fn)(bytes *b, const layout *l);

static void zero_cells(bytes *b, const layout *l)
{
    put_u64(b, l->n, 0);
}
static void huge_place(bytes *b, const layout *l)
{
    put_f64(b, l->x, 1e300);
}
static void boundary_size(bytes *b, const layout *l)
{
    put_u64(b, l->boundary, 1000); /* more than CC_BOUNDARY_STATE_MAX */
}
static void nan_length(bytes *b, const layout *l)
{
    put_f64(b, l->L, NAN);
}
static void unordered(bytes *b, const layout *l)
{
    double x0, x1;
    memcpy(&x0, b->p + l->x, 8);
    memcpy(&x1, b->p + l->x + 8, 8);
    put_f64(b, l->x, x1);
    put_f64(b, l->x + 8, x0);
}
static void bad_polarity(bytes *b, const layout *l)
{
    put_i32(b, l->p, 0);
}
static void bad_sum(bytes *b, const layout *l)
{
    double v;
    memcpy(&v, b->p + l->sum_r, 8);
    put_f64(b, l->sum_r, v + 0.5);
}
static void zero_rng(bytes *b, const layout *l)
{
    memset(b->p + l->rng, 0, 32);
}
static void step_beyond(bytes *b, const layout *l)
{
    put_u64(b, l->step, 50001);
}
static void huge_string(bytes *b, const layout *l)
{
    put_u64(b, l->output, (uint64_t)1 << 63);
}
static void huge_frames(bytes *b, const layout *l)
{
    put_u64(b, l->cur_frames, (uint64_t)1 << 63);
}
static void more_cells_in_frame(bytes *b, const layout *l)
{
    put_u64(b, l->cur_n_cells, 5);
}
static void zero_samples(bytes *b, const layout *l)
{
    put_u64(b, l->samples, 0);
}
static void old_version(bytes *b, const layout *l)
{
    put_u64(b, l->version, 2);
}
static void other_build(bytes *b, const layout *l)
{
    put_str(b, l->made_by, "9.9.9");
}
static void provenance_count(bytes *b, const layout *l)
{
    put_u64(b, l->provenance, 8);
}
static void escape_in_name(bytes *b, const layout *l)
{
    put_str(b, l->summary, "x\033]0;owned\007.json");
}
static void cut_body(bytes *b, const layout *l)
{
    b->n = l->x + 40 + 32; /* sealed again after the cut */
}
static void extra_bytes(bytes *b, const layout *l)
{
    (void)l;
    b->p = realloc(b->p, b->n + 8);
    memset(b->p + b->n - 32, 0, 8);
    b->n += 8;
}

typedef struct hostile {
    const char *name;
    alter_fn alter;
    const char *message; /* after "checkpoint 'NAME.h5.ckpt' " */
} hostile;

static const hostile cases[] = {
    {"zero_cells", zero_cells, "is refused: sample 0, field 'cells': 0, expected 1 to 10000000"},
    {"huge_place", huge_place, "is refused: sample 0, cell 0, field 'x': 1e+300"},
    {"boundary_size", boundary_size,
     "is refused: sample 0, field 'boundary state size': 1000, expected 0 to 256"},
    {"nan_length", nan_length, "is refused: sample 0, cell 0, field 'half-length': nan"},
    {"unordered", unordered, "is refused: sample 0, cell 1, field 'x'"},
    {"bad_polarity", bad_polarity, "is refused: sample 0, cell 0, field 'polarity': 0"},
    {"bad_sum", bad_sum, "is refused: sample 0, cell 0, field 'adhesion sums'"},
    {"zero_rng", zero_rng, "is refused: sample 0, field 'random stream': all zero"},
    {"step_beyond", step_beyond, "is refused: sample 0, field 'step': 50001, the model has 50000"},
    {"huge_string", huge_string,
     "is refused: field 'output': a length of 9223372036854775808 bytes"},
    {"huge_frames", huge_frames,
     "is refused: sample 0, field 'frame step': 9223372036854775808 entries of 8 bytes"},
    {"more_cells_in_frame", more_cells_in_frame,
     "is refused: sample 0, recorded frame 0: 'springs' is 1 for 5 cells"},
    {"zero_samples", zero_samples, "is refused: field 'samples': 0, expected 1 to 1000000000"},
    {"old_version", old_version, "is of format 2; this is cellclutch"},
    {"other_build", other_build, "was written by cellclutch 9.9.9"},
    {"provenance_count", provenance_count,
     "is refused: field 'provenance': 8 provenance fields where 9"},
    {"escape_in_name", escape_in_name,
     "is refused: field 'summary': byte 1 is a control character"},
    {"cut_body", cut_body,
     "is refused: sample 0, field 'cell id': 2 entries of 8 bytes, 0 bytes left in the file"},
    {"extra_bytes", extra_bytes, "is refused: field 'end': 8 bytes after the last field"},
};

START_TEST(test_altered_values)
{
    make_dir("cc_hostile");
    interrupted_run("base.h5.ckpt", base_args);
    bytes whole = load("base.h5.ckpt");
    layout l = find_fields(&whole);
    ck_assert_uint_eq(l.cells, 2);
    /* it records the provenance of the program that wrote it */
    cc_error err = {{0}};
    cc_checkpoint *c = cc_checkpoint_read(at("base.h5.ckpt"), &err);
    ck_assert_msg(c != NULL, "%s", err.message);
    cc_provenance prov;
    cc_provenance_get(&prov);
    for (int i = 0; i < CC_PROVENANCE_FIELDS; i++) {
        const char *got = cc_checkpoint_provenance(c, prov.key[i]);
        ck_assert_msg(got && !strcmp(got, prov.value[i]), "%s: '%s' where '%s'", prov.key[i],
                      got ? got : "(none)", prov.value[i]);
    }
    ck_assert_ptr_null(cc_checkpoint_provenance(c, "no_such_field"));
    cc_checkpoint_free(c);
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
        const hostile *h = &cases[i];
        bytes b = {malloc(whole.n), whole.n};
        memcpy(b.p, whole.p, whole.n);
        h->alter(&b, &l);
        char name[128], cmd[512], message[512];
        snprintf(name, sizeof name, "%s.h5.ckpt", h->name);
        save(name, &b, 1);
        free(b.p);
        snprintf(cmd, sizeof cmd, CC_EXE " resume %s -o %s.h5 --no-summary -q", name, h->name);
        ck_assert_msg(sh(cmd) == 2, "%s: not refused with exit 2", h->name);
        snprintf(message, sizeof message, "checkpoint '%s' %s", name, h->message);
        ck_assert_msg(logged(message), "%s: expected the message: %s", h->name, message);
        snprintf(name, sizeof name, "%s.h5", h->name);
        ck_assert_msg(!exists(at(name)), "%s: refused, but an output was written", h->name);
    }
    /* truncated without sealing again */
    bytes b = {malloc(whole.n), whole.n - 100};
    memcpy(b.p, whole.p, whole.n);
    save("short.h5.ckpt", &b, 0);
    free(b.p);
    ck_assert_int_eq(sh(CC_EXE " resume short.h5.ckpt --no-summary"), 2);
    ASSERT_LOGGED(
        "checkpoint 'short.h5.ckpt' is damaged or truncated (its SHA-256 does not match)");
    /* the untouched one still resumes */
    ck_assert_int_eq(sh(CC_EXE " resume base.h5.ckpt --summary base.json -q"), 0);
    ck_assert(exists(at("base.h5")) && !exists(at("base.h5.ckpt")));
    free(whole.p);
    remove_dir();
}
END_TEST

/* ---- altered paths ----------------------------------------------------------- */

static void write_file(const char *name, const char *text)
{
    FILE *f = fopen(at(name), "w");
    ck_assert_ptr_nonnull(f);
    fputs(text, f);
    fclose(f);
}

static int holds(const char *name, const char *text)
{
    char buf[256] = {0};
    FILE *f = fopen(at(name), "r");
    if (!f) return 0;
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    return strcmp(buf, text) == 0;
}

START_TEST(test_altered_paths)
{
    make_dir("cc_hostile");
    interrupted_run("base.h5.ckpt", base_args);
    ck_assert_int_eq(mkdir(at("elsewhere"), 0755), 0);
    write_file("victim.txt", "precious");
    write_file("victim.json", "precious");
    bytes whole = load("base.h5.ckpt");
    layout l = find_fields(&whole);

    /* output and summary pointing at files that must not be touched */
    bytes b = {malloc(whole.n), whole.n};
    memcpy(b.p, whole.p, whole.n);
    put_str(&b, find_fields(&b).summary, at("victim.json"));
    put_str(&b, find_fields(&b).output, at("victim.txt"));
    put_str(&b, find_fields(&b).folder, at("elsewhere"));
    save("evil.h5.ckpt", &b, 1);
    free(b.p);
    ck_assert_int_eq(sh(CC_EXE " resume evil.h5.ckpt"), 2);
    ASSERT_LOGGED("name the output of 'evil.h5.ckpt' with -o OUT.h5");
    ck_assert_int_eq(sh(CC_EXE " resume evil.h5.ckpt -o out.h5"), 2);
    ASSERT_LOGGED("pass --summary PATH to write it");
    ck_assert_int_eq(sh(CC_EXE " resume evil.h5.ckpt -o out.h5 --no-summary -q"), 0);
    ck_assert_msg(holds("victim.txt", "precious") && holds("victim.json", "precious"),
                  "a path stored in the checkpoint was written");
    ck_assert(exists(at("out.h5")) && !exists(at("evil.h5.ckpt")));
    ck_assert_int_eq(sh("test -z \"$(ls -A elsewhere)\""), 0); /* not entered */

    /* a folder stored in it is not entered: the output lands beside the checkpoint */
    b = (bytes){malloc(whole.n), whole.n};
    memcpy(b.p, whole.p, whole.n);
    put_str(&b, l.folder, "/nonexistent/folder");
    save("moved.h5.ckpt", &b, 1);
    free(b.p);
    ck_assert_int_eq(sh(CC_EXE " resume moved.h5.ckpt -o moved.h5 --summary moved.json -q"), 0);
    ck_assert(exists(at("moved.h5")) && exists(at("moved.json")));

    /* a run without output: -o is refused, --no-output accepted */
    b = (bytes){malloc(whole.n), whole.n};
    memcpy(b.p, whole.p, whole.n);
    put_str(&b, l.output, NULL);
    save("none.h5.ckpt", &b, 1);
    free(b.p);
    ck_assert_int_eq(sh(CC_EXE " resume none.h5.ckpt -o x.h5 --no-summary"), 2);
    ASSERT_LOGGED("the run of 'none.h5.ckpt' wrote no output");
    ck_assert_int_eq(sh(CC_EXE " resume none.h5.ckpt -o none.h5 --no-summary"), 2);
    ck_assert(!exists(at("none.h5")));
    ck_assert_int_eq(sh(CC_EXE " resume none.h5.ckpt --no-output --no-summary -q"), 0);
    ck_assert(!exists(at("none.h5")) && !exists(at("none.h5.ckpt")));
    free(whole.p);
    remove_dir();
}
END_TEST

/* ---- resume's own outputs ------------------------------------------------------ */

START_TEST(test_resume_targets)
{
    make_dir("cc_hostile");
    interrupted_run("base.h5.ckpt", base_args);
    /* the run's incomplete output and its checkpoint, to see they are left alone */
    ck_assert_int_eq(sh("cp base.h5.ckpt keep.ckpt && cp base.h5 keep.h5"), 0);
    ck_assert_int_eq(sh(CC_EXE " resume base.h5.ckpt -o base.h5.ckpt --no-summary"), 2);
    ASSERT_LOGGED("base.h5.ckpt");
    ck_assert_int_eq(sh("cmp base.h5.ckpt keep.ckpt"), 0);
    ck_assert_int_eq(
        sh("ln -s base.h5.ckpt link.h5 && " CC_EXE " resume base.h5.ckpt -o link.h5 --no-summary"),
        2);
    ck_assert_int_eq(sh(CC_EXE " resume base.h5.ckpt --summary base.h5 -q"), 2);
    ck_assert_int_eq(sh(CC_EXE " resume base.h5.ckpt -o /dev/null --no-summary"), 2);
    ASSERT_LOGGED("/dev/null");
    ck_assert_int_eq(sh(CC_EXE " resume base.h5.ckpt --summary /dev/null"), 2);
    ck_assert_int_eq(sh("cmp base.h5.ckpt keep.ckpt && cmp base.h5 keep.h5"), 0);
    /* a name without .ckpt needs -o */
    ck_assert_int_eq(sh("cp keep.ckpt plain && " CC_EXE " resume plain --no-summary"), 2);
    ASSERT_LOGGED("name the output of 'plain' with -o OUT.h5");
    /* not a regular file */
    ck_assert_int_eq(sh(CC_EXE " resume /dev/zero"), 2);
    ASSERT_LOGGED("checkpoint '/dev/zero' is not a regular file");
    /* options that do not go together or lack their value */
    ck_assert_int_eq(sh(CC_EXE " resume keep.ckpt --no-output --no-summary --summary x.json"), 2);
    ASSERT_LOGGED("give a path or --no-output/--no-summary, not both");
    ck_assert_int_eq(sh(CC_EXE " resume keep.ckpt -o"), 2);
    ASSERT_LOGGED("-o needs a value (OUT.h5)");
    ck_assert_int_eq(sh(CC_EXE " resume"), 2);
    ASSERT_LOGGED("cellclutch resume: no checkpoint given (see cellclutch resume --help)");
    ck_assert_int_eq(sh(CC_EXE " resume keep.ckpt --output-folder x"), 2);
    ASSERT_LOGGED("unknown option '--output-folder'");
    remove_dir();
}
END_TEST

/* ---- a plugin file that changed ------------------------------------------------ */

START_TEST(test_changed_plugin)
{
    make_dir("cc_hostile");
    ck_assert_int_eq(sh("cp " CC_BUILD_PLUGIN_DIR "/division/none.so mine.so"), 0);
    const char *const args[] = {"--set", "mechanisms.division.plugin=./mine.so", "-o", "p.h5",
                                NULL};
    interrupted_run("p.h5.ckpt", args);
    ck_assert_int_eq(sh("cp p.h5.ckpt keep.ckpt"), 0);
    /* another file in its place: the same code plus a byte */
    ck_assert_int_eq(sh("cp " CC_BUILD_PLUGIN_DIR "/division/none.so new.so && printf X >>new.so "
                        "&& mv new.so mine.so"),
                     0);
    ck_assert_int_eq(sh(CC_EXE " resume p.h5.ckpt"), 2);
    ASSERT_LOGGED(
        "checkpoint 'p.h5.ckpt': the division plugin 'none' (./mine.so) has changed since "
        "the checkpoint was written: its SHA-256 differs");
    ck_assert_int_eq(sh("cmp p.h5.ckpt keep.ckpt"), 0);
    /* the file the run used: it resumes */
    ck_assert_int_eq(
        sh("cp " CC_BUILD_PLUGIN_DIR "/division/none.so mine.so && " CC_EXE " resume p.h5.ckpt -q"),
        0);
    ck_assert(!exists(at("p.h5.ckpt")));
    remove_dir();
}
END_TEST

static Suite *hostile_suite(void)
{
    Suite *s = suite_create("hostile checkpoints");
    TCase *tc = tcase_create("resume");
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, test_altered_values);
    tcase_add_test(tc, test_altered_paths);
    tcase_add_test(tc, test_resume_targets);
    tcase_add_test(tc, test_changed_plugin);
    suite_add_tcase(s, tc);
    return s;
}

CC_TEST_MAIN(hostile_suite)
