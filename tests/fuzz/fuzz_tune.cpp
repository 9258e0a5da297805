// libFuzzer target for tune files (tune/tune_spec.hpp): load_tune reads the
// file and checks its scenarios, parameters, objective and limits.
//   scripts/fuzz.sh    (the corpus: scenarios/tune/)

#include "fuzz_support.hpp"
#include "tune/tune_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = ppfc::fuzz::write_case("scenarios/tune/fuzz_case.yaml", data, size);
  return ppfc::fuzz::loads_or_refuses([&] { ppfc::app::load_tune(file); });
}
