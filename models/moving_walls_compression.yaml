# Compression then release (not in the paper): the pre-confined cluster of
# Fig 4(b, c) between harmonic walls that, from step 500 (t = 5 min), close
# in at 0.5 um/min each, squeezing the cluster by 1 um/min for 25 min, and
# go at step 3000 (t = 30 min), after which the release wave crosses the
# cluster as in models/fig4bc_release.yaml. Cells divide by the tension
# threshold (Table 1). Walls of the default stiffness (k_w = 10 nN/um,
# [choice]).
name: moving_walls_compression
params:
  l0: 10           # um (Table 1: 5)
cells:
  count: 50
  spacing: 15      # um, below 2 L0 + l0 = 20: pre-confinement
  polarity: split
mechanisms:
  cil: relocate
  division: tension_threshold
  boundary:
    plugin: moving_walls
    start_step: 500
    left_speed: 0.5    # um/min, inwards
    right_speed: -0.5  # um/min, inwards
    release_step: 3000
  substrate: uniform
run:
  steps: 10000
  dt: 0.01         # min
  seed: 1
  samples: 1
output:
  every: 10
