# libFuzzer targets (PPFC_FUZZ=ON, clang): scripts/fuzz.sh builds and runs them
add_executable(fuzz_scenario fuzz_scenario.cpp)
target_link_libraries(fuzz_scenario PRIVATE ppfc_scenario)
target_compile_definitions(fuzz_scenario PRIVATE PPFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)
