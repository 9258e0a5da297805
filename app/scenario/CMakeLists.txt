# ppfc_scenario: the scenario schema, its YAML loader, checks and dump (its
# geometry's sections are ppfc_surface's parameters; the
# checks of series-elastic joints compile the scene: ppfc_sim; the limits on
# metrics name the metrics of ppfc_metrics)
add_library(ppfc_scenario
  blame.cpp
  checks.cpp
  checks_elastic.cpp
  scenario_dump.cpp
  scenario_loader.cpp
  schema.cpp
  schema_keys.cpp
  sweep_spec.cpp
  metric_limits.cpp
  overlay.cpp)
target_include_directories(ppfc_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_scenario
  PUBLIC ppfc::controller ppfc_yaml ppfc_common ppfc_surface
  PRIVATE yaml-cpp ppfc_sim ppfc_metrics ppfc_warnings)
