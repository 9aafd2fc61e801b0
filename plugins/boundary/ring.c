/* SPDX-License-Identifier: GPL-3.0-or-later */
/* ring: a cluster that closes into a ring (models/MODEL.md §2, §7; the paper closes
 * it at step 5000). The ring is open until it closes, then periodic: a
 * closing spring joins the right end of cell N-1 to the left end of cell 0
 * shifted by the circumference C, with extension (a_0 + C) - b_{N-1} - l0.
 * It closes either at the start of step `close_step`, with C chosen so that
 * the closing spring starts at rest, or, with a `circumference` given, at the
 * start of the first step whose seam gap (a_0 + C) - b_{N-1} is at most l0.
 * Exactly one of the two must be given. It never reopens. Once closed, the
 * closing spring is this plugin's term of the equilibrium system: the
 * corner of the cyclic system, its diagonal and right-hand side (models/MODEL.md
 * §3), and its tension the end force on both ends. k_cc and l0 come from the
 * model parameters; the instance is read-only after create (whether the ring
 * is closed is in the state block the host keeps). */
#include <math.h>
#include <stdlib.h>

#include "cellclutch/cellclutch.h"

typedef struct ring_config {
    long close_step;      /* CC_PARAM_UNSET_INT: close by the seam gap */
    double circumference; /* C, um; NAN: chosen at close_step */
} ring_config;

static const cc_param_spec ring_params[] = {
    {
        .name = "close_step",
        .type = CC_PARAM_INT,
        .offset = offsetof(ring_config, close_step),
        .default_value = 0,
        .min = 0,
        .max = HUGE_VAL,
        .flags = CC_PARAM_OPTIONAL,
        .unit = "",
        .help = "Close the ring at the start of this step, with the circumference that puts the "
                "closing spring at rest; give this or `circumference`, not both.",
    },
    {
        .name = "circumference",
        .type = CC_PARAM_REAL,
        .offset = offsetof(ring_config, circumference),
        .default_value = NAN,
        .min = 0,
        .max = HUGE_VAL,
        .flags = CC_PARAM_OPTIONAL | CC_PARAM_MIN_EXCLUSIVE | CC_PARAM_MAX_EXCLUSIVE,
        .unit = "um",
        .help = "Circumference C of the ring, which closes at the first step whose seam gap "
                "(a_0 + C) - b_{N-1} is at most l0; give this or `close_step`, not both.",
    },
};

typedef struct ring_instance {
    long close_step;      /* CC_PARAM_UNSET_INT when circumference is given */
    double circumference; /* NAN when close_step is given */
    double l0;            /* rest length of the springs, um */
    double k_cc;          /* stiffness of the springs, nN/um */
} ring_instance;

/* The state block the host keeps (kinds.h). */
typedef struct ring_state {
    int closed;           /* 1 once the closing spring joins cell N-1 to cell 0 */
    double circumference; /* C, um; NAN while not known */
} ring_state;

static int ring_create(const void *config, const cc_params *model, const cc_host *host,
                       void **instance, cc_error *err)
{
    const ring_config *cfg = config;
    (void)host;
    if (!model) return cc_error_set(err, "no model parameters given");
    if (!(isfinite(model->l0) && model->l0 >= 0))
        return cc_error_set(err, "params.l0 must be finite and >= 0 (got %g)", model->l0);
    int by_step = cfg->close_step != CC_PARAM_UNSET_INT;
    int by_circumference = !isnan(cfg->circumference);
    if (by_step == by_circumference)
        return cc_error_set(err, "give exactly one of `close_step` and `circumference` (%s)",
                            by_step ? "both are given" : "neither is given");
    if (by_circumference && !(isfinite(cfg->circumference) && cfg->circumference > 0))
        return cc_error_set(err, "`circumference` must be finite and > 0 (got %g um)",
                            cfg->circumference);
    if (by_step && cfg->close_step < 0)
        return cc_error_set(err, "`close_step` must be >= 0 (got %ld)", cfg->close_step);
    ring_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    self->close_step = cfg->close_step;
    self->circumference = by_circumference ? cfg->circumference : NAN;
    self->l0 = model->l0;
    self->k_cc = model->k_cc;
    *instance = self;
    return 0;
}

static void ring_destroy(void *instance)
{
    free(instance);
}

/* The cluster's outer ends a_0 = x_0 - L_0 and b_{N-1} = x_{N-1} + L_{N-1}. */
static double ring_left_end(const cc_cells_view *cells)
{
    return cells->x[0] - cells->half_length[0];
}

static double ring_right_end(const cc_cells_view *cells)
{
    return cells->x[cells->n - 1] + cells->half_length[cells->n - 1];
}

