# Paper SI Fig 1-2 / SI Movies S2-S3: two cells facing each other. CIL flips
# one of them (the pair then translates) or, rarely, both in the same step
# (the pair stays static).
name: two_cells_head_on
cells:
  count: 2
  polarity: [1, -1]
mechanisms:
  speed_load: {plugin: linear_clutch}
  cil: {plugin: relocate}
  division: {plugin: none}
  boundary: {plugin: free}
  substrate: {plugin: uniform}
run:
  steps: 10000     # 100 min
  dt: 0.01
  seed: 1
output:
  every: 10
