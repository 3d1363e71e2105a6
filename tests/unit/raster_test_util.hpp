#pragma once
// Small helpers for the raster unit tests: an owned colour buffer, vertices.
#include <cstdint>
#include <cstring>
#include <vector>

#include "raster/framebuffer.hpp"
#include "raster/vertex.hpp"

namespace softgl::raster::test {

// A framebuffer whose colour memory the test owns, with optional row padding.
struct TestFramebuffer {
  std::vector<uint8_t> memory;
  Framebuffer fb;
  TestFramebuffer(int w, int h, ColorFormat f = ColorFormat::RGBA8, int depthBits = 0,
                  bool yUp = true, int padBytes = 0, uint8_t fill = 0) {
    const int bpp = f == ColorFormat::RGBA32F                            ? 16
                    : f == ColorFormat::RGB565                           ? 2
                    : (f == ColorFormat::RGB8 || f == ColorFormat::BGR8) ? 3
                                                                         : 4;
    const std::ptrdiff_t row = static_cast<std::ptrdiff_t>(w) * bpp + padBytes;
    memory.assign(static_cast<std::size_t>(row * h), fill);
    fb.color = {memory.data(), w, h, row, yUp, f, true};
    fb.depth.bits = depthBits;
    fb.resizeAncillary();
  }
};

inline Vertex vert(float x, float y, float z = 0.5f, float r = 1, float g = 1, float b = 1,
                   float a = 1) {
  Vertex v;
  v.x = x;
  v.y = y;
  v.z = z;
  v.v[kColorR] = r;
  v.v[kColorG] = g;
  v.v[kColorB] = b;
  v.v[kColorA] = a;
  return v;
}

}  // namespace softgl::raster::test
