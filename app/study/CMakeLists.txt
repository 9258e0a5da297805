# ppfc_study: the study engine under sweep, compare, budget, tune and check: jobs (a scenario
# composed in one order) run on all cores, their typed rows, and a study's journal, appended as
# each job finishes and resumed by each job's scenario hash
add_library(ppfc_study jobs.cpp study_row.cpp study.cpp)
target_include_directories(ppfc_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_study
  PUBLIC ppfc_run ppfc_scenario ppfc_common ppfc_metrics nlohmann_json::nlohmann_json
  PRIVATE Threads::Threads ppfc_warnings)
