/* The model's physical parameters (MODEL.md §9, the paper's Table 1 plus the
 * choices it leaves open). Units: µm, min, nN, nN/µm. The host fills this from
 * the YAML `params:` block; every plugin receives it read-only at create time
 * and MUST NOT modify it. */
#ifndef CELLCLUTCH_PARAMS_H
#define CELLCLUTCH_PARAMS_H

typedef struct cc_params {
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
    double T_div;   /* division threshold tension, nN (default 0.99 T_s) */
    double k_div;   /* division rate once T >= T_div, 1/min */
    int N_back;     /* adhesions in the back half, including the back-end one */
    int N_front;    /* adhesions in the front half, including the front-end one */
    double K_prime; /* CIL relocation prefactor K' (Eq 7), 1/min [choice] */
    double F_CIL;   /* CIL relocation force scale (Eq 7), nN [choice] */
} cc_params;

#endif
