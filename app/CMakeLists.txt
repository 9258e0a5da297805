# The testbed: libraries (scenario, surface and path planning, MuJoCo plant,
# metrics) and the thin ppfc-sim executable.
find_package(yaml-cpp REQUIRED)
find_package(mujoco REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(nanoflann REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(common)
add_subdirectory(yaml)
add_subdirectory(sim)
add_subdirectory(metrics)
add_subdirectory(scenario)
add_subdirectory(surface)
add_subdirectory(deposit)
add_subdirectory(folder)
add_subdirectory(run)
add_subdirectory(render)
add_subdirectory(report)
add_subdirectory(study)
add_subdirectory(sweep)
add_subdirectory(check)
add_subdirectory(view)
add_subdirectory(compare)
add_subdirectory(budget)
add_subdirectory(tune)

# everything the testbed is made of, for the executable and the tests
add_library(ppfc_testbed INTERFACE)
add_library(ppfc::testbed ALIAS ppfc_testbed)
target_link_libraries(ppfc_testbed INTERFACE ppfc_common ppfc_yaml ppfc_scenario ppfc_surface ppfc_deposit ppfc_sim ppfc_metrics ppfc_folder ppfc_run ppfc_study ppfc_sweep ppfc_check ppfc_render ppfc_report ppfc_view ppfc_compare ppfc_budget ppfc_tune)

add_executable(ppfc-sim main.cpp cli/scenario_commands.cpp cli/sweep_commands.cpp
                        cli/check_command.cpp cli/compare_command.cpp cli/budget_command.cpp
                        cli/tune_command.cpp cli/study_cli.cpp cli/video_cli.cpp cli/view_cli.cpp)
target_include_directories(ppfc-sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ppfc-sim PRIVATE ppfc::testbed CLI11::CLI11 ppfc_warnings)

# installed: the executable and what it reads at run time, laid out as in the source tree so
# that the scenarios' relative references (../scenes/..., ../assets/...) resolve. ppfc-sim finds
# <prefix>/share/ppfc as ../share/ppfc from its own folder (common/data_dir.hpp), so these two
# destinations go together. The testbed's libraries are static and are not installed.
install(TARGETS ppfc-sim RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes ${PROJECT_SOURCE_DIR}/assets
                  ${PROJECT_SOURCE_DIR}/scenarios
        DESTINATION share/ppfc)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/plot_run.py DESTINATION share/ppfc/scripts)
