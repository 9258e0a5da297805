# ppfc_reference: IPOPT and NLopt's SLSQP on the same inner problem (14) as
# SqpSolver::solve_fixed_segments, for the solver tests
add_library(ppfc_reference STATIC reference_solvers.cpp ipopt_reference.cpp slsqp_reference.cpp)
target_include_directories(ppfc_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ppfc_reference
  PUBLIC ppfc::controller
  PRIVATE PkgConfig::IPOPT NLopt::nlopt ppfc_warnings)
