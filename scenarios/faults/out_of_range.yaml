# Fault: the rangefinder sees nothing beyond 5 mm, and the approach starts
# 10 mm above the path. Every reading is out of range, so the layer-height
# controller holds, the gap never settles, and the run stops cleanly with
# outcome approach_failed (exit code 1) and its metrics written.
name: fault_out_of_range
robot:
  urdf: ../../assets/panda/panda_printhead.urdf
  mjcf: ../../scenes/panda_printhead.xml
path: {area_mm2: 60.0, approach_clearance_mm: 10.0}
rangefinder: {max_range_mm: 5.0}
sim: {time_limit_s: 60.0}
