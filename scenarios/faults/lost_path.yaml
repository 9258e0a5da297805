# Fault: a controller that leaves the path. The guard that stops such a run
# (0.5 s farther than sim.max_path_deviation_mm from the path the tool should
# print) is set here to 0.05 mm, which the raster's turns exceed, so the run
# stops as lost_path with its metrics written and exit code 1 instead of
# wandering over the skin until the time limit. (With the default 5 mm the
# nominal scenario at seed 2 is stopped this way at 25 % of the path.)
name: fault_lost_path
robot:
  urdf: ../../assets/panda/panda_printhead.urdf
  mjcf: ../../scenes/panda_printhead.xml
path: {area_mm2: 60.0}
sim: {time_limit_s: 60.0, max_path_deviation_mm: 0.05}