/* A given circumference must hold the cluster: a negative seam gap would put
 * cell N-1 past cell 0 across the seam. A gap in [0, l0] is allowed: the
 * ring then closes at step 0 with its closing spring compressed. */
static int ring_init(void *instance, const cc_cells_view *cells, void *state, cc_error *err)
{
    const ring_instance *self = instance;
    ring_state *s = state;
    if (!isnan(self->circumference) && cells->n > 0) {
        double extent = ring_right_end(cells) - ring_left_end(cells);
        if (self->circumference < extent)
            return cc_error_set(err,
                                "`circumference` (%g um) is shorter than the cluster's extent "
                                "b_{N-1} - a_0 = %g um",
                                self->circumference, extent);
    }
    s->closed = 0;
    s->circumference = self->circumference;
    return 0;
}

static cc_boundary_event ring_begin_step(void *instance, const cc_cells_view *cells, void *state)
{
    const ring_instance *self = instance;
    ring_state *s = state;
    if (s->closed || cells->n == 0) return CC_BOUNDARY_NONE;
    double a0 = ring_left_end(cells), b_last = ring_right_end(cells);
    if (isnan(self->circumference)) {
        if (cells->step < self->close_step) return CC_BOUNDARY_NONE;
        /* C such that (a_0 + C) - b_{N-1} - l0 = 0: the closing spring at rest. */
        s->circumference = b_last + self->l0 - a0;
    } else {
        if ((a0 + self->circumference) - b_last > self->l0) return CC_BOUNDARY_NONE;
        s->circumference = self->circumference;
    }
    s->closed = 1;
    return CC_BOUNDARY_RING_CLOSED;
}

static void ring_describe(const void *instance, const void *state, cc_boundary_shape *shape)
{
    const ring_instance *self = instance;
    const ring_state *s = state;
    *shape = (cc_boundary_shape){.period = s->circumference,
                                 .closed = s->closed,
                                 .left = -HUGE_VAL,
                                 .right = HUGE_VAL,
                                 .protrude_left = -HUGE_VAL,
                                 .protrude_right = HUGE_VAL,
                                 .stiffness = s->closed ? self->k_cc : 0};
}

/* The closing spring, left cell u = N-1, right cell v = 0 shifted by C,
 * pulls with k_cc (x_0 - x_{N-1} - e), e = L_{N-1} + L_0 + l0 - C: row
 * N-1 gains k_cc on the diagonal and -k_cc e on the right-hand side, row 0
 * k_cc and +k_cc e, and the corner -k_cc (models/MODEL.md §3). */
static void ring_assemble(const void *instance, const void *state, const cc_cells_view *cells,
                          cc_boundary_system *sys)
{
    const ring_instance *self = instance;
    const ring_state *s = state;
    size_t n = sys->n, u = n - 1;
    if (!s->closed || n < 2) return;
    double kcc = self->k_cc;
    double e = cells->half_length[u] + cells->half_length[0] + self->l0 - s->circumference;
    sys->diag[u] += kcc;
    sys->diag[0] += kcc;
    sys->rhs[u] -= kcc * e;
    sys->rhs[0] += kcc * e;
    sys->corner -= kcc;
}

/* The closing spring's tension k_cc ((a_0 + C) - b_{N-1} - l0) pulls cell
 * N-1's right end forward and cell 0's left end back. */
static void ring_end_forces(const void *instance, const void *state, const cc_cells_view *cells,
                            double *left, double *right)
{
    const ring_instance *self = instance;
    const ring_state *s = state;
    *left = 0;
    *right = 0;
    if (!s->closed || cells->n == 0) return;
    double tension =
        self->k_cc * (ring_left_end(cells) + s->circumference - ring_right_end(cells) - self->l0);
    *left = -tension;
    *right = tension;
}

_Static_assert(sizeof(ring_state) <= CC_BOUNDARY_STATE_MAX, "the state block is too big");

static const cc_boundary_ops ring_ops = {
    .size = sizeof(cc_boundary_ops),
    .state_size = sizeof(ring_state),
    .init = ring_init,
    .begin_step = ring_begin_step,
    .describe = ring_describe,
    .begin_solve = NULL, /* no contact set */
    .assemble = ring_assemble,
    .check_solution = NULL,
    .end_forces = ring_end_forces,
};

static const cc_plugin_descriptor ring_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_BOUNDARY,
    .name = "ring",
    .summary = "Open until it closes into a periodic ring, at close_step or when the seam gap "
               "<= l0",
    .params = ring_params,
    .n_params = sizeof ring_params / sizeof ring_params[0],
    .config_size = sizeof(ring_config),
    .create = ring_create,
    .destroy = ring_destroy,
    .ops = &ring_ops,
};

CC_PLUGIN_EXPORT(&ring_descriptor)
