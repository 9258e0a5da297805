# Will the loop hold on the settings a user would try? Each trial draws a
# forearm (seed), a pattern, a calibration error up to 3 mm and 2 deg in any
# direction, the robot's joint loop bandwidth (5 to 100 Hz), the command
# latency (0 to 3 ms) and the rangefinder noise (0 to 0.02 mm), on the
# paper's set-up otherwise (the whole 800 mm^2 print).
#   ppfc-sim sweep scenarios/sweeps/robustness.yaml --out runs/robustness
name: robustness
base: ../nominal.yaml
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
# no exit code): the print is safe, with no contact and no limit crossed
limits:
  nozzle_contacts: {max: 0}
  joint_limit_violations: {max: 0}
  velocity_limit_violations: {max: 0}
