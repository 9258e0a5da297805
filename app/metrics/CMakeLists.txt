# ppfc_metrics: ICP registration against the desired polyline, the run's error
# metrics (the paper's Table II and more), trace.csv and metrics.json, and what
# the skin got in its own frame (skin_metrics); what the tools know about
# each metric (metric_facts, the registry: unit, which way is better, the
# machine, the gate, its text; metric_tables: the registry as tables and JSON)
add_library(ppfc_metrics
  polyline_distance.cpp
  registration.cpp
  path_progress.cpp
  trace.cpp
  metrics.cpp
  bead.cpp
  skin_metrics.cpp
  print_region.cpp
  metric_facts.cpp
  metric_tables.cpp
)
target_include_directories(ppfc_metrics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_metrics
  PUBLIC ppfc::controller Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE nanoflann::nanoflann ppfc_warnings)
