# benchmarks added below

# time per forward_kinematics / position_jacobian_derivative call
add_executable(ppfc-bench-kinematics bench_kinematics.cpp)
target_link_libraries(ppfc-bench-kinematics PRIVATE ppfc::controller ppfc_warnings)
target_compile_definitions(ppfc-bench-kinematics PRIVATE PPFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# QpSolver::solve on application-like QPs (n = 56, m = 112), cold vs warm start
add_executable(ppfc-bench-qp bench_qp.cpp)
target_link_libraries(ppfc-bench-qp PRIVATE ppfc::controller ppfc_warnings)
