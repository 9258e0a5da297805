// libFuzzer target for sweep files (scenario/sweep_spec.hpp): load_sweep
// reads the file, its base and overlays, and dry-runs the first trials' draws.
//   scripts/fuzz.sh    (the corpus: scenarios/sweeps/)

#include "fuzz_support.hpp"
#include "scenario/sweep_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = ppfc::fuzz::write_case("scenarios/sweeps/fuzz_case.yaml", data, size);
  return ppfc::fuzz::loads_or_refuses([&] { ppfc::app::load_sweep(file); });
}
