#pragma once

// Overlay files: a partial scenario (nested sections, like a scenario file)
// laid over a scenario, as ppfc-sim compare's controllers, ppfc-sim budget's
// presets and ppfc-sim tune's results are written:
//
//   # written by ppfc-sim tune ...
//   controller:
//     k_d: 8.0e+07
//     k_a: 6.0e+05
//
// Each key is applied with apply_override, its origin the file, line and
// column where it is written, so an unknown or malformed key throws the
// usual ScenarioError naming them; then the scenario is validated.

#include <string>
#include <vector>

#include "scenario/scenario.hpp"
#include "yaml/error.hpp"

namespace ppfc::app {

// the whole file; relative file names in it resolve against its folder
void apply_overlay(Scenario& scenario, const std::string& file);

// only the entries under the top-level sections named (calibration,
// rangefinder, ...); a known section the file does not hold changes
// nothing. The rest of the file is checked as if it were applied, so a bad
// key anywhere is refused with its line, and so is a name in sections that
// is no section of the schema (with its line when the file holds it).
void apply_overlay(Scenario& scenario, const std::string& file,
                   const std::vector<std::string>& sections);

// one top-level entry of an overlay file: a section (rangefinder:) or a
// top-level key (seed:), and where it is written
struct OverlayEntry {
  std::string name;
  SourceMark mark;
  bool section = false;
};

// the file's top-level entries in its order, every key in it checked as
// apply_overlay checks it (against the default scenario)
std::vector<OverlayEntry> overlay_entries(const std::string& file);

namespace detail {

// one key of an overlay as apply_override takes it, under its top-level entry
struct OverlayKey {
  std::size_t entry;  // index into OverlayFile::entries
  std::string path;   // "rangefinder.noise_std_mm", or a whole value ("seed", "controller: 5")
  std::string value;  // YAML text
  SourceMark mark;    // of the key
};

struct OverlayFile {
  std::vector<OverlayEntry> entries;
  std::vector<OverlayKey> keys;
  std::string base_dir;  // relative file names resolve against it
};

// the file's keys, each once, in its order; its shape checked, not its keys
OverlayFile read_overlay(const std::string& file);

// which of the file's entries are under the sections named (all when none
// is); a name that is no section of the schema is refused, with its line
// when the file holds it
std::vector<bool> chosen_sections(const OverlayFile& overlay, const std::string& file,
                                  const std::vector<std::string>& sections);

}  // namespace detail

}  // namespace ppfc::app
