# Paper SI Fig 5: the speed of a free single cell against the cell-substrate
# adhesion stiffness k (50 samples per value, as in the paper). A larger k
# detaches adhesions faster, so the cell moves faster. A sweep:
#   cellclutch sweep models/si5_speed_vs_k.yaml -o si5.h5 --summary si5.json
#   cellclutch analyze si5.h5 --what speed
# prints v1 and T_cycle (mean +- SE) with one row per point.
# Points 0-4 are the paper's scheme, dt = 0.01 min. There detachment is not
# resolved for k = 2 and 4 (k_off dt > 1, so min(1, k_off dt) saturates:
# `check` and `analyze` flag those points), and every k carries the time
# step's error (v1 comes out low). Points 5-9 run the same k again at a
# time step that resolves them and where v1 no longer moves with dt beyond
# its SE: dt = 0.001 min, and 0.0001 min for k = 4, whose detachment needs
# it; over the same 50 min, recording every 0.1 min. The table thus shows
# the paper's scheme and the converged answer side by side.
# Not in the paper: the values of k (here 1, Table 1; the sweep's are a
# choice) and the run length (5000 steps, 50 min; v1 is measured after a
# 10 min transient).
name: si5_speed_vs_k
params:
  k: 1             # nN/um, the swept parameter
cells:
  count: 1
  polarity: all_right
mechanisms:
  cil: relocate
  division: none
  boundary: free
  substrate: uniform
run:
  steps: 5000
  dt: 0.01         # min
  seed: 1
  samples: 50
output:
  every: 10
sweep:
  zip:
    params.k:     [0.25, 0.5, 1, 2, 4, 0.25, 0.5, 1, 2, 4]
    run.dt:       [0.01, 0.01, 0.01, 0.01, 0.01, 0.001, 0.001, 0.001, 0.001, 0.0001]
    run.steps:    [5000, 5000, 5000, 5000, 5000, 50000, 50000, 50000, 50000, 500000]
    output.every: [10, 10, 10, 10, 10, 100, 100, 100, 100, 1000]
