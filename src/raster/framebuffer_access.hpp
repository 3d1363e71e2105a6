#pragma once
// Single-pixel access to a Framebuffer for the paths that are not span loops:
// glReadPixels, glClear of odd formats, tests.
//
// Addressing: (x, y) are window coordinates, y = 0 the bottom row. The colour
// buffer row is y when ColorBuffer::yUp, else height-1-y. Depth, stencil and
// accumulation buffers are always stored bottom row first, index y*width + x
// (accumulation: 4 floats RGBA per pixel).
#include <array>
#include <cstdint>

#include "raster/framebuffer.hpp"

namespace softgl::raster {

inline uint8_t* pixelRow(const ColorBuffer& cb, int y) {
  const int row = cb.yUp ? y : cb.height - 1 - y;
  return static_cast<uint8_t*>(cb.base) + static_cast<std::ptrdiff_t>(row) * cb.rowBytes;
}

// Colour as floats RGBA; channels the format lacks read as 1 (alpha). The
// Framebuffer form reads the buffer glReadBuffer selected (fb.readBuffer()).
std::array<float, 4> readColor(const ColorBuffer& cb, int x, int y);
std::array<float, 4> readColor(const Framebuffer& fb, int x, int y);
// Stores colour c (rounded to nearest for fixed-point formats) into the
// channels whose mask entry is true. The Framebuffer form writes the front
// buffer.
void writeColor(const ColorBuffer& cb, int x, int y, const std::array<float, 4>& c,
                const std::array<bool, 4>& mask = {true, true, true, true});
void writeColor(Framebuffer& fb, int x, int y, const std::array<float, 4>& c,
                const std::array<bool, 4>& mask = {true, true, true, true});

// Depth as the stored integer and as a float in [0,1]. 0 if there is no
// depth buffer.
uint32_t readDepthRaw(const Framebuffer& fb, int x, int y);
float readDepth(const Framebuffer& fb, int x, int y);
// Window z clamped to [0,1] (NaN to 0), to the depth buffer's integer, rounded.
inline uint32_t quantizeDepth(double z, uint32_t maxValue) {
  const double c = z > 0.0 ? (z < 1.0 ? z : 1.0) : 0.0;
  return static_cast<uint32_t>(c * static_cast<double>(maxValue) + 0.5);
}

}  // namespace softgl::raster
