# ppfc_report: what every study writes beside its journal, made by the tool itself from its
# typed rows: plain tables and their Markdown (summary.md), and pictures of panels drawn by
# MuJoCo's 2-D figures off screen (the PNG writer and the OSMesa context of ppfc_image: no
# closed loop)
add_library(ppfc_report table.cpp chart.cpp axis.cpp fill_chart.cpp)
target_include_directories(ppfc_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_report
  PUBLIC ppfc_metrics ppfc_common ppfc_folder
  PRIVATE ppfc_image ppfc_sim mujoco::mujoco ppfc_warnings)
