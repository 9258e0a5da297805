# A destabilised controller: k_d a hundredth of Table I's, so nothing holds
# the tool on the path's plane. The tool drifts off; the run must end as
# lost_path (2 mm for 0.2 s), never as completed.
name: fault_unstable
robot:
  urdf: ../../assets/panda/panda_printhead.urdf
  mjcf: ../../scenes/panda_printhead.xml
path: {area_mm2: 60.0}
controller: {k_d: 800.0}
sim: {time_limit_s: 60.0}
