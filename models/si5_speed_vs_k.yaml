# Paper SI Fig 5: the speed of a free single cell against the cell-substrate
# adhesion stiffness k (50 samples per value, as in the paper). A larger k
# detaches adhesions faster, so the cell moves faster. Sweep k with --set:
#   for k in 0.25 0.5 1 2 4; do
#     cellclutch run models/si5_speed_vs_k.yaml --set params.k=$k -o si5-k$k.h5 --quiet
#     cellclutch analyze si5-k$k.h5 --what speed
#   done
# Not in the paper: the values of k (here 1, Table 1; the loop above is a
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
