// Which (OSMesa format, GL type) pairs a buffer may have, and the memory
// layout each one means. Mesa's OSMesa is the reference: like it, a GL_FLOAT
// buffer is always stored R,G,B,A whatever the 4-channel format says.
// Mesa's 16-bit (GL_UNSIGNED_SHORT) and 3-channel float buffers have no
// raster format here and are refused.
#include "platform/osmesa_context.hpp"

namespace softgl::platform {

using raster::ColorFormat;

bool isSupportedFormat(GLenum format) {
  switch (format) {
    case OSMESA_RGBA:
    case OSMESA_BGRA:
    case OSMESA_ARGB:
    case OSMESA_RGB:
    case OSMESA_BGR:
    case OSMESA_RGB_565:
      return true;
    default:
      return false;
  }
}

std::optional<BufferLayout> colorFormatFor(GLenum format, GLenum type) {
  if (type == GL_UNSIGNED_BYTE) {
    switch (format) {
      case OSMESA_RGBA:
        return BufferLayout{ColorFormat::RGBA8, 4};
      case OSMESA_BGRA:
        return BufferLayout{ColorFormat::BGRA8, 4};
      case OSMESA_ARGB:
        return BufferLayout{ColorFormat::ARGB8, 4};
      case OSMESA_RGB:
        return BufferLayout{ColorFormat::RGB8, 3};
      case OSMESA_BGR:
        return BufferLayout{ColorFormat::BGR8, 3};
      default:
        return std::nullopt;
    }
  }
  if (type == GL_UNSIGNED_SHORT_5_6_5 && format == OSMESA_RGB_565)
    return BufferLayout{ColorFormat::RGB565, 2};
  if (type == GL_FLOAT && (format == OSMESA_RGBA || format == OSMESA_BGRA || format == OSMESA_ARGB))
    return BufferLayout{ColorFormat::RGBA32F, 16};
  return std::nullopt;
}

}  // namespace softgl::platform
