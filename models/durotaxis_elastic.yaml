# Not in the paper: durotaxis from substrate stiffness alone. The Fig 6
# cluster (50 cells, two domains, dividing) on an elastic layer
# (models/MODEL.md §8.1) whose membrane stiffness rises along x,
# E_h(x) = max(E_h_min, E_h + slope x): 200 nN at x = 0, doubling over the
# 375 um to the cluster's right end and down to its floor of 20 nN at the
# left end, on kappa = 0.005 nN/um^2 (lambda = 200 um and a point
# stiffness of 2 nN/um at x = 0; see elastic_split_cluster.yaml). k and F_d are the
# model's everywhere: no phenomenological k(x) or F_d(x). Without division:
# --set mechanisms.division.plugin=none. `cellclutch analyze OUT.h5 --what
# com` gives the drift of the centre of mass up the gradient.
name: durotaxis_elastic
cells:
  count: 50
  polarity: split
mechanisms:
  cil: relocate
  division: tension_threshold
  boundary: free
  substrate: {plugin: elastic_layer, E_h: 200, kappa: 0.005, slope: 0.5333, E_h_min: 20}
run:
  steps: 10000     # 100 min, as Fig 6
  dt: 0.01         # min
  seed: 1
  samples: 100
output:
  every: 10
