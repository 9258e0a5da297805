# PPFC+ with the shipped gains (scenarios/tuned/plus.yaml) on the whole
# 800 mm^2 print: each trial draws a pattern, a forearm (seed 1 to 10) and a
# calibration error up to 3 mm and 2 deg in any direction.
#   ppfc-sim sweep scenarios/sweeps/plus_robustness.yaml --out runs/plus_robustness
name: plus_robustness
base: ../nominal.yaml
seed: 10
trials: 60
overlays: [../tuned/plus.yaml]
parameters:
  path.pattern: {distribution: choice, values: [raster, spiral, figure_eight]}
  seed: {distribution: integer, min: 1, max: 10}
  calibration.translation_mm: {distribution: ball, max: 3.0}
  calibration.rotation_deg: {distribution: ball, max: 2.0}
