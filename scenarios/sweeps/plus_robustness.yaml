# PPFC+ with the shipped gains (scenarios/tuned/plus.yaml) on the whole
# 800 mm^2 print: each trial draws a pattern, a forearm (seed 1 to 10) and a
# calibration error up to 3 mm and 2 deg in any direction.
#   ppfc-sim sweep scenarios/sweeps/plus_robustness.yaml --out runs/plus_robustness
name: plus_robustness
base: ../nominal.yaml
seed: 10
trials: 60
# a seed per trial: the drawn seed below (a forearm each) is each trial's own
trial_seeds: per_trial
overlays: [../tuned/plus.yaml]
parameters:
  path.pattern: {distribution: choice, values: [raster, spiral, figure_eight]}
  seed: {distribution: integer, min: 1, max: 10}
  calibration.translation_mm: {distribution: ball, max: 3.0}
  calibration.rotation_deg: {distribution: ball, max: 2.0}
# what the sweep reports each trial against (sweep.png draws them; they change
# no exit code): the print is safe (no contact, no limit crossed), and the
# limits PPFC+ was tuned under (scenarios/tune/plus.yaml)
limits:
  nozzle_contacts: {max: 0}
  joint_limit_violations: {max: 0}
  velocity_limit_violations: {max: 0}
  tracking_max_mm: {max: 0.3}
  speed_along_path_p5_mm_s: {min: 5.4}
  speed_along_path_p95_mm_s: {max: 6.6}
  backtrack_mm: {max: 0.2}
