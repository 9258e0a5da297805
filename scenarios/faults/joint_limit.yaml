# Fault: the arm starts with joint 7 at its limit (the seed of the start pose
# puts it there, 2.88 rad of 2.8973), and the path asks for motion that
# would push it further. The approach and the PPFC's safety layer clip the
# command so that no joint passes its limit ("|command_limited" in trace.csv);
# the OCP's constraint (14b) keeps the plan inside; the run completes with no
# joint-limit violation of the true robot.
name: fault_joint_limit
robot:
  urdf: ../../assets/panda/panda_printhead.urdf
  mjcf: ../../scenes/panda_printhead.xml
  initial_q: [0.0, -0.785398, 0.0, -2.356194, 0.0, 1.570796, 2.88]
path: {area_mm2: 60.0}
sim: {time_limit_s: 60.0}
