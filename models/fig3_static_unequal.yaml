# Paper Fig 3(a-c) and SI Fig 7: a static cluster of two unequal domains.
# 50 cells, no division. The left domain is smaller, but each domain holds
# more than the minimum number of active edge cells, so the interior stalls
# and the cluster does not translate.
# Not in the paper: the domain sizes (the paper's sample came from random
# polarity); here 18 left-polarised and 32 right-polarised cells, set
# explicitly so every run starts from the same split; 20000 steps (200 min).
name: fig3_static_unequal
cells:
  count: 50
  polarity: [-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
mechanisms:
  cil: relocate
  division: none
  boundary: free
  substrate: uniform
run:
  steps: 20000
  dt: 0.01         # min
  seed: 1
  samples: 1
output:
  every: 10
