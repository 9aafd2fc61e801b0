# Paper Fig 4(e) and SI Fig 14 (and the "more division" curves of Fig 4h and
# SI Fig 4): a proliferating cluster with frequent division, T_div = 0.9 T_s
# = 9 nN (k_div = 1/min): the division waves overlap.
# 50 cells in two equal domains, Table 1 otherwise.
# Not in the paper: whether it was pre-confined (here: no, open ends,
# l0 = 5) and the run length (10000 steps, 100 min: the cluster keeps
# growing, and so does the cost of a step).
name: fig4_division_more
cells:
  count: 50
  polarity: split
mechanisms:
  cil: relocate
  division: {plugin: tension_threshold, T_div: 9}  # nN, 0.9 T_s (Table 1: 0.99 T_s)
  boundary: free
  substrate: uniform
run:
  steps: 10000
  dt: 0.01         # min
  seed: 1
  samples: 1
output:
  every: 10
