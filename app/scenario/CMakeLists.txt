add_library(ppfc_scenario placeholder.cpp)
target_include_directories(ppfc_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_scenario PUBLIC ppfc::controller Eigen3::Eigen PRIVATE ppfc_warnings)
