/* SPDX-License-Identifier: GPL-3.0-or-later */
/* cellclutch: everything a mechanism plugin includes. */
#ifndef CELLCLUTCH_CELLCLUTCH_H
#define CELLCLUTCH_CELLCLUTCH_H

#include "error.h"
#include "host.h"
#include "kinds.h"
#include "laws.h"
#include "params.h"
#include "plugin.h"
#include "view.h"

#define CELLCLUTCH_VERSION "0.1.0"

#endif
