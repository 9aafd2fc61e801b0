/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Whole files for `analyze`: runs, sweep points, comparisons
 * (analyze_files.h). */
#include "analyze_files.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "diag.h"
#include "h5_read.h"
#include "json_writer.h"
#include "recorded_warnings.h"

static cc_h5r *open_run(const char *path, long point, const cc_analyze_options *o, cc_error *err)
{
    return point < 0 ? cc_h5r_open_ex(path, o->incomplete, err)
                     : cc_h5r_open_point(path, point, o->incomplete, err);
}

/* The warnings of r's run into d, placed at the file (and point). */
static void run_warnings(const cc_h5r *r, const char *path, cc_diag *d)
{
    char source[1200];
    long point = cc_h5r_get_info(r)->point;
    if (point >= 0)
        snprintf(source, sizeof source, "%s:/points/%06ld", path, point);
    else
        snprintf(source, sizeof source, "%s", path);
    cc_recorded_warnings(r, source, d);
}

/* The lines of d as a JSON array under key. */
static void json_lines(cc_json *j, const char *key, const cc_diag *d)
{
    cc_json_key(j, key);
    cc_json_begin_array(j);
    const char *t = cc_diag_text(d);
    while (*t) {
        const char *nl = strchr(t, '\n');
        size_t n = nl ? (size_t)(nl - t) : strlen(t);
        char *line = strndup(t, n);
        cc_json_string(j, line ? line : "");
        free(line);
        t += n + (nl != NULL);
    }
    cc_json_end_array(j);
}

/* The lines of d on warn, each after "cellclutch analyze: ". */
static void print_lines(FILE *warn, const char *indent, const cc_diag *d)
{
    const char *t = cc_diag_text(d);
    while (warn && *t) {
        const char *nl = strchr(t, '\n');
        size_t n = nl ? (size_t)(nl - t) : strlen(t);
        fprintf(warn, "%s%.*s\n", indent, (int)n, t);
        t += n + (nl != NULL);
    }
}

static int output_failed(const cc_json *j, FILE *out)
{
    return (j && cc_json_failed(j)) || ferror(out) ? CC_ANALYZE_OUTPUT_FAILED : 0;
}

/* "1.234 ± 0.056" (or "1.234", "-") into buf. */
static const char *pm(char *buf, size_t size, cc_stat s)
{
    if (!isfinite(s.mean))
        snprintf(buf, size, "-");
    else if (!isfinite(s.se))
        snprintf(buf, size, "%.4g", s.mean);
    else
        snprintf(buf, size, "%.4g ± %.2g", s.mean, s.se);
    return buf;
}

/* Columns of "± " take one byte more than they show. */
#define PM_WIDTH 22

static void print_pm_cell(FILE *out, cc_stat s)
{
    char buf[64];
    pm(buf, sizeof buf, s);
    int extra = strstr(buf, "±") ? 1 : 0;
    fprintf(out, "  %-*s", PM_WIDTH + extra, buf);
}

static const char *with_unit(char *buf, size_t size, const cc_headline *h)
{
    snprintf(buf, size, "%s%s%s%s", h->name, h->unit[0] ? " (" : "", h->unit,
             h->unit[0] ? ")" : "");
    return buf;
}

/* err's message placed at point p of path ("FILE:/points/NNNNNN: ..."),
 * unless it starts there already. */
static void at_point(cc_error *err, const char *path, long p)
{
    char where[1200], why[sizeof err->message];
    snprintf(where, sizeof where, "%s:/points/%06ld", path, p);
    if (!strncmp(err->message, where, strlen(where))) return;
    snprintf(why, sizeof why, "%s", err->message);
    cc_error_set(err, "%s: %s", where, why);
}

/* ---- one run -------------------------------------------------------------------- */

static int one_run(const char *path, long point, const cc_observable *ob,
                   const cc_analyze_options *o, int json, FILE *out, FILE *warn, cc_error *err)
{
    cc_h5r *r = open_run(path, point, o, err);
    if (!r) return CC_ANALYZE_BAD_INPUT;
    cc_diag d = {0};
    run_warnings(r, path, &d);
    print_lines(warn, "cellclutch analyze: ", &d);
    cc_diag_free(&d);
    int rc = cc_analyze_write(r, path, ob, o, json, out, err);
    cc_h5r_close(r);
    return rc;
}

