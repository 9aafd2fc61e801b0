/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A checkpoint's saved state checked against its model, as strictly as a
 * model file is checked (checkpoint_internal.h): the finished samples'
 * summaries and records, and the current sample's cells, adhesions, sums,
 * boundary, random stream and totals. What --check-invariants verifies is
 * checked on the restored sim (cc_checkpoint_check, below). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "checkpoint_internal.h"
#include "rng.h"
#include "sim.h"

#define REFUSE(...) (snprintf(why, size, __VA_ARGS__), -1)

/* Rounding the running adhesion sums may gather against a recount, relative
 * to the sum of the magnitudes added. */
#define SUM_TOLERANCE 1e-7

static int finite_place(double x)
{
    return fabs(x) <= CC_CKPT_MAX_PLACE; /* false for NaN too */
}

/* NaN (none yet) or finite in [0, t]. */
static int time_or_none(double v, double t)
{
    return isnan(v) || (v >= 0 && v <= t);
}

static int check_summary(const cc_sample_summary *s, long sample, const cc_model *m, char *why,
                         size_t size)
{
    double t = (double)m->steps * m->dt, late = t + m->dt; /* events carry the end of their step */
    if (s->sample != sample)
        return REFUSE("sample %ld, field 'summary sample': %ld", sample, s->sample);
    if (s->steps != m->steps || s->time_final != t)
        return REFUSE("sample %ld, field 'summary steps': %ld steps to %g min, the model's %ld "
                      "to %g",
                      sample, s->steps, s->time_final, m->steps, t);
    if (s->cells_initial < 1 || s->cells_initial > CC_CKPT_MAX_CELLS || s->cells_final < 1 ||
        s->cells_final > CC_CKPT_MAX_CELLS)
        return REFUSE("sample %ld, field 'summary cells': %ld initial, %ld final, expected 1 to "
                      "%ld",
                      sample, s->cells_initial, s->cells_final, CC_CKPT_MAX_CELLS);
    if (!finite_place(s->com_initial) || !finite_place(s->com_final))
        return REFUSE("sample %ld, field 'summary centre of mass': %g, %g", sample, s->com_initial,
                      s->com_final);
    if (s->protrusions < 0 || s->flips < 0 || s->divisions < 0)
        return REFUSE("sample %ld, field 'summary counts': negative", sample);
    if (!(isnan(s->mean_cycle_time) || (s->mean_cycle_time >= 0 && s->mean_cycle_time <= late)) ||
        !time_or_none(s->first_flip_time, late))
        return REFUSE("sample %ld, field 'summary times': cycle %g, first flip %g min", sample,
                      s->mean_cycle_time, s->first_flip_time);
    return 0;
}

/* What the output's reader (h5_read.h) requires of the frames that resume
 * replays into the file, beyond cc_sbuf_check: ids below the initial cells
 * plus the rows plus the events; within each frame the anchors in order,
 * each on one of the frame's cells, and the grid increasing and evenly
 * spaced (one spacing for the sample, to rounding). */
static int check_record_order(const cc_sample_buffer *b, size_t n_cells, char *why, size_t size)
{
    size_t bound = n_cells + b->rows[CC_GROUP_cells] + b->n_events;
    for (size_t r = 0; r < b->rows[CC_GROUP_cells]; r++)
        if ((size_t)b->id[r] >= bound || b->parent[r] >= (long)bound)
            return REFUSE("cell row %zu: 'id' %ld or 'parent' %ld, expected below %zu", r, b->id[r],
                          b->parent[r], bound);
    size_t *mark = calloc(bound ? bound : 1, sizeof *mark);
    if (!mark) return REFUSE("out of memory for %zu ids", bound);
    size_t c0 = 0, a0 = 0, g0 = 0;
    double h = 0;
    int bad = 0;
    for (size_t f = 0; f < b->n_frames && !bad; f++) {
        size_t nc = b->per_frame[CC_GROUP_cells][f], na = b->per_frame[CC_GROUP_anchors][f];
        size_t ng = b->per_frame[CC_GROUP_grid][f];
        for (size_t r = c0; r < c0 + nc; r++)
            mark[b->id[r]] = f + 1;
        for (size_t r = a0; r < a0 + na && !bad; r++) {
            long cell = b->anchor_cell[r];
            if ((size_t)cell >= bound || mark[cell] != f + 1)
                bad = REFUSE("anchor row %zu: 'cell' %ld is not a cell of frame %zu", r, cell, f);
            else if (r > a0 && !(b->anchor_x[r] >= b->anchor_x[r - 1]))
                bad = REFUSE("anchor row %zu: 'x' %g is below the row before's %g in frame %zu", r,
                             b->anchor_x[r], b->anchor_x[r - 1], f);
        }
        for (size_t r = g0 + 1; r < g0 + ng && !bad; r++) {
            double d = b->grid_x[r] - b->grid_x[r - 1];
            if (h == 0 && d > 0) h = d;
            double slack = 1e-9 * h + 1e-14 * fmax(fabs(b->grid_x[r]), fabs(b->grid_x[r - 1]));
            if (!(d > 0 && fabs(d - h) <= slack))
                bad = REFUSE("grid row %zu: 'x' %g is %g from the row before in frame %zu, "
                             "expected the grid's spacing %g",
                             r, b->grid_x[r], d, f, h);
        }
        c0 += nc;
        a0 += na;
        g0 += ng;
    }
    free(mark);
    return bad;
}

