# testbed tests: one executable per tests/app/test_*.cpp, linked to the whole testbed
file(GLOB app_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${app_test_sources})
  get_filename_component(name ${source} NAME_WE)
  set(target app_${name})
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE ppfc::testbed ppfc_test_support GTest::gtest_main
                                          ppfc_warnings)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
endforeach()

# test_command_line and test_metric_registry run the ppfc-sim binary itself
foreach(target app_test_command_line app_test_metric_registry)
  target_compile_definitions(${target} PRIVATE PPFC_SIM="$<TARGET_FILE:ppfc-sim>")
  add_dependencies(${target} ppfc-sim)
endforeach()

# test_reports reads the pictures back
find_package(PNG REQUIRED)
target_link_libraries(app_test_reports PRIVATE PNG::PNG)
