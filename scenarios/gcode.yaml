# A slicer's G-code printed on the forearm as it comes: gcode/wound_disk.gcode
# (CuraEngine 4.13, a 20 mm disk, one layer: gcode/README.md), its X0 Y0 at
# the skin frame's top centre, each extruding move wrapped down the skin
# frame's z onto the skin. Its heating, fan, homing and motor commands mean
# nothing on skin and are skipped (the run says which); its prime lines
# before ;LAYER:0 are not printed. Each run of extruding moves is a piece,
# every other move travel (the nozzle lifted).

name: gcode
path:
  source: gcode
  gcode_file: gcode/wound_disk.gcode
  point_spacing_mm: 0.2
