# ppfc_tune: ppfc-sim tune, NLopt's derivative-free methods on scenario keys
find_package(NLopt REQUIRED)
add_library(ppfc_tune optimizer.cpp tune_spec.cpp score.cpp history.cpp tune.cpp tune_report.cpp)
target_include_directories(ppfc_tune PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_tune
  PUBLIC ppfc_study ppfc_run ppfc_scenario ppfc_common nlohmann_json::nlohmann_json ppfc_report
  PRIVATE NLopt::nlopt yaml-cpp Threads::Threads ppfc_warnings)
