# Paper Fig 4(b, c) and SI Fig 11: release wave after pre-confinement, then
# division waves. 50 cells in two equal domains (left half polarised left),
# l0 raised to 10 um with a midpoint spacing of 15 um, so every spring starts
# compressed by 5 nN, more than F_hs: the cells are head-stopped between
# harmonic walls, which go at step 2000 (t = 20 min). Cells divide by the
# tension threshold (Table 1: T_div = 0.99 T_s, k_div = 1/min).
# Not in the paper: the wall stiffness (k_w = 10 nN/um, the default) and the
# run length (20000 steps, 200 min, enough for the release wave to cross
# and for several division waves).
# Release-wave speed: `cellclutch analyze OUT.h5 --what release-wave --v1 V`
# with V from `analyze` of models/single_cell.yaml.
name: fig4bc_release
params:
  l0: 10           # um (Table 1: 5)
cells:
  count: 50
  spacing: 15      # um, below 2 L0 + l0 = 20: pre-confinement
  polarity: split
mechanisms:
  cil: relocate
  division: tension_threshold
  boundary: {plugin: walls, release_step: 2000}
  substrate: uniform
run:
  steps: 20000
  dt: 0.01         # min
  seed: 1
  samples: 1
output:
  every: 10
