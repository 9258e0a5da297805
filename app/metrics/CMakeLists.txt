add_library(ppfc_metrics placeholder.cpp)
target_include_directories(ppfc_metrics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_metrics PUBLIC ppfc::controller Eigen3::Eigen PRIVATE ppfc_warnings)
