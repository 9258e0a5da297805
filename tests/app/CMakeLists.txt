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

# test_command_line runs the ppfc-sim binary itself
target_compile_definitions(app_test_command_line PRIVATE PPFC_SIM="$<TARGET_FILE:ppfc-sim>")
add_dependencies(app_test_command_line ppfc-sim)

# test_resume starts, kills and resumes the ppfc-sim binary itself
target_compile_definitions(app_test_resume PRIVATE PPFC_SIM="$<TARGET_FILE:ppfc-sim>")
add_dependencies(app_test_resume ppfc-sim)