static int check_buffer(const cc_sample_buffer *b, long sample, long last_step, const cc_model *m,
                        char *why, size_t size)
{
    cc_sbuf_limits lim = {.last_step = last_step,
                          .dt = m->dt,
                          .max_cells = CC_CKPT_MAX_CELLS,
                          .max_place = CC_CKPT_MAX_PLACE,
                          .max_attached = m->params.N_back + m->params.N_front,
                          .max_grid = CC_RECORD_MAX_GRID};
    char inner[400];
    if (cc_sbuf_check(b, &lim, inner, sizeof inner) != 0)
        return REFUSE("sample %ld, recorded %s", sample, inner);
    if (check_record_order(b, (size_t)m->n_cells, inner, sizeof inner) != 0)
        return REFUSE("sample %ld, recorded %s", sample, inner);
    return 0;
}

/* ---- the current sample ------------------------------------------------------ */

static int check_counts(const cc_saved_sim *v, long sample, const cc_model *m, char *why,
                        size_t size)
{
    size_t A = (size_t)(m->params.N_back + m->params.N_front);
    if (v->step > m->steps)
        return REFUSE("sample %ld, field 'step': %ld, the model has %ld", sample, v->step,
                      m->steps);
    if (v->time != (double)v->step * m->dt)
        return REFUSE("sample %ld, field 'time': %g, expected step x dt = %g", sample, v->time,
                      (double)v->step * m->dt);
    if (v->A != A)
        return REFUSE("sample %ld, field 'adhesions per cell': %zu, the model's %zu", sample, v->A,
                      A);
    if (!(v->rng[0] | v->rng[1] | v->rng[2] | v->rng[3]))
        return REFUSE("sample %ld, field 'random stream': all zero", sample);
    const cc_sample_summary *t = &v->totals;
    if (t->sample != sample || t->cells_initial < 1 || t->cells_initial > CC_CKPT_MAX_CELLS ||
        !finite_place(t->com_initial) || t->protrusions < 0 || t->flips < 0 || t->divisions < 0 ||
        !time_or_none(t->first_flip_time, v->time + m->dt))
        return REFUSE("sample %ld, field 'totals': out of range", sample);
    if (!(v->cycle_sum >= 0 && v->cycle_sum <= 1e300))
        return REFUSE("sample %ld, field 'cycle times': %g", sample, v->cycle_sum);
    return 0;
}

/* The boundary's state block is the plugin's: only its size can be
 * checked against the plugin's declaration. */
static int check_boundary(const cc_saved_sim *v, const cc_model *m, long sample, char *why,
                          size_t size)
{
    const cc_plugin_descriptor *d = m->mechanism[CC_KIND_BOUNDARY].descriptor;
    const cc_boundary_ops *ops = d ? d->ops : NULL;
    size_t want = ops ? ops->state_size : 0;
    if (v->boundary_state_size != want)
        return REFUSE("sample %ld, field 'boundary state': %zu bytes, but the boundary plugin "
                      "'%s' keeps %zu",
                      sample, v->boundary_state_size, d ? d->name : "?", want);
    return 0;
}

/* Ids: each >= 0, below next_id and used once; parents -1 or an id below
 * next_id. */
static int compare_long(const void *a, const void *b)
{
    long x = *(const long *)a, y = *(const long *)b;
    return (x > y) - (x < y);
}

