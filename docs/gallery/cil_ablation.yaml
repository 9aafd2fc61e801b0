# SPDX-License-Identifier: GPL-3.0-or-later
# The 50-cell cluster of Fig 2 (models/cluster50_random.yaml) with each of
# three contact-inhibition (CIL) plugins: one sweep point each, on common
# random numbers (the same seed at every point).
name: cil_ablation
cells: {count: 50, polarity: random}
run: {steps: 20000, samples: 8}
sweep:
  product:
    mechanisms.cil.plugin: [relocate, head_stop_only, none]
