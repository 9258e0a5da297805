# The generated forearm's wound (skin.wound_depth_mm 1, skin.wound_radius_mm
# 12 at the top centre) filled flush in layers (layers.fill: flush): the
# wound's depth below the wound finder's fit of the skin around it, sliced
# from that fit downwards in layers 0.3 mm thick; each layer prints where the
# wound is still deeper than half a layer, filled with loops parallel to its
# edge 0.8 mm apart, the nozzle holding 0.3 mm over the layer below. The
# bead is part of the world: the rangefinder, the true gap and the nozzle's
# contacts see the layers laid before. The planner assumes each layer as
# planned (layers.rescan false). Everything else is the paper's world
# (nominal.yaml's defaults: Table I, the 2 mm calibration error, 6 mm/s).
#
# 0.3 mm: the fill's top ends within half a layer of the fit (rms h / sqrt(12)
# = 0.087 mm if every layer is laid as planned, under the issue's 0.1 mm),
# and the nozzle (a contact is its tip within 0.2 mm of skin or bead,
# run/robot.cpp) keeps 0.1 mm clear of the layer below. An estimate, not swept.
#
# Loops (path.infill contour), not a perimeter and a zigzag: the zigzag's
# links run along the perimeter's bead and its ends reach into it, and that
# volume, with nowhere else to go, widens the edge of every layer. Measured
# 2026-12-25 with PPFC+ (docs/results/layers.md): a volume ratio of 1.146
# with contour_zigzag against 0.966 with contour, and 81.8 % against 92.0 %
# of the wound within +-0.15 mm.

name: wound_fill
path:
  region: wound
  wound_threshold_mm: 0.3
  infill: contour
  line_spacing_mm: 0.8  # one bead width (extruder.bead_width_mm)
  point_spacing_mm: 0.2
  travel_clearance_mm: 3.0
  min_piece_length_mm: 2.0
layers:
  fill: flush
  height_mm: 0.3
