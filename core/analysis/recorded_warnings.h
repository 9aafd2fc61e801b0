/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The warnings `run`, `sweep` and `check` give for settings that are valid
 * but numerically unsound (model_warnings.h), for the run a file recorded:
 * the same function on a model rebuilt from the recorded parameters, time
 * step, detachment form, cell count and the cil and division plugins named
 * in the file. The plugins' own warnings (made by their create) are not
 * repeated: their configuration is not rebuilt. */
#ifndef CC_RECORDED_WARNINGS_H
#define CC_RECORDED_WARNINGS_H

#include "cellclutch/params.h"
#include "diag.h"
#include "h5_read.h"

/* The model parameters the file records, the schema's default for any it
 * does not. */
void cc_recorded_params(const cc_h5r *r, cc_params *params);

/* Add the warnings of the run of r to d, each placed at `source` (e.g.
 * "out.h5:/points/000003"); returns how many. */
int cc_recorded_warnings(const cc_h5r *r, const char *source, cc_diag *d);

#endif
