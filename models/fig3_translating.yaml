# Paper Fig 3(d-f) and SI Fig 8: a translating cluster whose left domain has
# too few cells to stall the interior: the whole cluster moves right.
# Not in the paper: the domain sizes; here 3 left-polarised and 47
# right-polarised cells (explicit, so every run starts the same); 20000
# steps (200 min).
name: fig3_translating
cells:
  count: 50
  polarity: [-1, -1, -1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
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
