#pragma once

// What the libFuzzer targets share: an input either loads or is refused with
// one ppfc::Error (ScenarioError for the YAML files); anything else (another
// exception, a crash, a sanitizer report, a hang, memory without bound) is a
// finding.
//
// The loaders of files (sweep, tune, baselines, presets, meshes) read a path,
// and resolve the files it names against its folder. Each input is written
// to a file in a copy of the source tree's layout of the fuzzer's own
// (<tmp>/ppfc_fuzz_<pid>: the folders real, the files links to the source
// tree's), in the folder where such files live, so that the relative names
// the corpus holds (../nominal.yaml, raster.yaml) resolve and are checked,
// and nothing is ever written into the source tree.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "ppfc/error.hpp"

namespace ppfc::fuzz {

namespace fs = std::filesystem;

// <tmp>/ppfc_fuzz_<pid>, with scenarios/ mirrored two levels deep and
// assets/, scenes/ linked (made on the first call)
inline const fs::path& mirror() {
  static const fs::path root = [] {
    const fs::path source = PPFC_SOURCE_DIR;
    const fs::path r = fs::temp_directory_path() / ("ppfc_fuzz_" + std::to_string(::getpid()));
    fs::remove_all(r);
    fs::create_directories(r);
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(fs::temp_directory_path() / ("ppfc_fuzz_" + std::to_string(::getpid())), ec);
    });
    for (const char* linked : {"assets", "scenes"})
      fs::create_directory_symlink(source / linked, r / linked);
    fs::create_directories(r / "scenarios");
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(source / "scenarios")) {
      const fs::path to = r / fs::relative(e.path(), source);
      if (e.is_directory()) {
        fs::create_directories(to);
      } else {
        fs::create_symlink(e.path(), to);
      }
    }
    return r;
  }();
  return root;
}

// the input as the file `relative` of the mirror (e.g. "scenarios/sweeps/fuzz_case.yaml")
inline std::string write_case(const std::string& relative, const std::uint8_t* data,
                              std::size_t size) {
  const fs::path file = mirror() / relative;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return file.string();
}

// f() loads or refuses with a ppfc::Error; any other escape aborts (a finding)
template <class F>
int loads_or_refuses(F&& f) {
  try {
    f();
  } catch (const ppfc::Error&) {
    // refused with a message: the expected outcome for garbage
  } catch (...) {
    std::abort();
  }
  return 0;
}

}  // namespace ppfc::fuzz
