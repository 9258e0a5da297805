# Regression gate: a small self-intersecting figure eight (Algorithm 1 at the crossing).
name: regression_figure_eight
robot:
  urdf: ../../assets/panda/panda_printhead.urdf
  mjcf: ../../scenes/panda_printhead.xml
path:
  pattern: figure_eight
  area_mm2: 60.0
sim:
  time_limit_s: 60.0
