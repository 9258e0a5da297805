# ppfc_metrics: ICP registration against the desired polyline, the run's error
# metrics (the paper's Table II and more), trace.csv and metrics.json, and what
# the skin got in its own frame (skin_metrics); the metric list
# (metric_list.hpp, each metric once) and what is generated from it: the
# members, metrics.json both ways (metric_record), a study CSV's cells both
# ways (metric_cells), the registry (metric_facts: unit, which way is better,
# the machine, the gate, its text; metric_tables: the registry as tables and
# JSON); how a run ended (outcome)
add_library(ppfc_metrics
  polyline_distance.cpp
  registration.cpp
  path_progress.cpp
  trace.cpp
  metrics.cpp
  metric_record.cpp
  metric_cells.cpp
  outcome.cpp
  bead.cpp
  skin_metrics.cpp
  metric_facts.cpp
  metric_tables.cpp
)
target_include_directories(ppfc_metrics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_metrics
  PUBLIC ppfc::controller Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE nanoflann::nanoflann ppfc_warnings)
