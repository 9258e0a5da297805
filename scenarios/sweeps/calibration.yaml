# Calibration errors up to 3 mm and 2 deg in any direction, over a shorter
# raster on the nominal forearm (the paper's set-up otherwise). Each trial
# draws a translation and a rotation, uniform in direction and in length.
#   ppfc-sim sweep scenarios/sweeps/calibration.yaml --out runs/sweep
name: calibration
base: ../nominal.yaml
seed: 2026
trials: 200
# the same forearm and sensor noise in every trial (the base's seed, common
# random numbers): the spread is the calibration error's alone
trial_seeds: common
set:
  path.area_mm2: 100
parameters:
  calibration.translation_mm: {distribution: ball, max: 3.0}
  calibration.rotation_deg: {distribution: ball, max: 2.0}
# what the sweep reports each trial against (sweep.png draws them; they change
# no exit code): the print is safe, with no contact and no limit crossed
limits:
  nozzle_contacts: {max: 0}
  joint_limit_violations: {max: 0}
  velocity_limit_violations: {max: 0}
