// libFuzzer target for G-code files (toolpath/gcode.hpp): parse_gcode reads a
// slicer's moves, arcs, modes and layers, or refuses a command that would
// change the path with its line and column.
//   scripts/fuzz.sh    (the corpus: scenarios/gcode/)

#include <string>

#include "fuzz_support.hpp"
#include "toolpath/gcode.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  return ppfc::fuzz::loads_or_refuses(
      [&] { ppfc::app::parse_gcode(text, PPFC_SOURCE_DIR "/scenarios/gcode/fuzz_case.gcode"); });
}
