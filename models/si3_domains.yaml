# Paper SI Fig 3 (SI §2): the final polarity outcome of a cluster with random
# initial polarity and no division, as the portion of cells in the left
# (polarity -1) domain, for several colony sizes. CIL here is flip_one: a
# compressed head-to-head pair flips one of its two cells, chosen at random,
# the paper's SI §2 scheme played out in the full mechanical model (its rate
# is Eq 7's K' exp(|t|/F_CIL) per pair). `cellclutch analyze OUT.h5 --what
# domains` gives the histogram and how many runs end static.
# Not in the paper: the sizes (the paper does not list them; here 10, 20 and
# 40 cells, see the sweep), the run length (40000 steps, 400 min: flip_one
# coarsens more slowly than relocate; `analyze --what domains` reports the
# last flip time, so an unsettled run shows), and the sample count (64 per
# size here, 1280 in the paper).
name: si3_domains
cells:
  count: 20
  polarity: random
mechanisms:
  cil: flip_one
  division: none
  boundary: free
  substrate: uniform
run:
  steps: 40000
  dt: 0.01         # min
  seed: 1
  samples: 64
output:
  every: 200       # the final polarities and the late centre of mass are all it needs
  observables: [cells, events]
sweep:
  product:
    cells.count: [10, 20, 40]
