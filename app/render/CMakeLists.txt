# ppfc_render: off-screen pictures of a run (MuJoCo's renderer on OSMesa, PNG by libpng)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
add_library(ppfc_render image.cpp replay.cpp replay_scene.cpp offscreen.cpp render.cpp)
target_include_directories(ppfc_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_render
  PUBLIC ppfc_run ppfc_sim
  PRIVATE PkgConfig::OSMESA PNG::PNG mujoco::mujoco ppfc_warnings)