static int check_ids(const cc_saved_sim *v, long sample, char *why, size_t size)
{
    for (size_t j = 0; j < v->n; j++)
        if (v->id[j] < 0 || v->id[j] >= v->next_id || v->parent[j] < -1 ||
            v->parent[j] >= v->next_id)
            return REFUSE("sample %ld, cell %zu, field 'id': %ld (parent %ld), expected 0 to %ld",
                          sample, j, v->id[j], v->parent[j], v->next_id - 1);
    long *ids = malloc(v->n * sizeof *ids);
    if (!ids) return REFUSE("out of memory for %zu cell ids", v->n);
    memcpy(ids, v->id, v->n * sizeof *ids);
    qsort(ids, v->n, sizeof *ids, compare_long);
    long twice = -1;
    for (size_t j = 1; j < v->n && twice < 0; j++)
        if (ids[j] == ids[j - 1]) twice = ids[j];
    free(ids);
    if (twice >= 0) return REFUSE("sample %ld, field 'id': id %ld is used twice", sample, twice);
    return 0;
}

/* One cell's values other than its adhesions. */
static int check_cell(const cc_saved_sim *v, size_t j, long sample, const cc_model *m, char *why,
                      size_t size)
{
    const cc_params *P = &m->params;
    double floor_L = (1.0 - P->r_contr) * P->L0, slack = 1e-9 * (1 + P->L0);
    if (!finite_place(v->x[j]))
        return REFUSE("sample %ld, cell %zu, field 'x': %g, expected finite within %g um", sample,
                      j, v->x[j], CC_CKPT_MAX_PLACE);
    if (!(v->L[j] >= floor_L - slack && v->L[j] <= P->L0 + slack))
        return REFUSE("sample %ld, cell %zu, field 'half-length': %g, expected %g to %g", sample, j,
                      v->L[j], floor_L, P->L0);
    if (j > 0 && !(v->x[j - 1] < v->x[j]))
        return REFUSE("sample %ld, cell %zu, field 'x': %g, not right of cell %zu at %g", sample, j,
                      v->x[j], j - 1, v->x[j - 1]);
    if (v->p[j] != 1 && v->p[j] != -1)
        return REFUSE("sample %ld, cell %zu, field 'polarity': %d, expected +1 or -1", sample, j,
                      v->p[j]);
    if (!(v->k[j] > 0 && v->k[j] <= 1e300) || !(v->F_d[j] > 0 && v->F_d[j] <= 1e300))
        return REFUSE("sample %ld, cell %zu, field 'k' or 'F_d': %g, %g, expected finite and > 0",
                      sample, j, v->k[j], v->F_d[j]);
    if (!isfinite(v->tension[j]) || !isfinite(v->head_force[j]) || !isfinite(v->traction[j]) ||
        !isfinite(v->spring[j]))
        return REFUSE("sample %ld, cell %zu, field 'tension', 'head_force', 'traction' or "
                      "'spring': not finite",
                      sample, j);
    if (!time_or_none(v->last_protrusion[j], v->time + m->dt))
        return REFUSE("sample %ld, cell %zu, field 'last_protrusion': %g min, after the state's "
                      "%g min",
                      sample, j, v->last_protrusion[j], v->time);
    if (!(v->carry[j] >= 0 && v->carry[j] <= m->dt))
        return REFUSE("sample %ld, cell %zu, field 'carry': %g, expected 0 to dt", sample, j,
                      v->carry[j]);
    if (!finite_place(v->sum_ref[j]) || !isfinite(v->sum_s[j]) || !isfinite(v->sum_r[j]) ||
        !isfinite(v->front_s[j]) || !isfinite(v->front_r[j]))
        return REFUSE("sample %ld, cell %zu, field 'adhesion sums': not finite", sample, j);
    return 0;
}

/* How far an attached adhesion's place s may be from its anchor + u (an
 * elastic substrate's, state.h: s = anchor + u after every equilibrium),
 * relative to the place: rounding is some 1e-16. */
#define PLACE_TOLERANCE 1e-9

/* An elastic substrate's anchor (NAN: not placed, or a rigid substrate's)
 * and displacement of adhesion a: either sane, and a placed anchor of an
 * attached one at s - u. A detached adhesion keeps the last ones it had. */
