# PPFC+ (scenarios/tuned/plus.yaml) on the robustness sweep's draws: a
# forearm, a pattern, a calibration error up to 3 mm and 2 deg, the joint
# loop's bandwidth (5 to 100 Hz), the command latency (0 to 3 ms) and the
# rangefinder noise (0 to 0.02 mm), on the whole print.
#   ppfc-sim sweep scenarios/sweeps/plus_plant.yaml --out runs/plus_plant
name: plus_plant
base: ../nominal.yaml
overlays: [../tuned/plus.yaml]
seed: 8
trials: 60
parameters:
  seed: {distribution: integer, min: 1, max: 1000000}
  path.pattern: {distribution: choice, values: [raster, spiral, figure_eight]}
  calibration.translation_mm: {distribution: ball, max: 3.0}
  calibration.rotation_deg: {distribution: ball, max: 2.0}
  sim.joint_bandwidth_hz: {distribution: uniform, min: 5.0, max: 100.0}
  sim.command_latency_ms: {distribution: uniform, min: 0.0, max: 3.0}
  rangefinder.noise_std_mm: {distribution: uniform, min: 0.0, max: 0.02}
