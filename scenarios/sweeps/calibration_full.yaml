# A scale test: 1000 trials of the full nominal scenario (the
# paper's 800 mm^2 raster on the forearm, 79 s of printing each), each with a
# calibration error drawn uniform in direction and length up to 3 mm and
# 2 deg. On 2 cores: see docs/performance.md for the measured wall time.
#   ppfc-sim sweep scenarios/sweeps/calibration_full.yaml --out runs/calibration_full
name: calibration_full
base: ../nominal.yaml
seed: 2027
trials: 1000
# the same forearm and sensor noise in every trial (the base's seed, common
# random numbers): the spread is the calibration error's alone
trial_seeds: common
parameters:
  calibration.translation_mm: {distribution: ball, max: 3.0}
  calibration.rotation_deg: {distribution: ball, max: 2.0}
# what the sweep reports each trial against (sweep.png draws them; they change
# no exit code): the print is safe, with no contact and no limit crossed, and
# the bead lands within 0.3 mm rms of where it was meant
# (examples/python/calibration_limit.py finds the calibration error up to
# which that holds at p95)
limits:
  bead_placement_rms_mm: {max: 0.3}
  nozzle_contacts: {max: 0}
  joint_limit_violations: {max: 0}
  velocity_limit_violations: {max: 0}
