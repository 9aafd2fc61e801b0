# Paper Fig 4(d) and SI Fig 13 (and the "reduced division" curves of Fig 4h
# and SI Fig 4): a proliferating cluster with infrequent division,
# k_div = 0.005/min (T_div = 0.99 T_s): division waves are well separated.
# 50 cells in two equal domains, Table 1 otherwise.
# Not in the paper: whether Fig 4(d, e) were pre-confined (here: no, open
# ends, l0 = 5 and the default spacing) and the run length (20000 steps,
# 200 min). The "normal division" run of SI Fig 12 is this model with
# --set mechanisms.division.k_div=1.
name: fig4de_division_reduced
cells:
  count: 50
  polarity: split
mechanisms:
  cil: relocate
  division: {plugin: tension_threshold, k_div: 0.005}  # 1/min (Table 1: 1)
  boundary: free
  substrate: uniform
run:
  steps: 20000
  dt: 0.01         # min
  seed: 1
  samples: 1
output:
  every: 10
