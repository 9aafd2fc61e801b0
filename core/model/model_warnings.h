/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Warnings for settings that are valid but numerically unsound: a time step
 * too coarse for the rates it must resolve, walls too soft to stop a head,
 * springs too short to keep neighbours apart. `cellclutch check` prints
 * them; each names the number that is off. */
#ifndef CC_MODEL_WARNINGS_H
#define CC_MODEL_WARNINGS_H

#include "diag.h"
#include "model.h"

/* Add one warning to diag (file: the model's source) per unsound setting of
 * a loaded model; returns how many. The paper's settings raise none. */
int cc_model_warnings(const cc_model *m, cc_diag *diag);

#endif
