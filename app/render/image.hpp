#pragma once

// What a picture needs besides MuJoCo's renderer: a colour map, a PNG
// writer, and an off-screen OpenGL context (OSMesa: no display, no GPU).

#include <GL/osmesa.h>

#include <array>
#include <filesystem>
#include <vector>

namespace ppfc::app {

// a turbo-like map from blue (x = 0) through green to red (x = 1)
std::array<float, 3> colour(double x);

// w x h RGB pixels, rows bottom-up as OpenGL reads them, written atomically
void write_png(const std::filesystem::path& file, const std::vector<unsigned char>& rgb, int w,
               int h);

// an OSMesa context with its own framebuffer, current while it lives
class OsMesa {
 public:
  OsMesa(int w, int h);
  ~OsMesa();
  OsMesa(const OsMesa&) = delete;
  OsMesa& operator=(const OsMesa&) = delete;

 private:
  OSMesaContext ctx_ = nullptr;
  std::vector<unsigned char> buffer_;
};

}  // namespace ppfc::app
