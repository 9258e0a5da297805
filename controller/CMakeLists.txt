# ppfc::controller: the paper's PPFC, free of any simulator.
add_library(ppfc_controller
  src/robot_model.cpp
  src/path.cpp
  src/ocp.cpp
  src/qp_solver.cpp
  src/sqp_solver.cpp
  src/joint_command.cpp
  src/external_controller.cpp
  src/path_following_controller.cpp
  src/approach_controller.cpp
  src/clik_controller.cpp
)
add_library(ppfc::controller ALIAS ppfc_controller)
target_include_directories(ppfc_controller PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ppfc_controller
  PUBLIC Eigen3::Eigen
  PRIVATE urdfdom::urdfdom_model ppfc_warnings)
target_compile_features(ppfc_controller PUBLIC cxx_std_17)
