# ppfc_surface: triangle meshes (STL/OBJ), the generated forearm skin, ray and
# closest-point queries (an own AABB hierarchy), print-path planning, the
# simulated depth scan the path can be planned on and the patient's motion.
add_library(ppfc_surface
  mesh.cpp
  mesh_io.cpp
  stl_io.cpp
  obj_io.cpp
  skin.cpp
  triangle.cpp
  surface_query.cpp
  patterns.cpp
  path_planner.cpp
  skin_motion.cpp
  scan.cpp
  scan_noise.cpp
)
target_include_directories(ppfc_surface PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_surface PUBLIC ppfc::controller Eigen3::Eigen PRIVATE ppfc_warnings)
