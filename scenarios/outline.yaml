# A clinician's outline as the print region: the U-shaped polygon of
# outlines/u_notch.csv (skin frame x-y, mm), projected onto the forearm over
# the wound, filled with a perimeter and a zigzag 0.8 mm apart along the
# skin. The notch cuts the zigzag's lines: the region prints as several
# pieces, the extruder off and the nozzle lifted between them.

name: outline
path:
  region: outline
  outline_file: outlines/u_notch.csv
  infill: contour_zigzag
  perimeters: 1
  line_spacing_mm: 0.8
  point_spacing_mm: 0.2