/* ---- every point of a sweep --------------------------------------------------- */

typedef struct point_row {
    char label[512];
    long n_samples;
    int n;
    cc_headline h[CC_MAX_HEADLINES];
    cc_diag warnings;
} point_row;

static int point_rows(const char *path, long points, const cc_observable *ob,
                      const cc_analyze_options *o, point_row *rows, int *interrupted, cc_error *err)
{
    for (long p = 0; p < points; p++) {
        cc_h5r *r = cc_h5r_open_point(path, p, o->incomplete, err);
        if (!r) return CC_ANALYZE_BAD_INPUT;
        const cc_h5r_info *in = cc_h5r_get_info(r);
        snprintf(rows[p].label, sizeof rows[p].label, "%s", in->sweep);
        rows[p].n_samples = in->samples;
        *interrupted = in->interrupted;
        run_warnings(r, path, &rows[p].warnings);
        /* a point a stopped sweep did not reach has no numbers */
        rows[p].n = in->samples > 0 ? ob->headline(r, o, rows[p].h, err) : 0;
        cc_h5r_close(r);
        if (rows[p].n < 0) {
            at_point(err, path, p);
            return -1;
        }
    }
    return 0;
}

static void print_table(const char *path, const char *model, long points, const cc_observable *ob,
                        const point_row *rows, FILE *out)
{
    int width = 12;
    for (long p = 0; p < points; p++) {
        int n = (int)strlen(rows[p].label);
        if (n > width) width = n < 72 ? n : 72;
    }
    fprintf(out, "%s: %s, %ld point(s) of %s; mean ± SE over the samples\n", model, ob->name,
            points, path);
    fprintf(out, "  %5s  %-*s %4s", "point", width, "swept values", "n");
    long first = 0;
    while (first + 1 < points && rows[first].n == 0)
        first++;
    for (int q = 0; q < rows[first].n; q++) {
        char head[96];
        fprintf(out, "  %-*s", PM_WIDTH, with_unit(head, sizeof head, &rows[first].h[q]));
    }
    fprintf(out, "\n");
    long flagged = 0;
    for (long p = 0; p < points; p++) {
        int warned = rows[p].warnings.warnings > 0;
        flagged += warned;
        fprintf(out, "  %5ld  %-*.*s %4ld", p, width, width, rows[p].label, rows[p].n_samples);
        if (rows[p].n_samples == 0) fprintf(out, "  (not reached before the sweep was stopped)");
        for (int q = 0; q < rows[p].n; q++)
            print_pm_cell(out, rows[p].h[q].stat);
        if (rows[p].n > 0 && rows[p].h[0].note) fprintf(out, "  (%s)", rows[p].h[0].note);
        fprintf(out, "%s\n", warned ? "  (!)" : "");
    }
    if (!flagged) return;
    fprintf(out,
            "  (!) %ld of %ld point(s) have settings that are valid but numerically unsound, "
            "so their numbers may not be the model's:\n",
            flagged, points);
    for (long p = 0; p < points; p++)
        if (rows[p].warnings.warnings > 0) {
            fprintf(out, "  point %ld (%s):\n", p, rows[p].label);
            print_lines(out, "    ", &rows[p].warnings);
        }
}

