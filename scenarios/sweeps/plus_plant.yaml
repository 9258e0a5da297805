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
# a seed per trial: the drawn seed below is each trial's own
trial_seeds: per_trial
parameters:
  seed: {distribution: integer, min: 1, max: 1000000}
  path.pattern: {distribution: choice, values: [raster, spiral, figure_eight]}
  calibration.translation_mm: {distribution: ball, max: 3.0}
  calibration.rotation_deg: {distribution: ball, max: 2.0}
  sim.joint_bandwidth_hz: {distribution: uniform, min: 5.0, max: 100.0}
  sim.command_latency_ms: {distribution: uniform, min: 0.0, max: 3.0}
  rangefinder.noise_std_mm: {distribution: uniform, min: 0.0, max: 0.02}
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
