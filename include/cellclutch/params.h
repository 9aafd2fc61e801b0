/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The model's physical parameters shared by the host and several plugins
 * (models/MODEL.md §9, the paper's Table 1 plus the choices it leaves open). Units:
 * µm, min, nN, nN/µm. The host fills this from the YAML `params:` block;
 * every plugin receives it read-only at create time and MUST NOT modify it.
 *
 * ABI 2: the struct starts with its size (a plugin reads a field only when
 * `size` covers it; fields are only appended). The parameters of one
 * mechanism left it for that plugin's own schema: T_div and k_div are
 * parameters of the division plugins, K_prime and F_CIL of the cil plugins
 * (mechanisms.KIND.NAME in the model; the old params.NAME spellings still
 * load, with a warning). k_w stays here until the boundary plugin that
 * uses it declares it. */
#ifndef CELLCLUTCH_PARAMS_H
#define CELLCLUTCH_PARAMS_H

#include <stddef.h>

typedef struct cc_params {
    size_t size;    /* sizeof(cc_params) as the host was built */
    double L0;      /* rest half-length of a cell, µm */
    double v_f;     /* free contraction speed of the half-length, µm/min */
    double r_contr; /* maximum contraction ratio; floor half-length (1 - r_contr) L0 */
    double T_s;     /* stall tension, nN */
    double F_hs;    /* head-stopping force (Eq 6), nN */
    double l0;      /* rest length of the inter-cellular spring, µm */
    double k_cc;    /* stiffness of the inter-cellular spring, nN/µm */
    double k;       /* cell-substrate adhesion stiffness, nN/µm */
    double K;       /* attachment rate and detachment prefactor (Eq 4), 1/min */
    double F_d;     /* critical detachment force (Eq 4), nN */
    int N_back;     /* adhesions in the back half, including the back-end one */
    int N_front;    /* adhesions in the front half, including the front-end one */
} cc_params;

/* The size of the first ABI-2 cc_params. */
#define CC_PARAMS_SIZE_V2_0 (offsetof(cc_params, k_w) + sizeof(double))

#endif
