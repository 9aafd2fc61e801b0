# Paper Fig 6(c, c') and SI Fig 18(c): collective durotaxis on a gradient of
# the detachment force, F_d = max(0.2, 0.4 + slope x) with slope 1.5e-3
# nN/um, with proliferation (tension-threshold division, Table 1).
# 50 cells in two equal domains centred on x = 0; 100 samples, as in the
# paper. `--set mechanisms.division.plugin=none` gives panel (d).
# Not in the paper: the run length (10000 steps, 100 min).
name: fig6_durotaxis_fd
cells:
  count: 50
  polarity: split
mechanisms:
  cil: relocate
  division: tension_threshold
  boundary: free
  substrate: {plugin: gradient_fd, slope: 1.5e-3, F_min: 0.2, F_0: 0.4}
run:
  steps: 10000
  dt: 0.01         # min
  seed: 1
  samples: 100
output:
  every: 10
