# ppfc_check: the regression gate over scenarios/regression/
add_library(ppfc_check baselines.cpp check.cpp check_files.cpp check_report.cpp)
target_include_directories(ppfc_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_check
  PUBLIC ppfc_study ppfc_run ppfc_scenario ppfc_report
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json Threads::Threads ppfc_warnings)
