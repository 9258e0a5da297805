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

#
# On a camera's scan (scan.enabled, e.g. under scenarios/realism/lab.yaml)
# the planner rebuilds the skin with a quadric through each sample's
# neighbours (scan.fit), not a plane: a plane fitted over the lab's 5 mm
# lies 0.20 mm above the wound's bottom, two thirds of a layer
# (tests/app/test_scan_wound.cpp); and the wound finder smooths the scan's
# heights over 1.4 mm on a 1 mm grid: as read, the noise of the lab's
# camera (0.3 mm) carries the depression to the searched square's edge.
# Planner's choices, swept on the lab scan's seeds 1-10 (smoothing 0.7, 1.0,
# 1.4, 2 and 3 mm, grid 0.5 to 2 mm: 1.4 mm on 1 mm found all ten wounds,
# 0.7 mm five, 2 mm on 0.5 mm none; docs/results/layers.md). The paper's
# world has no scan: nothing here changes it.

name: wound_fill
scan:
  fit: quadric
path:
  region: wound
  wound_threshold_mm: 0.3
  wound_grid_mm: 1.0
  wound_smoothing_mm: 1.4
  infill: contour
  line_spacing_mm: 0.8  # one bead width (extruder.bead_width_mm)
  point_spacing_mm: 0.2
  travel_clearance_mm: 3.0
  min_piece_length_mm: 2.0
layers:
  fill: flush
  height_mm: 0.3
