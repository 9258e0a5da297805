add_library(ppfc_sim placeholder.cpp)
target_include_directories(ppfc_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_sim PUBLIC ppfc::controller Eigen3::Eigen PRIVATE ppfc_warnings)