static int check_anchor(const cc_saved_sim *v, size_t j, size_t i, long sample, char *why,
                        size_t size)
{
    size_t a = j * v->A + i;
    double anchor = v->anchor[a], u = v->u[a];
    if ((!isnan(anchor) && !finite_place(anchor)) || !finite_place(u))
        return REFUSE("sample %ld, cell %zu, adhesion %zu (%s), field 'anchor' or 'u': %g, %g, "
                      "expected NaN or a place within %g um, and a displacement within it",
                      sample, j, i, v->att[a] ? "attached" : "detached", anchor, u,
                      CC_CKPT_MAX_PLACE);
    if (v->att[a] && !isnan(anchor) &&
        !(fabs(v->s[a] - (anchor + u)) <= PLACE_TOLERANCE * fmax(1, fabs(v->s[a]))))
        return REFUSE("sample %ld, cell %zu, adhesion %zu, field 'anchor' or 'u': anchor %.17g + "
                      "u %.17g is not the adhesion's place s = %.17g (an elastic substrate "
                      "keeps s = anchor + u)",
                      sample, j, i, anchor, u, v->s[a]);
    return 0;
}

/* Cell j's adhesions: flags 0 or 1, ratios in [-1, 1], attached anchors
 * finite, the order a permutation with the attached ones first. */
static int check_adhesions(const cc_saved_sim *v, size_t j, long sample, char *why, size_t size)
{
    size_t A = v->A, attached = 0;
    for (size_t i = 0; i < A; i++) {
        size_t a = j * A + i;
        if (v->att[a] > 1 || v->recent[a] > 1)
            return REFUSE("sample %ld, cell %zu, adhesion %zu, field 'att' or 'recent': %d, %d",
                          sample, j, i, v->att[a], v->recent[a]);
        if (!(v->r[a] >= -1 && v->r[a] <= 1))
            return REFUSE("sample %ld, cell %zu, adhesion %zu, field 'r': %g, expected -1 to 1",
                          sample, j, i, v->r[a]);
        if (v->att[a] && !finite_place(v->s[a]))
            return REFUSE("sample %ld, cell %zu, adhesion %zu, field 's': %g", sample, j, i,
                          v->s[a]);
        /* an elastic substrate's anchor (NAN: placed at the next equilibrium) and displacement */
        if (check_anchor(v, j, i, sample, why, size) != 0) return -1;
        attached += v->att[a];
    }
    if (v->attached[j] < 0 || (size_t)v->attached[j] != attached)
        return REFUSE("sample %ld, cell %zu, field 'attached': %d, but %zu adhesions are attached",
                      sample, j, v->attached[j], attached);
    unsigned char *seen = calloc(A, 1);
    if (!seen) return REFUSE("out of memory");
    int bad = 0;
    for (size_t k = 0; k < A && !bad; k++) {
        unsigned i = v->order[j * A + k];
        bad = i >= A || seen[i] || v->att[j * A + i] != (k < attached);
        if (!bad) seen[i] = 1;
    }
    free(seen);
    if (bad)
        return REFUSE("sample %ld, cell %zu, field 'adhesion order': not the cell's adhesions with "
                      "the %zu attached first",
                      sample, j, attached);
    return 0;
}

static int close_to(double kept, double recount, double magnitude)
{
    return fabs(kept - recount) <= SUM_TOLERANCE * magnitude + 1e-12;
}

/* Cell j's running sums (state.h) against a recount of its adhesions. */
static int check_sums(const cc_saved_sim *v, size_t j, long sample, char *why, size_t size)
{
    size_t A = v->A;
    double sum_s = 0, sum_r = 0, front_s = 0, front_r = 0, mag_s = 0, mag_r = 0;
    int front_n = 0;
    for (size_t i = 0; i < A; i++) {
        size_t a = j * A + i;
        if (!v->att[a]) continue;
        double ds = v->s[a] - v->sum_ref[j], r = v->r[a];
        sum_s += ds;
        sum_r += r;
        mag_s += fabs(ds);
        mag_r += fabs(r);
        if (r > 0) {
            front_n++;
            front_s += ds;
            front_r += r;
        }
    }
    if (v->front_n[j] != front_n || !close_to(v->sum_s[j], sum_s, mag_s) ||
        !close_to(v->sum_r[j], sum_r, mag_r) || !close_to(v->front_s[j], front_s, mag_s) ||
        !close_to(v->front_r[j], front_r, mag_r))
        return REFUSE("sample %ld, cell %zu, field 'adhesion sums': they disagree with a recount "
                      "of its adhesions",
                      sample, j);
    return 0;
}

