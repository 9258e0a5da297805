# ppfc_compare: controllers side by side over scenarios and seeds (ppfc-sim
# compare), and the error budget of a print on the same runs (ppfc-sim budget)
add_library(ppfc_compare batch.cpp budget.cpp budget_report.cpp compare.cpp report.cpp rows.cpp)
target_include_directories(ppfc_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_compare
  PUBLIC ppfc_batch ppfc_run ppfc_scenario ppfc_common ppfc_report
  PRIVATE nlohmann_json::nlohmann_json Threads::Threads ppfc_warnings)
