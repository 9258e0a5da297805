# The nominal set-up with an outward spiral over the same area: turns 2 mm
# apart, about 32 mm across.

path:
  pattern: spiral
  area_mm2: 800.0
  line_spacing_mm: 2.0  # between turns
  point_spacing_mm: 0.5
