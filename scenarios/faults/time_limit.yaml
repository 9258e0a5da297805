# Fault: a real-time cut far below what a solve needs (0.02 ms, enforced by
# the wall clock as on the robot). Each solve stops at its first check and
# returns the warm start, the previous solution shifted by one step; the run
# keeps control with those ("|time_limit" in trace.csv, solves_not_converged).
# Wall-clock cuts make the result depend on the machine: this scenario is for
# behaviour, not for baselines.
name: fault_time_limit
robot:
  urdf: ../../assets/panda/panda_printhead.urdf
  mjcf: ../../scenes/panda_printhead.xml
path: {area_mm2: 60.0}
controller: {time_limit_ms: 0.02, enforce_time_limit: true}
sim: {time_limit_s: 60.0}
