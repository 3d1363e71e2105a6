#include "state/pixels/formats.hpp"

namespace softgl::state {

using raster::PixelFormat;
using raster::PixelType;

std::optional<PixelFormat> pixelFormatOf(GLenum format) {
  switch (format) {
    case GL_RED:
      return PixelFormat::Red;
    case GL_GREEN:
      return PixelFormat::Green;
    case GL_BLUE:
      return PixelFormat::Blue;
    case GL_ALPHA:
      return PixelFormat::Alpha;
    case GL_RGB:
      return PixelFormat::RGB;
    case GL_RGBA:
      return PixelFormat::RGBA;
    case GL_BGR:
      return PixelFormat::BGR;
    case GL_BGRA:
      return PixelFormat::BGRA;
    case GL_LUMINANCE:
      return PixelFormat::Luminance;
    case GL_LUMINANCE_ALPHA:
      return PixelFormat::LuminanceAlpha;
    case GL_DEPTH_COMPONENT:
      return PixelFormat::Depth;
    case GL_STENCIL_INDEX:
      return PixelFormat::Stencil;
    default:
      return std::nullopt;
  }
}

std::optional<PixelType> pixelTypeOf(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
      return PixelType::UByte;
    case GL_BYTE:
      return PixelType::Byte;
    case GL_UNSIGNED_SHORT:
      return PixelType::UShort;
    case GL_SHORT:
      return PixelType::Short;
    case GL_UNSIGNED_INT:
      return PixelType::UInt;
    case GL_INT:
      return PixelType::Int;
    case GL_FLOAT:
      return PixelType::Float;
    case GL_UNSIGNED_BYTE_3_3_2:
      return PixelType::UByte332;
    case GL_UNSIGNED_BYTE_2_3_3_REV:
      return PixelType::UByte233Rev;
    case GL_UNSIGNED_SHORT_5_6_5:
      return PixelType::UShort565;
    case GL_UNSIGNED_SHORT_5_6_5_REV:
      return PixelType::UShort565Rev;
    case GL_UNSIGNED_SHORT_4_4_4_4:
      return PixelType::UShort4444;
    case GL_UNSIGNED_SHORT_4_4_4_4_REV:
      return PixelType::UShort4444Rev;
    case GL_UNSIGNED_SHORT_5_5_5_1:
      return PixelType::UShort5551;
    case GL_UNSIGNED_SHORT_1_5_5_5_REV:
      return PixelType::UShort1555Rev;
    case GL_UNSIGNED_INT_8_8_8_8:
      return PixelType::UInt8888;
    case GL_UNSIGNED_INT_8_8_8_8_REV:
      return PixelType::UInt8888Rev;
    case GL_UNSIGNED_INT_10_10_10_2:
      return PixelType::UInt1010102;
    case GL_UNSIGNED_INT_2_10_10_10_REV:
      return PixelType::UInt2101010Rev;
    default:
      return std::nullopt;
  }
}

}  // namespace softgl::state
