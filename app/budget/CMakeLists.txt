# ppfc_budget: the error budget of a print (ppfc-sim budget), compare's runs once per error source
add_library(ppfc_budget budget.cpp budget_markdown.cpp)
target_include_directories(ppfc_budget PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_budget
  PUBLIC ppfc_compare ppfc_study ppfc_scenario ppfc_common
  PRIVATE ppfc_warnings)
