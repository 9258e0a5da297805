add_library(ppfc_surface placeholder.cpp)
target_include_directories(ppfc_surface PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_surface PUBLIC ppfc::controller Eigen3::Eigen PRIVATE ppfc_warnings)
