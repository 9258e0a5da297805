// libFuzzer target for the scenario loader: any input either loads or is
// refused with one ScenarioError; anything else (another exception, a crash,
// a sanitizer report, a hang, memory without bound) is a finding.
//
//   scripts/fuzz.sh [SECONDS]    builds with clang and runs it on a corpus
//                                seeded from scenarios/

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "scenario/scenario_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    // a path inside the tree, so that relative files resolve and are checked
    ppfc::app::load_scenario_string(text, PPFC_SOURCE_DIR "/scenarios/fuzz_case.yaml");
  } catch (const ppfc::app::ScenarioError&) {
    // refused with a message: the expected outcome for garbage
  } catch (...) {
    std::abort();  // any other escape is a bug
  }
  return 0;
}
