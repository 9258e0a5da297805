# ppfc_compare: controllers side by side over scenarios and seeds (ppfc-sim compare): the
# controllers, their runs as a study (shared with ppfc-sim budget), the groups of rows and
# their statistics, compare.md, the grouped summary.md and picture, and the side-by-side videos
add_library(ppfc_compare compare.cpp controller_runs.cpp run_groups.cpp compare_markdown.cpp
  group_report.cpp compare_videos.cpp)
target_include_directories(ppfc_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_compare
  PUBLIC ppfc_study ppfc_run ppfc_scenario ppfc_common ppfc_report ppfc_render
  PRIVATE Threads::Threads ppfc_warnings)
