// libFuzzer target for preset files: an overlay (--overlay, compare's
// controller files, budget's --preset) laid over the nominal scenario and
// checked as a run checks it, and the same file read as budget's preset
// (its sections as error sources).
//   scripts/fuzz.sh    (the corpus: scenarios/realism/, scenarios/tuned/)

#include "budget/budget.hpp"
#include "fuzz_support.hpp"
#include "scenario/overlay.hpp"
#include "scenario/scenario_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const ppfc::app::Scenario nominal =
      ppfc::app::load_scenario((ppfc::fuzz::mirror() / "scenarios/nominal.yaml").string());
  const std::string file = ppfc::fuzz::write_case("scenarios/realism/fuzz_case.yaml", data, size);
  ppfc::fuzz::loads_or_refuses([&] {
    ppfc::app::Scenario s = nominal;
    ppfc::app::apply_overlay(s, file);
    ppfc::app::validate_scenario(s, file);
  });
  return ppfc::fuzz::loads_or_refuses([&] { ppfc::app::budget_sources(file); });
}
