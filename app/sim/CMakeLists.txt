# ppfc_sim: the MuJoCo plant (scene loading with a runtime skin, the Panda's
# physics with Gaz et al.'s friction) and the robot's own joint velocity loop.

# Debian's mujoco config lists /usr/include/libqhull_r/, which libmujoco-dev
# does not install; CMake refuses non-existent include directories, so keep
# only the ones that exist.
get_target_property(mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(mujoco_existing_includes "")
foreach(dir IN LISTS mujoco_includes)
  if(EXISTS "${dir}")
    list(APPEND mujoco_existing_includes "${dir}")
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${mujoco_existing_includes}")

add_library(ppfc_sim
  mujoco_handles.cpp
  scene.cpp
  elastic_joints.cpp
  elastic_modes.cpp
  skin_tiles.cpp
  robot_errors.cpp
  friction.cpp
  plant.cpp
  plant_rays.cpp
  elastic_step.cpp
  mesh_rays.cpp
  box_tree.cpp
  command_stream.cpp
  joint_controller.cpp
)
add_library(ppfc::sim ALIAS ppfc_sim)
target_include_directories(ppfc_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_sim
  PUBLIC mujoco::mujoco ppfc::controller Eigen3::Eigen ppfc_common
  PRIVATE ppfc_warnings)
