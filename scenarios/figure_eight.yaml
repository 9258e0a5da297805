# The nominal set-up with a figure eight (about 40 x 20 mm for 800 mm^2):
# the path crosses itself and turns both ways.

path:
  pattern: figure_eight
  area_mm2: 800.0
  point_spacing_mm: 0.5
