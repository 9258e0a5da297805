# ppfc_render: pictures and videos of a run (MuJoCo's renderer on OSMesa, PNG by libpng,
# H.264 by the ffmpeg program)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
# ppfc_image: what a picture needs besides MuJoCo's renderer (a colour map, the PNG writer, the
# OSMesa context), apart so that the studies' reports link it without the closed loop
add_library(ppfc_image image.cpp)
target_include_directories(ppfc_image PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_image PUBLIC PkgConfig::OSMESA PRIVATE PNG::PNG ppfc::controller ppfc_warnings)
add_library(ppfc_render replay.cpp replay_scene.cpp shadow_fit.cpp bead_mesh.cpp view_fit.cpp
  offscreen.cpp render.cpp encoder.cpp video.cpp)
target_include_directories(ppfc_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_render
  PUBLIC ppfc_image ppfc_folder ppfc_sim
  PRIVATE PkgConfig::OSMESA mujoco::mujoco nlohmann_json::nlohmann_json ppfc_warnings)
