# ppfc_yaml: reading YAML that may be hostile, for the scenario, sweep and
# baselines readers: a scan of the raw text, yaml-cpp under an allocation
# budget, single values read with one clear error each, and a file's maps
# read with unknown and repeated keys refused (document.hpp)
add_library(ppfc_yaml
  error.cpp
  values.cpp
  text_scan.cpp
  document.cpp
  parse_budget.cpp
)
target_include_directories(ppfc_yaml PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_yaml
  PUBLIC ppfc::controller ppfc_common yaml-cpp
  PRIVATE ppfc_warnings)
