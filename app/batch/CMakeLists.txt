# ppfc_batch: the batch engine under sweep, compare, budget, tune and check: jobs
# (a scenario composed in one order) run on all cores, and a study's table, appended
# as each job finishes and resumed by each job's scenario hash
add_library(ppfc_batch jobs.cpp study_table.cpp)
target_include_directories(ppfc_batch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_batch
  PUBLIC ppfc_run ppfc_scenario ppfc_common nlohmann_json::nlohmann_json
  PRIVATE Threads::Threads ppfc_warnings)
