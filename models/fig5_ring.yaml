# Paper Fig 5 and SI Figs 15-17: a proliferating cluster on a ring (annulus).
# It expands with division until its two outer cells are joined by a spring
# at step 5000 (t = 50 min); CIL then repolarises it in a wave and the ring
# rotates one way. Division is enhanced as in the paper: T_div = 0.9 T_s.
# Not in the paper: the initial cluster (here 50 cells in two equal domains,
# left half polarised left) and the run length (15000 steps, 150 min).
name: fig5_ring
cells:
  count: 50
  polarity: split
mechanisms:
  cil: relocate
  division: {plugin: tension_threshold, T_div: 9}  # nN, 0.9 T_s (Table 1: 0.99 T_s)
  boundary: {plugin: ring, close_step: 5000}
  substrate: uniform
run:
  steps: 15000
  dt: 0.01         # min
  seed: 1
  samples: 1
output:
  every: 10
