# Regression gate: a short spiral from its tight centre outwards.
name: regression_spiral
robot:
  urdf: ../../assets/panda/panda_printhead.urdf
  mjcf: ../../scenes/panda_printhead.xml
path:
  pattern: spiral
  area_mm2: 60.0
sim:
  time_limit_s: 60.0
