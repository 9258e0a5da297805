# Fault: a faulty driver delivers 20 % of the samples as NaN flagged valid.
# The layer-height controller refuses non-finite readings and holds; the run
# completes and counts them (sensor_nan_readings, "|sensor_nan" in trace.csv).
name: fault_nan_sensor
robot:
  urdf: ../../assets/panda/panda_printhead.urdf
  mjcf: ../../scenes/panda_printhead.xml
path: {area_mm2: 60.0}
rangefinder: {nan_prob: 0.2}
sim: {time_limit_s: 60.0}
