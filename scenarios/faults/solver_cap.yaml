# Fault: the solver may take one SQP iteration and one outer iteration per
# control step. The capped iterate is feasible and is applied; every such
# solve is an event ("|iteration_limit" in trace.csv, solves_not_converged in
# metrics.json). A solve that fails outright would fall back to the shifted
# previous solution clipped to the limits (status "fallback", counted in
# solver_failures). The run keeps control and completes.
name: fault_solver_cap
robot:
  urdf: ../../assets/panda/panda_printhead.urdf
  mjcf: ../../scenes/panda_printhead.xml
path: {area_mm2: 60.0}
controller: {max_sqp_iterations: 1, max_outer_iterations: 1}
sim: {time_limit_s: 60.0}
