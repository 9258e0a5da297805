# The classical baseline (closed-loop inverse kinematics, docs/controllers.md)
# with its default gains, as an overlay for the gate's entries
controller:
  kind: clik
