# benchmarks added below

# time per forward_kinematics / position_jacobian_derivative call
add_executable(ppfc-bench-kinematics bench_kinematics.cpp)
target_link_libraries(ppfc-bench-kinematics PRIVATE ppfc::controller ppfc_warnings)
target_compile_definitions(ppfc-bench-kinematics PRIVATE PPFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# QpSolver::solve on application-like QPs (n = 56, m = 112), cold vs warm start
add_executable(ppfc-bench-qp bench_qp.cpp)
target_link_libraries(ppfc-bench-qp PRIVATE ppfc::controller ppfc_warnings)

# ppfc-bench: our solver vs IPOPT, SLSQP and finite-difference gradients on
# instances recorded from a closed loop
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
# its instance file (--dump, --load) and the check of a cost gap (KKT
# residuals, an independent cost, NLopt's CCSAQ as a third solver), also
# linked by tests/test_gap_check.cpp; --trace's view of our solver's steps
add_library(ppfc_bench_support STATIC instance_dump.cpp gap_check.cpp solver_trace.cpp
                                      solve_modes.cpp)
target_include_directories(ppfc_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ppfc_bench_support PUBLIC ppfc::controller ppfc_reference
                                         PRIVATE nlohmann_json::nlohmann_json ppfc_warnings)
target_compile_definitions(ppfc_bench_support PRIVATE PPFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(ppfc-bench ppfc_bench.cpp)
target_link_libraries(ppfc-bench PRIVATE ppfc::controller ppfc::testbed ppfc_reference ppfc_test_support
                                         ppfc_bench_support CLI11::CLI11 nlohmann_json::nlohmann_json
                                         ppfc_warnings)

# SurfaceQuery::ray / closest and plan_path on the generated skin
add_executable(ppfc-bench-surface bench_surface.cpp)
target_link_libraries(ppfc-bench-surface PRIVATE ppfc_surface ppfc_warnings)

# the joint velocity interface's gain and delay from command to joint velocity
add_executable(ppfc-bench-interface bench_interface.cpp)
target_link_libraries(ppfc-bench-interface PRIVATE ppfc::testbed ppfc_warnings)
target_compile_definitions(ppfc-bench-interface PRIVATE PPFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# the deposited surface: a step's deposit and the queries of skin plus bead
add_executable(ppfc-bench-deposit bench_deposit.cpp)
target_link_libraries(ppfc-bench-deposit PRIVATE ppfc_deposit ppfc_warnings)

# the machine's time taken from a fixed piece of work (the deadline mode's bound is read against it)
add_executable(ppfc-jitter machine_jitter.cpp)
target_link_libraries(ppfc-jitter PRIVATE Eigen3::Eigen CLI11::CLI11 ppfc_warnings)
