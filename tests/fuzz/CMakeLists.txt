# libFuzzer targets (PPFC_FUZZ=ON, clang): scripts/fuzz.sh builds and runs them,
# one per input kind the tool reads from a user
set(fuzz_libraries
  fuzz_scenario ppfc_scenario
  fuzz_sweep ppfc_scenario
  fuzz_tune ppfc_tune
  fuzz_baselines ppfc_check
  fuzz_preset ppfc_budget
  fuzz_gcode ppfc_toolpath)
while(fuzz_libraries)
  list(POP_FRONT fuzz_libraries target library)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ${library})
endwhile()
# the meshes: one source, the file's suffix tells load_mesh the format
foreach(format stl obj)
  add_executable(fuzz_${format} fuzz_mesh.cpp)
  target_link_libraries(fuzz_${format} PRIVATE ppfc_surface)
  target_compile_definitions(fuzz_${format} PRIVATE PPFC_FUZZ_MESH_SUFFIX=".${format}")
endforeach()
set(fuzz_targets fuzz_scenario fuzz_sweep fuzz_tune fuzz_baselines fuzz_preset fuzz_gcode
                 fuzz_stl fuzz_obj)
foreach(target ${fuzz_targets})
  target_compile_definitions(${target} PRIVATE PPFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
