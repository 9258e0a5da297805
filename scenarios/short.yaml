# A short raster for the CI closed-loop test: about 60 mm^2, a few lines,
# done in seconds.

path:
  pattern: raster
  area_mm2: 60.0
  line_spacing_mm: 2.0
  point_spacing_mm: 0.5

sim:
  time_limit_s: 60.0
