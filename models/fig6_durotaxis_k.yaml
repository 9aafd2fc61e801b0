# Paper Fig 6(a, a') and SI Fig 18(a): collective durotaxis on a gradient of
# the adhesion stiffness, k = max(0.2, 0.4 + slope x) with slope 1.5e-3
# nN/um^2, with proliferation (tension-threshold division, Table 1).
# 50 cells in two equal domains centred on x = 0; 100 samples, as in the
# paper. `cellclutch plot OUT.h5 --what com` draws the mean centre-of-mass
# shift with its ±1 SD band; `--set mechanisms.division.plugin=none` gives
# panel (b), `--set mechanisms.substrate.slope=...` the other gradients.
# Not in the paper: the run length (10000 steps, 100 min).
name: fig6_durotaxis_k
cells:
  count: 50
  polarity: split
mechanisms:
  cil: relocate
  division: tension_threshold
  boundary: free
  substrate: {plugin: gradient_k, slope: 1.5e-3, k_min: 0.2, k_0: 0.4}
run:
  steps: 10000
  dt: 0.01         # min
  seed: 1
  samples: 100
output:
  every: 10
