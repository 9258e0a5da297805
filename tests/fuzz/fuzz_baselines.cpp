// libFuzzer target for the regression gate's baselines file
// (check/baselines.hpp): read_baselines reads the entries, their scenario
// files and overlays, and their metrics.
//   scripts/fuzz.sh    (the corpus: scenarios/regression/baselines.yaml)

#include "check/baselines.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file =
      ppfc::fuzz::write_case("scenarios/regression/fuzz_case.yaml", data, size);
  return ppfc::fuzz::loads_or_refuses([&] { ppfc::app::read_baselines(file); });
}
