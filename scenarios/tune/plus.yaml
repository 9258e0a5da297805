# PPFC+ (docs/controllers.md): the switches fixed, the cost gains and the
# layer-height gain tuned from the hand-found start, on the nominal raster
# and the spiral with two seeds each. The figure eight, seeds 3 to 10 and the
# calibration sweep (scenarios/sweeps/plus_robustness.yaml) are held out.
#   ppfc-sim tune scenarios/tune/plus.yaml --out runs/tune_plus
# Its tuned.yaml is shipped as scenarios/tuned/plus.yaml.

name: plus
scenarios: [../nominal.yaml, ../spiral.yaml]
seeds: [1, 2]
set:
  controller.projection: task
  controller.alignment: reference
parameters:  # the starts were found by hand (docs/controllers.md)
  controller.k_d: {min: 1.0e6, max: 1.0e9, scale: log, start: 8.0e+07}
  controller.k_a: {min: 1.0e4, max: 1.0e7, scale: log, start: 6.0e+05}
  controller.k_v: {min: 1.0e4, max: 1.0e7, scale: log, start: 2.0e+05}
  controller.k_qd: {min: 0.06, max: 6.0, scale: log, start: 0.6}
  layer_height.gain: {min: 4.0, max: 25.0, scale: linear, start: 16.0}
objective:
  tracking_rms_mm: {weight: 1.0, scale: 0.05}
  angle_rms_deg: {weight: 1.0, scale: 0.2}
  layer_height_rms_error_mm: {weight: 1.0, scale: 0.03}
limits:
  outcome: completed
  nozzle_contacts: {max: 0}
  joint_limit_violations: {max: 0}
  velocity_limit_violations: {max: 0}
  tracking_max_mm: {max: 0.3}
  speed_along_path_p5_mm_s: {min: 5.4}
  speed_along_path_p95_mm_s: {max: 6.6}
  backtrack_mm: {max: 0.2}
aggregate: mean
algorithm: bobyqa
max_evaluations: 30
initial_step: 0.1
seed: 1
