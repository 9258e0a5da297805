# ppfc_sweep: Monte-Carlo sweeps over scenario keys, their studies, shards and merging
add_library(ppfc_sweep trials_file.cpp study.cpp sweep.cpp merge.cpp sweep_report.cpp
  sweep_stats.cpp limit_reach.cpp sweep_analysis.cpp sweep_figure.cpp)
target_include_directories(ppfc_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_sweep
  PUBLIC ppfc_study ppfc_run ppfc_scenario ppfc_common nlohmann_json::nlohmann_json ppfc_report
  PRIVATE Threads::Threads ppfc_warnings)