/* The JSON of every point: each point's document's members. */
static int points_json(const char *path, const char *model, long points, const cc_observable *ob,
                       const cc_analyze_options *o, FILE *out, cc_error *err)
{
    cc_json j;
    cc_json_init(&j, out);
    cc_json_begin_object(&j);
    cc_json_key(&j, "file");
    cc_json_string(&j, path);
    cc_json_key(&j, "model");
    cc_json_string(&j, model);
    cc_json_key(&j, "what");
    cc_json_string(&j, ob->name);
    cc_json_key(&j, "n_points");
    cc_json_long(&j, points);
    int interrupted = 0;
    cc_json_key(&j, "points");
    cc_json_begin_array(&j);
    for (long p = 0; p < points; p++) {
        cc_h5r *r = cc_h5r_open_point(path, p, o->incomplete, err);
        if (!r) return CC_ANALYZE_BAD_INPUT;
        const cc_h5r_info *in = cc_h5r_get_info(r);
        interrupted = in->interrupted;
        cc_json_begin_object(&j);
        cc_json_key(&j, "point");
        cc_json_long(&j, p);
        cc_json_key(&j, "sweep");
        cc_json_string(&j, in->sweep);
        cc_json_key(&j, "n_samples");
        cc_json_long(&j, in->samples);
        cc_diag d = {0};
        run_warnings(r, path, &d);
        json_lines(&j, "warnings", &d);
        cc_diag_free(&d);
        int rc = in->samples > 0 ? ob->write(r, o, &j, out, err) : 0;
        cc_h5r_close(r);
        if (rc != 0) {
            if (rc == CC_ANALYZE_BAD_INPUT) at_point(err, path, p);
            return rc;
        }
        cc_json_end_object(&j);
    }
    cc_json_end_array(&j);
    cc_json_key(&j, "interrupted");
    cc_json_bool(&j, interrupted);
    cc_json_end_object(&j);
    fputc('\n', out);
    return output_failed(&j, out);
}

static int analyze_path(const char *path, long point, const cc_observable *ob,
                        const cc_analyze_options *o, int json, FILE *out, FILE *warn,
                        cc_error *err);

/* The document rendered in memory, then written whole: a refusal half-way
 * leaves nothing on out. */
typedef struct rendered {
    char *text;
    size_t size;
    FILE *mem;
} rendered;

static FILE *render_begin(rendered *m, cc_error *err)
{
    *m = (rendered){0};
    m->mem = open_memstream(&m->text, &m->size);
    if (!m->mem) cc_error_set(err, "out of memory for the analysis");
    return m->mem;
}

static int render_end(rendered *m, int rc, FILE *out)
{
    if (fclose(m->mem) != 0 && rc == 0) rc = CC_ANALYZE_OUTPUT_FAILED;
    if (rc == 0 && m->size && fwrite(m->text, 1, m->size, out) != m->size)
        rc = CC_ANALYZE_OUTPUT_FAILED;
    if (rc == 0 && ferror(out)) rc = CC_ANALYZE_OUTPUT_FAILED;
    free(m->text);
    return rc;
}

int cc_analyze_path(const char *path, long point, const cc_observable *ob,
                    const cc_analyze_options *o, int json, FILE *out, FILE *warn, cc_error *err)
{
    rendered m;
    if (!render_begin(&m, err)) return CC_ANALYZE_BAD_INPUT;
    return render_end(&m, analyze_path(path, point, ob, o, json, m.mem, warn, err), out);
}

static int analyze_path(const char *path, long point, const cc_observable *ob,
                        const cc_analyze_options *o, int json, FILE *out, FILE *warn, cc_error *err)
{
    if (point >= 0) return one_run(path, point, ob, o, json, out, warn, err);
    long points = cc_h5r_points(path, err);
    if (points < 0) return CC_ANALYZE_BAD_INPUT;
    if (points == 0) return one_run(path, -1, ob, o, json, out, warn, err);
    /* the model's name and the file's checks, from point 0 */
    cc_h5r *r = cc_h5r_open_point(path, 0, o->incomplete, err);
    if (!r) return CC_ANALYZE_BAD_INPUT;
    char model[sizeof cc_h5r_get_info(r)->model_name];
    snprintf(model, sizeof model, "%s", cc_h5r_get_info(r)->model_name);
    cc_h5r_close(r);
    if (json) return points_json(path, model, points, ob, o, out, err);
    point_row *rows = calloc((size_t)points, sizeof *rows);
    if (!rows) {
        cc_error_set(err, "%s: out of memory for %ld points", path, points);
        return CC_ANALYZE_BAD_INPUT;
    }
    int interrupted = 0;
    int rc = point_rows(path, points, ob, o, rows, &interrupted, err);
    if (rc == 0) {
        for (size_t i = 0; model[i]; i++) /* a control character could drive the terminal */
            if ((unsigned char)model[i] < 0x20 || model[i] == 0x7f) model[i] = '?';
        print_table(path, model, points, ob, rows, out);
        if (interrupted) fprintf(out, "  (the incomplete output of a sweep stopped by a signal)\n");
        rc = output_failed(NULL, out);
    }
    for (long p = 0; p < points; p++)
        cc_diag_free(&rows[p].warnings);
    free(rows);
    return rc;
}

