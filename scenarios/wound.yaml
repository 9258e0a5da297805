# The generated forearm's wound (skin.wound_depth_mm, skin.wound_radius_mm at
# the top centre) as the print region: the skin deeper than 0.3 mm below a
# smooth fit of the skin around it, found on the skin the planner sees (the
# exact skin here; the scan with scan.enabled), filled with one perimeter
# half a bead inside its edge and a zigzag whose lines lie 0.8 mm apart along
# the skin, in pieces with travel between them. Everything else is the
# paper's world (nominal.yaml's defaults: Table I, h_d 0.8 mm, the 2 mm
# calibration error, 6 mm/s). `ppfc-sim keys` lists the path.* keys.
#
# On a camera's scan (scan.enabled, e.g. under scenarios/realism/lab.yaml):
# a quadric through each sample's neighbours, and the finder's heights
# smoothed over 1.4 mm on a 1 mm grid, as in wound_fill.yaml (why, there).
# Under the lab preset, seeds 3 and 7: no wound found as read; found with
# these, 0.74 and 0.37 mm rms from the exact skin's edge. No scan in the
# paper's world: nothing here changes it.

name: wound
scan:
  fit: quadric
path:
  region: wound
  wound_threshold_mm: 0.3
  wound_grid_mm: 1.0
  wound_smoothing_mm: 1.4
  infill: contour_zigzag
  perimeters: 1
  infill_angle_deg: 0.0
  line_spacing_mm: 0.8  # one bead width (extruder.bead_width_mm)
  point_spacing_mm: 0.2
  travel_clearance_mm: 3.0
  min_piece_length_mm: 2.0
