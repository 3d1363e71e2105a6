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

// The colour buffers a draw or a clear goes to (GL 1.5 §4.2.1), as a bitmask.
enum DrawBuffers : uint8_t {
  kDrawNone = 0,
  kDrawFront = 1,
  kDrawBack = 2,
  kDrawFrontAndBack = kDrawFront | kDrawBack,
};

struct Framebuffer {
  ColorBuffer color;  // the front (left) colour buffer
  // The back (left) colour buffer of a double-buffered drawable; base is null
  // when single-buffered. The platform may point it at its own memory; with
  // `ownBack` resizeAncillary() allocates it here, in color's format and size.
  ColorBuffer back;
  bool ownBack = false;
  // glReadBuffer's choice (GL_BACK*), kept here by the state layer so every
  // reader (glReadPixels, glCopyPixels, glAccum) follows it.
  bool readBack = false;
  DepthBuffer depth;
  StencilBuffer stencil;
  AccumBuffer accum;
  int width() const { return color.width; }
  int height() const { return color.height; }
  bool doubleBuffered() const { return ownBack || back.base != nullptr; }
  // The buffer glReadBuffer selects: the back one if asked and present.
  const ColorBuffer& readBuffer(bool fromBack) const {
    return fromBack && back.base != nullptr ? back : color;
  }
  const ColorBuffer& readBuffer() const { return readBuffer(readBack); }
  // (Re)allocate depth/stencil/accum (and an owned back buffer) to the colour
  // buffer's size, keeping bits. Returns false if the allocation would exceed
  // the memory bound.
  bool resizeAncillary();

 private:
  std::vector<uint8_t> backStore_;  // the back buffer's memory when ownBack
};

}  // namespace softgl::raster
