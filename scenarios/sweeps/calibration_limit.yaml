# calibration_full.yaml's trials zoomed onto the small translations where the
# bead placement limit is crossed (how much calibration error can a print
# afford?): the translation up to 1 mm, the rotation still up to 2 deg,
# over calibration.yaml's shorter raster (100 mm^2). calibration_full.yaml's
# 80 trials put only 8 below 0.3 mm, where the limit already fails at p95.
#   PYTHONPATH=build/python python3 examples/python/calibration_limit.py \
#       --sweep scenarios/sweeps/calibration_limit.yaml --out runs/calibration_limit_1mm
name: calibration_limit
base: ../nominal.yaml
seed: 2029
trials: 80
# the same forearm and sensor noise in every trial (the base's seed, common
# random numbers): the spread is the calibration error's alone
trial_seeds: common
set:
  path.area_mm2: 100
parameters:
  calibration.translation_mm: {distribution: ball, max: 1.0}
  calibration.rotation_deg: {distribution: ball, max: 2.0}
limits:
  bead_placement_rms_mm: {max: 0.3}
  nozzle_contacts: {max: 0}
  joint_limit_violations: {max: 0}
  velocity_limit_violations: {max: 0}
