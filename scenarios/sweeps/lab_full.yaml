# The scale test of the lab preset: 1000 trials of the full nominal scenario
# with every error source of scenarios/realism/lab.yaml (the scan, the
# patient, the mounted rangefinder, the robot's kinematic errors, its
# encoders, elastic joints and unknown load), each trial with its own seed
# for every random draw of the preset (the scenario's seed is a parameter,
# which trial_seeds: per_trial takes as the trial's) and a calibration
# error drawn uniform in direction and length up to 3 mm and 2 deg, as
# calibration_full.yaml.
# On 2 cores: see docs/realism.md ("What the models cost") for the wall time.
#   ppfc-sim sweep scenarios/sweeps/lab_full.yaml --out runs/lab_full
name: lab_full
base: ../nominal.yaml
overlays: [../realism/lab.yaml]
seed: 2027
trials: 1000
# a seed per trial: the drawn seed below is each trial's own
trial_seeds: per_trial
parameters:
  calibration.translation_mm: {distribution: ball, max: 3.0}
  calibration.rotation_deg: {distribution: ball, max: 2.0}
  seed: {distribution: integer, min: 1, max: 1000000000}
# what the sweep reports each trial against (sweep.png draws them; they change
# no exit code): the print is safe, with no contact and no limit crossed
limits:
  nozzle_contacts: {max: 0}
  joint_limit_violations: {max: 0}
  velocity_limit_violations: {max: 0}
