// Channel sizes of the colour formats and the ancillary buffer allocation.
#include <limits>
#include <new>
#include <stdexcept>

#include "raster/framebuffer.hpp"

#include "raster/color_format.hpp"

namespace softgl::raster {
namespace {

// Largest drawable the ancillary buffers are allocated for: 16384 x 16384.
constexpr std::size_t kMaxPixels = std::size_t{16384} * 16384;

struct ChannelBits {
  int r, g, b, a;
};

ChannelBits channelBits(ColorFormat f) {
  switch (f) {
    case ColorFormat::RGBA8:
    case ColorFormat::BGRA8:
    case ColorFormat::ARGB8:
      return {8, 8, 8, 8};
    case ColorFormat::RGB8:
    case ColorFormat::BGR8:
      return {8, 8, 8, 0};
    case ColorFormat::RGB565:
      return {5, 6, 5, 0};
    case ColorFormat::RGBA32F:
      return {32, 32, 32, 32};
  }
  return {0, 0, 0, 0};
}

template <class T>
bool resizeTo(std::vector<T>& v, int bits, std::size_t count) {
  if (bits <= 0) {
    std::vector<T>().swap(v);  // no buffer: give the memory back
    return true;
  }
  v.assign(count, T{});
  return true;
}

}  // namespace

int ColorBuffer::redBits() const {
  return channelBits(format).r;
}
int ColorBuffer::greenBits() const {
  return channelBits(format).g;
}
int ColorBuffer::blueBits() const {
  return channelBits(format).b;
}
int ColorBuffer::alphaBits() const {
  return channelBits(format).a;
}

bool Framebuffer::resizeAncillary() {
  if (color.width < 0 || color.height < 0) return false;
  const auto w = static_cast<std::size_t>(color.width);
  const auto h = static_cast<std::size_t>(color.height);
  if (h != 0 && w > kMaxPixels / h) return false;
  const std::size_t pixels = w * h;
  try {
    resizeTo(depth.values, depth.bits, pixels);
    resizeTo(stencil.values, stencil.bits, pixels);
    resizeTo(accum.values, accum.bits, pixels * 4);
    if (ownBack) {
      const auto bpp = static_cast<std::size_t>(bytesPerPixel(color.format));
      backStore_.assign(pixels * bpp, 0);
      back = color;
      back.base = pixels ? backStore_.data() : nullptr;
      back.rowBytes = static_cast<std::ptrdiff_t>(w * bpp);
      back.yUp = color.yUp;  // same row order: a swap copies row for row
    }
  } catch (const std::bad_alloc&) {
    return false;
  } catch (const std::length_error&) {
    return false;
  }
  return true;
}

}  // namespace softgl::raster
