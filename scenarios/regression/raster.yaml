# Regression gate: a short raster through the nominal 2 mm calibration error.
name: regression_raster
robot:
  urdf: ../../assets/panda/panda_printhead.urdf
  mjcf: ../../scenes/panda_printhead.xml
path:
  pattern: raster
  area_mm2: 60.0
sim:
  time_limit_s: 60.0
