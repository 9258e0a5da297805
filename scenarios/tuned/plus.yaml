# PPFC+ with its tuned gains: the "plus" controller of ppfc-sim compare, an
# overlay laid over a scenario (app/scenario/overlay.hpp; docs/controllers.md).
# Written by `ppfc-sim tune scenarios/tune/plus.yaml --out runs/tune_plus`
# (nominal raster and spiral, seeds 1 and 2; 30 evaluations, objective
# 0.4175 at the hand-found start, 0.3584 here). k_qd and the layer-height
# gain ended at their bounds.
controller:
  projection: task
  alignment: reference
  k_d: 234703269.66176775
  k_a: 953447.898831645
  k_v: 666963.6758552194
  k_qd: 6
layer_height:
  gain: 25
