#pragma once

// The one rule for relative file names: a name written in a file (a
// scenario's scene, a sweep's base or set:, a tune file's scenarios, a
// baselines entry, an overlay's file keys) resolves against the folder of the
// file that names it; a name given on the command line (base_dir empty)
// resolves against the working directory.

#include <filesystem>
#include <string>

namespace ppfc::app {

// name as an absolute, lexically normal path: itself when absolute, else
// base_dir / name, or the working directory's / name when base_dir is ""
inline std::filesystem::path resolve_path(const std::string& name, const std::string& base_dir) {
  const std::filesystem::path given(name);
  if (given.is_absolute()) return given.lexically_normal();
  const std::filesystem::path base =
      base_dir.empty() ? std::filesystem::current_path() : std::filesystem::path(base_dir);
  return (std::filesystem::absolute(base) / given).lexically_normal();
}

}  // namespace ppfc::app
