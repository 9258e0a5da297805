# Regression gate: the rangefinder at 50 Hz with 20 ms latency, noise and 5 % dropouts.
name: regression_noisy_sensor
robot:
  urdf: ../../assets/panda/panda_printhead.urdf
  mjcf: ../../scenes/panda_printhead.xml
path:
  pattern: raster
  area_mm2: 60.0
rangefinder:
  noise_std_mm: 0.02
  rate_hz: 50.0
  latency_ms: 20.0
  dropout_prob: 0.05
sim:
  time_limit_s: 60.0