static int check_cells(const cc_saved_sim *v, long sample, const cc_model *m, char *why,
                       size_t size)
{
    if (check_ids(v, sample, why, size) != 0) return -1;
    for (size_t j = 0; j < v->n; j++)
        if (check_cell(v, j, sample, m, why, size) != 0 ||
            check_adhesions(v, j, sample, why, size) != 0 || check_sums(v, j, sample, why, size))
            return -1;
    return 0;
}

int cc_ckpt_check_state(const cc_checkpoint *c, const cc_model *m, char *why, size_t size)
{
    for (long s = 0; s < c->n_done; s++)
        if (check_summary(&c->sums[s], s, m, why, size) != 0 ||
            check_buffer(&c->bufs[s], s, m->steps, m, why, size) != 0)
            return -1;
    if (!c->has_current) return 0;
    const cc_saved_sim *v = &c->sim;
    long s = c->current;
    if (check_counts(v, s, m, why, size) != 0 || check_boundary(v, m, s, why, size) != 0 ||
        check_cells(v, s, m, why, size) != 0)
        return -1;
    return check_buffer(&c->cur, s, v->step, m, why, size);
}

cc_sim *cc_ckpt_restore_sim(const cc_model *m, unsigned long long seed, long sample,
                            int check_invariants, const cc_saved_sim *v, cc_error *err)
{
    cc_sim *sim = cc_sim_create(m, seed, sample, check_invariants, err);
    if (!sim) return NULL;
    cc_state *st = &sim->st;
    if (v->A != st->A || v->n < 1) { /* cc_ckpt_check_state refuses these */
        cc_sim_free(sim);
        cc_error_set(err, "the saved state does not fit the model");
        return NULL;
    }
    if (cc_state_reserve(st, v->n) != 0 || cc_sim_reserve(sim) != 0) {
        cc_sim_free(sim);
        cc_error_set(err, "out of memory for %zu cells", v->n);
        return NULL;
    }
    st->n = v->n;
#define COPY_CELL(type, name) memcpy(st->name, v->name, v->n * sizeof(type));
    CC_STATE_CELL_ARRAYS(COPY_CELL)
#undef COPY_CELL
#define COPY_ADHESIONS(type, name) memcpy(st->name, v->name, v->n * v->A * sizeof(type));
    CC_STATE_ADHESION_ARRAYS(COPY_ADHESIONS)
#undef COPY_ADHESIONS
    st->next_id = v->next_id;
    if (v->boundary_state_size != st->boundary.state_size) { /* cc_ckpt_check_state refuses it */
        cc_sim_free(sim);
        cc_error_set(err, "the saved boundary state does not fit the boundary plugin");
        return NULL;
    }
    memcpy(st->boundary.state, v->boundary_state, v->boundary_state_size);
    cc_sim_boundary_describe(sim);
    cc_sim_state_replaced(sim);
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

/* ---- checking against the model ---------------------------------------------- */

/* A rigid substrate (no layer operations) leaves every anchor NAN and u 0. */
static int rigid_anchors(const cc_saved_sim *v, long sample, char *why, size_t size)
{
    for (size_t a = 0; a < v->n * v->A; a++)
        if (!isnan(v->anchor[a]) || v->u[a] != 0)
            return REFUSE("sample %ld, cell %zu, adhesion %zu, field 'anchor' or 'u': %g, %g on "
                          "a rigid substrate, which leaves them NaN and 0",
                          sample, a / v->A, a % v->A, v->anchor[a], v->u[a]);
    return 0;
}

int cc_checkpoint_check(cc_checkpoint *c, const cc_model *m, cc_error *err)
{
    char why[512];
    if (cc_ckpt_check_state(c, m, why, sizeof why) != 0)
        return cc_error_set(err, "checkpoint '%s' is refused: %s", c->path, why);
    if (c->has_current) {
        cc_error inner = {{0}};
        cc_sim *sim = cc_ckpt_restore_sim(m, c->seed, c->current, 0, &c->sim, &inner);
        if (sim && !sim->st.layer.ops && rigid_anchors(&c->sim, c->current, why, sizeof why)) {
            cc_sim_free(sim);
            return cc_error_set(err, "checkpoint '%s' is refused: %s", c->path, why);
        }
        int rc = sim ? cc_check_invariants(sim, "the checkpoint", &inner) : -1;
        cc_sim_free(sim);
        if (rc != 0)
            return cc_error_set(err, "checkpoint '%s' is refused: sample %ld: %s", c->path,
                                c->current, inner.message);
    }
    c->checked = 1;
    return 0;
}
