# A small Fig 6-like ensemble (paper Fig 6: durotaxis of a dividing
# cluster): 10 cells with random polarity on a stiffness gradient
# (gradient_k, k = max(0.2, 0.4 + slope x)) that divide when their tension
# passes T_div (tension_threshold). Short runs and many samples: the
# ensemble's mean drift up the gradient is the observable. Used by
# tests/bench/ensemble.sh; `cellclutch sweep` runs its slope sweep.
name: durotaxis_small


cells:
  count: 10
  polarity: random

mechanisms:
  speed_load: {plugin: linear_clutch}
  cil: {plugin: relocate}
  division: {plugin: tension_threshold, T_div: 4}  # nN; [choice] below 0.99 T_s so that a 10-cell cluster divides
  boundary: {plugin: free}
  substrate: {plugin: gradient_k, slope: 1.5e-3, k_min: 0.2, k_0: 0.4}

run:
  steps: 5000
  dt: 0.01         # min
  seed: 1
  samples: 16

output:
  every: 50
  observables: [cells, events]

sweep:
  product:
    mechanisms.substrate.slope: [0, 1.5e-3, 3e-3]
