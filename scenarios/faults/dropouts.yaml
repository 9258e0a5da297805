# Fault: the rangefinder loses 30 % of its samples. The layer-height
# controller holds (zero axial speed) on each lost sample; the run completes.
name: fault_dropouts
robot:
  urdf: ../../assets/panda/panda_printhead.urdf
  mjcf: ../../scenes/panda_printhead.xml
path: {area_mm2: 60.0}
rangefinder: {dropout_prob: 0.3}
sim: {time_limit_s: 60.0}
