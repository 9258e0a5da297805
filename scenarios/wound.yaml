# The generated forearm's wound (skin.wound_depth_mm, skin.wound_radius_mm at
# the top centre) as the print region: the skin deeper than 0.3 mm below a
# smooth fit of the skin around it, found on the skin the planner sees (the
# exact skin here; the scan with scan.enabled), filled with one perimeter
# half a bead inside its edge and a zigzag whose lines lie 0.8 mm apart along
# the skin, in pieces with travel between them. Everything else is the
# paper's world (nominal.yaml's defaults: Table I, h_d 0.8 mm, the 2 mm
# calibration error, 6 mm/s). `ppfc-sim keys` lists the path.* keys.

name: wound
path:
  region: wound
  wound_threshold_mm: 0.3
  infill: contour_zigzag
  perimeters: 1
  infill_angle_deg: 0.0
  line_spacing_mm: 0.8  # one bead width (extruder.bead_width_mm)
  point_spacing_mm: 0.2
  travel_clearance_mm: 3.0
  min_piece_length_mm: 2.0
