#pragma once
// The buffers fragments land in. The colour buffer is memory the platform
// layer owns (the OSMesa user's buffer, or a GLX back buffer); depth and
// stencil are owned here, sized to the drawable.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace softgl::raster {

enum class ColorFormat : uint8_t { RGBA8, BGRA8, ARGB8, RGB8, BGR8, RGB565, RGBA32F };

struct ColorBuffer {
  void* base = nullptr;  // first byte of row 0 as the user's memory lays it out
  int width = 0, height = 0;
  std::ptrdiff_t rowBytes = 0;  // stride between stored rows
  bool yUp = true;              // true: stored row 0 is window row 0 (GL's bottom row)
  ColorFormat format = ColorFormat::RGBA8;
  bool clampFloat = true;  // OSMesaColorClamp for RGBA32F buffers

  int redBits() const;  // per-channel bits, for glGet(GL_RED_BITS...)
  int greenBits() const;
  int blueBits() const;
  int alphaBits() const;
};

// Depth values are stored as unsigned integers of `bits` bits (16, 24 or 32).
struct DepthBuffer {
  int bits = 0;  // 0: no depth buffer
  std::vector<uint32_t> values;
  uint32_t maxValue() const { return bits >= 32 ? 0xFFFFFFFFu : ((1u << bits) - 1u); }
};

struct StencilBuffer {
  int bits = 0;  // 0 or 8
  std::vector<uint8_t> values;
};

struct AccumBuffer {
  int bits = 0;  // per channel as requested; stored as float RGBA
  std::vector<float> values;
};

struct Framebuffer {
  ColorBuffer color;
  DepthBuffer depth;
  StencilBuffer stencil;
  AccumBuffer accum;
  int width() const { return color.width; }
  int height() const { return color.height; }
  // (Re)allocate depth/stencil/accum to the colour buffer's size, keeping bits.
  // Returns false if the allocation would exceed the memory bound.
  bool resizeAncillary();
};

}  // namespace softgl::raster
