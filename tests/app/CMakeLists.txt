# testbed tests: one executable per tests/app/test_*.cpp, linked to the whole testbed
file(GLOB app_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(REMOVE_ITEM app_test_sources ${CMAKE_CURRENT_SOURCE_DIR}/test_view.cpp)
foreach(source ${app_test_sources})
  get_filename_component(name ${source} NAME_WE)
  set(target app_${name})
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE ppfc::testbed ppfc_test_support GTest::gtest_main
                                          ppfc_warnings)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
endforeach()

# test_command_line, test_metric_registry and test_resume (which kills it and resumes) run the ppfc-sim binary itself
foreach(target app_test_command_line app_test_metric_registry app_test_resume)
  target_compile_definitions(${target} PRIVATE PPFC_SIM="$<TARGET_FILE:ppfc-sim>")
  add_dependencies(${target} ppfc-sim)
endforeach()
target_compile_definitions(app_test_resume PRIVATE
  PPFC_KILL_AT_ROWS="$<TARGET_FILE:ppfc-kill-at-rows>")
add_dependencies(app_test_resume ppfc-kill-at-rows)

# test_reports and test_render read the pictures back
find_package(PNG REQUIRED)
target_link_libraries(app_test_reports PRIVATE PNG::PNG)
target_link_libraries(app_test_render PRIVATE PNG::PNG)

# test_view opens windows under xvfb-run (scripts/setup.sh installs it; without it the tests
# fail): one virtual display at a time, since xvfb-run -a picks its display number racily
add_executable(app_test_view test_view.cpp)
target_link_libraries(app_test_view PRIVATE ppfc::testbed ppfc_test_support GTest::gtest_main
                                            PNG::PNG nlohmann_json::nlohmann_json ppfc_warnings)
target_compile_definitions(app_test_view PRIVATE PPFC_SIM="$<TARGET_FILE:ppfc-sim>")
add_dependencies(app_test_view ppfc-sim)
gtest_discover_tests(app_test_view DISCOVERY_TIMEOUT 60 PROPERTIES RESOURCE_LOCK xvfb)
