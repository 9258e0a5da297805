#include "common/atomic_write.hpp"

#include <filesystem>
#include <fstream>

#include "ppfc/error.hpp"

namespace ppfc::app {

void write_file_atomically(const std::string& file, const std::string& text) {
  const std::string tmp = file + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error("cannot write " + tmp);
    out << text;
    out.flush();
    if (!out) throw Error("writing " + tmp + " failed");
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace ppfc::app