/* ---- two runs side by side ----------------------------------------------------- */

typedef struct side {
    const char *path;
    long point;
    char label[512], model[128];
    long n_samples;
    int n;
    cc_headline h[CC_MAX_HEADLINES];
    cc_diag warnings;
} side;

static int side_read(side *s, const cc_observable *ob, const cc_analyze_options *o, cc_error *err)
{
    cc_h5r *r = open_run(s->path, s->point, o, err);
    if (!r) return CC_ANALYZE_BAD_INPUT;
    const cc_h5r_info *in = cc_h5r_get_info(r);
    snprintf(s->label, sizeof s->label, "%s", in->sweep);
    snprintf(s->model, sizeof s->model, "%s", in->model_name);
    s->n_samples = in->samples;
    run_warnings(r, s->path, &s->warnings);
    if (in->samples == 0) {
        cc_error_set(err, "%s: point %ld holds no samples (its sweep was stopped before it)",
                     s->path, s->point);
        cc_h5r_close(r);
        return CC_ANALYZE_BAD_INPUT;
    }
    s->n = ob->headline(r, o, s->h, err);
    cc_h5r_close(r);
    return s->n < 0 ? CC_ANALYZE_BAD_INPUT : 0;
}

/* B's headline of the same name as A's q-th; NULL when none. */
static const cc_headline *match(const side *b, const cc_headline *a)
{
    for (int q = 0; q < b->n; q++)
        if (!strcmp(b->h[q].name, a->name)) return &b->h[q];
    return NULL;
}

static void difference(const cc_headline *a, const cc_headline *b, double *d, double *se)
{
    *d = b ? b->stat.mean - a->stat.mean : NAN;
    *se = b ? sqrt(a->stat.se * a->stat.se + b->stat.se * b->stat.se) : NAN;
}

static void json_side(cc_json *j, const char *key, const side *s)
{
    cc_json_key(j, key);
    cc_json_begin_object(j);
    cc_json_key(j, "file");
    cc_json_string(j, s->path);
    cc_json_key(j, "point");
    if (s->point >= 0)
        cc_json_long(j, s->point);
    else
        cc_json_null(j);
    cc_json_key(j, "sweep");
    cc_json_string(j, s->point >= 0 ? s->label : NULL);
    cc_json_key(j, "model");
    cc_json_string(j, s->model);
    cc_json_key(j, "n_samples");
    cc_json_long(j, s->n_samples);
    json_lines(j, "warnings", &s->warnings);
    if (s->n > 0 && s->h[0].note) {
        cc_json_key(j, "note");
        cc_json_string(j, s->h[0].note);
    }
    cc_json_end_object(j);
}

static void json_stat3(cc_json *j, const char *key, const cc_stat *s)
{
    cc_json_key(j, key);
    if (!s) {
        cc_json_null(j);
        return;
    }
    cc_json_begin_object(j);
    cc_json_key(j, "n");
    cc_json_long(j, s->n);
    cc_json_key(j, "mean");
    cc_json_double(j, s->mean);
    cc_json_key(j, "se");
    cc_json_double(j, s->se);
    cc_json_end_object(j);
}

static void side_name(char *buf, size_t size, const side *s)
{
    if (s->point >= 0)
        snprintf(buf, size, "%s, point %ld (%s)", s->path, s->point, s->label);
    else
        snprintf(buf, size, "%s", s->path);
    for (char *c = buf; *c; c++)
        if ((unsigned char)*c < 0x20 || *c == 0x7f) *c = '?';
}

