find_package(GTest REQUIRED)
include(GoogleTest)

# tests/support: shared helpers (finite differences, random instances)
add_library(ppfc_test_support INTERFACE)
target_include_directories(ppfc_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(ppfc_test_support INTERFACE
  PPFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# one executable per tests/test_*.cpp, so that one broken file breaks one target
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ppfc::controller ppfc_test_support GTest::gtest_main
                                        ppfc_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()

# tests that compare with reference solvers link them as well
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(NLopt REQUIRED)
add_subdirectory(reference)
target_link_libraries(test_solver_reference PRIVATE ppfc_reference)
# ppfc-bench's check of a cost gap (tests/bench/gap_check.hpp) and its instance file
find_package(nlohmann_json REQUIRED)
target_link_libraries(test_gap_check PRIVATE ppfc_reference ppfc_bench_support
                                             nlohmann_json::nlohmann_json)

add_subdirectory(app)
add_subdirectory(bench)

# the regression gate on the error metrics: ppfc-sim check against
# scenarios/regression/baselines.yaml, with JUnit XML for CI dashboards
add_test(NAME regression_gate
         COMMAND ppfc-sim check ${PROJECT_SOURCE_DIR}/scenarios/regression/baselines.yaml
                 --junit ${CMAKE_BINARY_DIR}/regression_gate.xml)

# a study killed at a row known in advance (ptrace: every system call of it
# stops until the table holds that many rows), for kill_resume.sh and test_resume
add_executable(ppfc-kill-at-rows support/kill_at_rows.cpp)
target_link_libraries(ppfc-kill-at-rows PRIVATE ppfc_warnings)

# batch safety: SIGKILL in the middle of a sweep, then --resume
add_test(NAME sweep_kill_and_resume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/kill_resume.sh $<TARGET_FILE:ppfc-sim>
                 ${PROJECT_SOURCE_DIR}/scenarios/sweeps/calibration.yaml
                 ${CMAKE_BINARY_DIR}/kill_resume 6 $<TARGET_FILE:ppfc-kill-at-rows>)

# bad input to a subcommand is exit code 2 (main.cpp): merge of a folder that is not a sweep's
add_test(NAME merge_exit_code
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/merge_exit_code.sh $<TARGET_FILE:ppfc-sim>
                 ${CMAKE_BINARY_DIR}/merge_exit_code)

# SLURM for real: a one-node cluster from the Debian packages runs
# scripts/slurm_sweep.sh (8 trials in 4 shards, then the merge, then one shard
# cut short and resubmitted with --only); each merged trials.csv must equal a
# local single run. Skipped (exit 77) where not root.
add_test(NAME slurm_cluster
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/slurm_cluster.sh $<TARGET_FILE:ppfc-sim>
                 ${PROJECT_SOURCE_DIR}/scenarios/sweeps/calibration.yaml
                 ${CMAKE_BINARY_DIR}/slurm_cluster.txt 8 4)
set_tests_properties(slurm_cluster PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)

# an installable testbed and library: cmake --install into a fresh prefix, the
# installed ppfc-sim run from /, and examples/drive_controller built against find_package(ppfc)
add_test(NAME install_tree
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_tree.sh ${CMAKE_COMMAND}
                 ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_INSTALL_LIBDIR}
                 ${CMAKE_CXX_COMPILER})
set_tests_properties(install_tree PROPERTIES TIMEOUT 600)

# the include rule of docs/architecture.md, and that the check would catch a break of it
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME include_layers COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check_layers.py)
add_test(NAME include_layers_refuse_an_upward_include
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check_layers.py --self-test)

# a metric's name in code is checked by the compiler (metrics/metric_list.hpp): the same file
# builds with the right names, and fails naming what is misspelt with a typo in a member or in a
# MetricId
foreach(variant right member_typo id_typo)
  add_library(metric_name_${variant} OBJECT EXCLUDE_FROM_ALL metric_names/metric_name.cpp)
  target_link_libraries(metric_name_${variant} PRIVATE ppfc_metrics)
  add_test(NAME metric_name_${variant}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target metric_name_${variant})
endforeach()
target_compile_definitions(metric_name_member_typo PRIVATE PPFC_MEMBER_TYPO)
target_compile_definitions(metric_name_id_typo PRIVATE PPFC_ID_TYPO)
set_tests_properties(metric_name_member_typo PROPERTIES PASS_REGULAR_EXPRESSION
  "has no member named [^ ]*tracking_rms[^_a-z]")
set_tests_properties(metric_name_id_typo PROPERTIES PASS_REGULAR_EXPRESSION
  "tracking_rms[^_a-z][^ ]* is not a member of [^ ]*ppfc::app::MetricId")

# the metric tables of README.md and docs/usage.md are the registry's (ppfc-sim metrics
# --markdown); scripts/metric_tables.py rewrites them. Without ppfc-sim the scripts that read
# the registry say what to build.
add_test(NAME metric_tables
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/metric_tables.py --check
                 --sim $<TARGET_FILE:ppfc-sim>)
add_test(NAME metric_registry_names_what_to_build
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/compare_trials.py
                 ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/README.md
                 --sim ${CMAKE_BINARY_DIR}/no_such_ppfc-sim)
set_tests_properties(metric_registry_names_what_to_build PROPERTIES
  PASS_REGULAR_EXPRESSION "no_such_ppfc-sim is not an executable: build it \\(cmake --build build --target ppfc-sim\\)")

# the Python module (python/, docs/python.md): pytest, the examples and the notebook
if(PPFC_PYTHON_BUILT)
  add_subdirectory(python)
endif()
