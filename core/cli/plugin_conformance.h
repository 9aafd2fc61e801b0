/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Conformance checks of a mechanism plugin: the contract of plugin.h and
 * kinds.h, checked by running the plugin rather than by reading it.
 *
 * `cellclutch plugin-check PATH.so` runs these on a plugin a user wrote, and
 * the test suite runs the same checks on every shipped plugin, so what the
 * checker demands is what the shipped plugins are held to. The checks:
 *
 *   descriptor   ABI, size, kind, name, one-line summary, ops table
 *                (cc_descriptor_validate) and create/destroy pairing
 *   schema       every parameter has a unit string and a help sentence and
 *                no two parameters overlap in the config
 *   create       two instances from the defaults (and the given overrides),
 *                under two different model parameter sets
 *   operations   each operation on standard inputs: finite outputs in their
 *                documented ranges (speed in [0, v_f], g in [0, 1], rates
 *                >= 0, k > 0 and F_d > 0, a sane boundary shape, finite
 *                terms and end forces, a contact set that settles and known
 *                events), nothing written past the n elements asked for
 *   repeatable   the same call on the same inputs gives the same bits
 *   batch        one call over n elements equals n calls over one element,
 *                in reverse order (operations must not depend on batching)
 *   instances    two instances with the same parameters agree; another
 *                instance, made, used and destroyed in between, changes
 *                nothing (no state shared through statics)
 *   range ends   each parameter at each finite end of its range (the
 *                nearest allowed value for an exclusive end): create either
 *                refuses with a message, leaving the instance untouched, or
 *                the operations still meet the checks above
 *
 * A crash inside the plugin is not caught: run the checker in its own
 * process (the CLI does). */
#ifndef CC_PLUGIN_CONFORMANCE_H
#define CC_PLUGIN_CONFORMANCE_H

#include <stddef.h>

#include "cellclutch/error.h"
#include "cellclutch/plugin.h"

/* Called once per check, in order: its name (above), whether it passed,
 * and a one-line detail (what was checked, or the first failure). */
typedef void (*cc_conformance_report_fn)(void *context, const char *check, int passed,
                                         const char *detail);

typedef struct cc_conformance_options {
    /* Plugin parameters applied over the defaults, "KEY=VALUE" (a number,
     * or true/false for a boolean), e.g. "close_step=10" for the ring,
     * which cannot be made from its defaults alone. */
    const char *const *sets;
    size_t n_sets;
    cc_conformance_report_fn report; /* MAY be NULL */
    void *context;
} cc_conformance_options;

/* Run every check on d. Returns the number of failed checks (0: the plugin
 * conforms), or -1 when an option is bad (unknown key, bad value, out of
 * range), with the message in err. */
int cc_conformance_run(const cc_plugin_descriptor *d, const cc_conformance_options *options,
                       cc_error *err);

#endif
