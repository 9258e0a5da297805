# ppfc_view: a finished or a running print in a window (GLFW, MuJoCo's renderer in the
# window's OpenGL context). GLFW loads libGL (GLX) itself when a window opens, so one
# process can hold both it and the OSMesa of ppfc_render: each command uses one of them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
add_library(ppfc_view window.cpp playback.cpp live_feed.cpp replay_window.cpp view.cpp)
target_include_directories(ppfc_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_view
  PUBLIC ppfc_render ppfc_run mujoco::mujoco
  PRIVATE PkgConfig::GLFW Threads::Threads ppfc_warnings)
