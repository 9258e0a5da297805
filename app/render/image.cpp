#include "render/image.hpp"

#include <png.h>

#include <algorithm>
#include <cstdio>

#include "ppfc/error.hpp"

namespace ppfc::app {

namespace fs = std::filesystem;

// a turbo-like map from blue (x = 0) through green to red (x = 1)
std::array<float, 3> colour(double x) {
  static const float anchors[5][3] = {{0.19f, 0.28f, 0.85f},
                                      {0.10f, 0.75f, 0.90f},
                                      {0.30f, 0.85f, 0.30f},
                                      {0.98f, 0.80f, 0.10f},
                                      {0.85f, 0.12f, 0.10f}};
  x = std::clamp(x, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(x));
  const float f = static_cast<float>(x - i);
  return {anchors[i][0] + f * (anchors[i + 1][0] - anchors[i][0]),
          anchors[i][1] + f * (anchors[i + 1][1] - anchors[i][1]),
          anchors[i][2] + f * (anchors[i + 1][2] - anchors[i][2])};
}

void write_png(const fs::path& file, const std::vector<unsigned char>& rgb, int w, int h) {
  const fs::path tmp = file.string() + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw Error("cannot write " + tmp.string());
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    throw Error("libpng failed writing " + tmp.string());
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, w, h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  // OpenGL rows run bottom-up
  for (int y = h - 1; y >= 0; --y) {
    png_write_row(png, const_cast<png_bytep>(&rgb[static_cast<std::size_t>(y) * w * 3]));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
  fs::rename(tmp, file);
}

OsMesa::OsMesa(int w, int h) : buffer_(static_cast<std::size_t>(w) * h * 4) {
  ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx_) throw Error("OSMesa: cannot create a context (is libosmesa6 installed?)");
  if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, w, h)) {
    OSMesaDestroyContext(ctx_);
    throw Error("OSMesa: cannot make the context current");
  }
}

OsMesa::~OsMesa() { OSMesaDestroyContext(ctx_); }

}  // namespace ppfc::app
