# ppfc_run: one closed-loop run of a scenario (the testbed's main loop),
# the rangefinder model and the approach IK
add_library(ppfc_run
  rangefinder.cpp
  plant_errors.cpp
  encoders.cpp
  ik.cpp
  world.cpp
  controllers.cpp
  run_config.cpp
  robot.cpp
  approach_phase.cpp
  print_phase.cpp
  region_plan.cpp
  layer_plan.cpp
  fill_floor.cpp
  travel_phase.cpp
  print_sequence.cpp
  region_outputs.cpp
  recorder.cpp
  bead_feed.cpp
  layer_outputs.cpp
  outputs.cpp
  truth.cpp
  runner.cpp
)
target_include_directories(ppfc_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_run
  PUBLIC ppfc_common ppfc_scenario ppfc_surface ppfc_toolpath ppfc_deposit ppfc_sim ppfc_metrics ppfc_folder ppfc::controller
  PRIVATE nlohmann_json::nlohmann_json ppfc_warnings)