static int compare_out(const side *a, const side *b, const cc_observable *ob, int json, FILE *out)
{
    if (json) {
        cc_json j;
        cc_json_init(&j, out);
        cc_json_begin_object(&j);
        cc_json_key(&j, "what");
        cc_json_string(&j, ob->name);
        json_side(&j, "a", a);
        json_side(&j, "b", b);
        cc_json_key(&j, "rows");
        cc_json_begin_array(&j);
        for (int q = 0; q < a->n; q++) {
            const cc_headline *hb = match(b, &a->h[q]);
            double d, se;
            difference(&a->h[q], hb, &d, &se);
            cc_json_begin_object(&j);
            cc_json_key(&j, "name");
            cc_json_string(&j, a->h[q].name);
            cc_json_key(&j, "unit");
            cc_json_string(&j, a->h[q].unit);
            json_stat3(&j, "a", &a->h[q].stat);
            json_stat3(&j, "b", hb ? &hb->stat : NULL);
            cc_json_key(&j, "difference");
            cc_json_double(&j, d);
            cc_json_key(&j, "difference_se");
            cc_json_double(&j, se);
            cc_json_end_object(&j);
        }
        cc_json_end_array(&j);
        cc_json_end_object(&j);
        fputc('\n', out);
        return output_failed(&j, out);
    }
    char na[1200], nb[1200];
    side_name(na, sizeof na, a);
    side_name(nb, sizeof nb, b);
    fprintf(out,
            "%s, side by side; mean ± SE (n)\n  A: %s, %ld sample(s)\n  B: %s, %ld sample(s)\n",
            ob->name, na, a->n_samples, nb, b->n_samples);
    fprintf(out, "  %-32s  %-*s %5s  %-*s %5s  %-*s\n", "", PM_WIDTH, "A", "n", PM_WIDTH, "B", "n",
            PM_WIDTH, "B - A");
    for (int q = 0; q < a->n; q++) {
        const cc_headline *hb = match(b, &a->h[q]);
        char head[96];
        fprintf(out, "  %-32s", with_unit(head, sizeof head, &a->h[q]));
        print_pm_cell(out, a->h[q].stat);
        fprintf(out, " %5ld", a->h[q].stat.n);
        cc_stat none = {0, NAN, NAN, NAN};
        print_pm_cell(out, hb ? hb->stat : none);
        fprintf(out, " %5ld", hb ? hb->stat.n : 0);
        cc_stat diff = {0, NAN, NAN, NAN};
        difference(&a->h[q], hb, &diff.mean, &diff.se);
        print_pm_cell(out, diff);
        fprintf(out, "\n");
    }
    const side *both[2] = {a, b};
    for (int k = 0; k < 2; k++)
        if (both[k]->n > 0 && both[k]->h[0].note)
            fprintf(out, "  %s: %s\n", k ? "B" : "A", both[k]->h[0].note);
    for (int k = 0; k < 2; k++)
        if (both[k]->warnings.warnings > 0) {
            fprintf(out, "  %s has settings that are valid but numerically unsound:\n",
                    k ? "B" : "A");
            print_lines(out, "    ", &both[k]->warnings);
        }
    return output_failed(NULL, out);
}

int cc_analyze_compare(const char *path_a, long point_a, const char *path_b, long point_b,
                       const cc_observable *ob, const cc_analyze_options *o, int json, FILE *out,
                       FILE *warn, cc_error *err)
{
    (void)warn;
    side a = {.path = path_a, .point = point_a}, b = {.path = path_b, .point = point_b};
    int rc = side_read(&a, ob, o, err);
    if (rc == 0) rc = side_read(&b, ob, o, err);
    rendered m;
    if (rc == 0 && !render_begin(&m, err)) rc = CC_ANALYZE_BAD_INPUT;
    if (rc == 0) rc = render_end(&m, compare_out(&a, &b, ob, json, m.mem), out);
    cc_diag_free(&a.warnings);
    cc_diag_free(&b.warnings);
    return rc;
}
