// Reading back rendered figures in tests: PNG pixels and the first bytes of a file.
#pragma once

#include <cairo/cairo.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <ios>
#include <memory>
#include <string>

#include "core/types.hpp"

namespace firetrack::test {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;

// The PNG at `path` as an image surface; check cairo_surface_status() before use.
inline Surface LoadPng(const std::filesystem::path& path) {
  return Surface(cairo_image_surface_create_from_png(path.c_str()));
}

struct Rgb {
  int r, g, b;
};

// The colour of the pixel containing image position `px` (opaque images only).
inline Rgb PixelAt(cairo_surface_t* image, const core::Vec2& px) {
  const int x = static_cast<int>(std::floor(px.x()));
  const int y = static_cast<int>(std::floor(px.y()));
  cairo_surface_flush(image);
  const unsigned char* data = cairo_image_surface_get_data(image);
  const int stride = cairo_image_surface_get_stride(image);
  const std::uint32_t argb = reinterpret_cast<const std::uint32_t*>(data + y * stride)[x];
  return {static_cast<int>((argb >> 16) & 0xff), static_cast<int>((argb >> 8) & 0xff),
          static_cast<int>(argb & 0xff)};
}

// The first `n` bytes of `path` (fewer if the file is shorter).
inline std::string Head(const std::filesystem::path& path, std::size_t n) {
  std::ifstream in(path, std::ios::binary);
  std::string s(n, '\0');
  in.read(s.data(), static_cast<std::streamsize>(n));
  s.resize(static_cast<std::size_t>(in.gcount()));
  return s;
}

}  // namespace firetrack::test
