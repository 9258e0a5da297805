# ppfc_folder: the run folder, its one writer and its one reader, in one CSV
# dialect (common/csv.hpp's): trace.csv and the files a run leaves, read back
# by the renderer, the window and the tests
add_library(ppfc_folder csv_file.cpp run_files.cpp fill_files.cpp run_json.cpp run_folder.cpp)
target_include_directories(ppfc_folder PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_folder
  PUBLIC ppfc_common ppfc_metrics ppfc_scenario ppfc::controller nlohmann_json::nlohmann_json
  PRIVATE ppfc_warnings)
