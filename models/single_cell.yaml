# Paper Fig 1 / SI Movie S1: one free cell on a uniform substrate. It moves
# in its polarity direction at the single-cell speed v1.
name: single_cell
cells:
  count: 1
  polarity: all_right
mechanisms:
  speed_load: {plugin: linear_clutch}
  cil: {plugin: relocate}
  division: {plugin: none}
  boundary: {plugin: free}
  substrate: {plugin: uniform}
run:
  steps: 20000     # 200 min
  dt: 0.01
  seed: 1
output:
  every: 10
