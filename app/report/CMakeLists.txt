# ppfc_report: what every study writes beside its CSV, made by the tool itself:
# summary.md (plain tables and their statistics) and a picture of panels drawn
# by MuJoCo's 2-D figures on the off-screen context of ppfc_render
add_library(ppfc_report table.cpp chart.cpp sweep_report.cpp batch_report.cpp tune_report.cpp
  check_report.cpp)
target_include_directories(ppfc_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_report
  PUBLIC ppfc_metrics ppfc_common ppfc_scenario
  PRIVATE ppfc_render ppfc_sim mujoco::mujoco ppfc_warnings)
