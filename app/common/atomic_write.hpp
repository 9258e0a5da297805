#pragma once

// Result files are written whole or not at all: the text goes to FILE.tmp,
// which is then renamed over FILE, so a crash never leaves half a file.

#include <string>

namespace ppfc::app {

// throws ppfc::Error naming the file when it cannot be written
void write_file_atomically(const std::string& file, const std::string& text);

}  // namespace ppfc::app
