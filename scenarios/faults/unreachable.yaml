# Fault: the forearm lies 1.2 m in front of the robot, out of the Panda's
# reach (855 mm). The scenario is refused before the simulation starts:
# "the arm cannot reach the approach pose above path point 0", exit code 2.
name: fault_unreachable
robot:
  urdf: ../../assets/panda/panda_printhead.urdf
  mjcf: ../../scenes/panda_printhead.xml
skin: {position_mm: [1200.0, 0.0, 150.0]}
path: {area_mm2: 60.0}
