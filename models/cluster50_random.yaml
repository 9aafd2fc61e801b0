# Paper Fig 2 (and SI Fig 6): a cluster of 50 cells with random initial
# polarity and no division, on a uniform substrate with open ends. CIL sorts
# the cells into a left and a right domain; the interior stalls.
# Run length: the paper does not state it; 20000 steps (200 min) covers the
# transient its Fig 2 kymographs show.
name: cluster50_random

params:            # models/MODEL.md §9; every key optional, these are the paper's values
  L0: 5            # µm
  v_f: 5           # µm/min
  r_contr: 0.2
  T_s: 10          # nN
  F_hs: 1.5        # nN
  l0: 5            # µm
  k_cc: 1          # nN/µm
  k: 1             # nN/µm
  K: 10            # 1/min
  F_d: 0.75        # nN
  N_back: 8
  N_front: 10

cells:
  count: 50
  polarity: random # random | split | all_left | all_right | [1, -1, ...]

mechanisms:
  speed_load: {plugin: linear_clutch}
  cil: {plugin: relocate}   # K_prime: 1 (1/min), F_CIL: 1.5 (nN) [choice], the defaults
  division: {plugin: none}
  boundary: {plugin: free}
  substrate: {plugin: uniform}

run:
  steps: 20000
  dt: 0.01         # min
  seed: 1
  samples: 1
  detach_probability: linear   # linear (the paper's min(1, k dt)) | exact (1 - exp(-k dt))

output:
  every: 10        # record after every 10th step
  observables: [cells, springs, events]
