# Not in the paper: the Fig 2 split cluster (two equal domains, each moving
# outwards) on an elastic layer (models/MODEL.md §8.1) instead of a rigid
# substrate: soft, medium and stiff layers, E_h = 20, 200 and 2000 nN on the
# same base anchoring kappa = 0.005 nN/um^2, so the decay length
# lambda = sqrt(E_h/kappa) is 63, 200 and 632 um (a cell is 10 um long, the
# cluster 750 um) and a point force sees 2 sqrt(kappa E_h) = 0.63, 2 and
# 6.3 nN/um against the adhesions' k = 1 nN/um. The layer's largest strain
# under a point force F is F / (2 E_h): E_h much below 20 nN strains it
# past what a linear layer describes, and the run stops saying so. `cellclutch analyze OUT.h5 --what traction-profile`
# and `--what tension-profile` give how the edge traction and the interior
# tension change with lambda; `--what substrate` what the substrate shows.
name: elastic_split_cluster
cells:
  count: 50
  polarity: split
mechanisms:
  cil: relocate
  division: none
  boundary: free
  substrate: {plugin: elastic_layer, E_h: 200, kappa: 0.005}
run:
  steps: 20000     # 200 min, as the rigid Fig 2 runs
  dt: 0.01         # min
  seed: 1
  samples: 100
output:
  every: 10
sweep:
  zip:
    mechanisms.substrate.E_h: [20, 200, 2000]
