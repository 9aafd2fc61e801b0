# A proliferating cluster whose cells divide by length, not tension: the
# length_threshold division rule (plugins/division/length_threshold.c,
# models/MODEL.md §11) lets a cell divide at k_div while its half-length is at least
# L_div, i.e. early in each contraction, whatever its tension. Compare with
# fig4de_division_reduced.yaml, the paper's tension threshold at the same
# k_div. Not in the paper.
name: division_length_threshold
cells:
  count: 50
  polarity: split
mechanisms:
  cil: relocate
  division: {plugin: length_threshold, L_div: 4.5, k_div: 0.005}  # um, 1/min [choice]
  boundary: free
  substrate: uniform
run:
  steps: 20000
  dt: 0.01         # min
  seed: 1
  samples: 1
output:
  every: 10
