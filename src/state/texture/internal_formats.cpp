#include "state/texture/internal_formats.hpp"

#include <algorithm>
#include <cmath>

#include <GL/glext.h>

namespace softgl::state {

namespace {

using raster::TexBaseFormat;

InternalFormat alpha(uint8_t a) {
  return {TexBaseFormat::Alpha, GL_ALPHA, 0, 0, 0, a, 0, 0, 0};
}
InternalFormat luminance(uint8_t l) {
  return {TexBaseFormat::Luminance, GL_LUMINANCE, 0, 0, 0, 0, l, 0, 0};
}
InternalFormat luminanceAlpha(uint8_t l, uint8_t a) {
  return {TexBaseFormat::LuminanceAlpha, GL_LUMINANCE_ALPHA, 0, 0, 0, a, l, 0, 0};
}
InternalFormat intensity(uint8_t i) {
  return {TexBaseFormat::Intensity, GL_INTENSITY, 0, 0, 0, 0, 0, i, 0};
}
InternalFormat rgb(uint8_t r, uint8_t g, uint8_t b) {
  return {TexBaseFormat::RGB, GL_RGB, r, g, b, 0, 0, 0, 0};
}
InternalFormat rgba(uint8_t r, uint8_t g, uint8_t b, uint8_t a) {
  return {TexBaseFormat::RGBA, GL_RGBA, r, g, b, a, 0, 0, 0};
}
InternalFormat depth(uint8_t d) {
  return {TexBaseFormat::Depth, GL_DEPTH_COMPONENT, 0, 0, 0, 0, 0, 0, d};
}

// c in [0,1] kept with `bits` bits, back on the 8-bit scale.
// The products are formed in double: in float, c * 255 can round onto a half
// level (float(5/6) * 255 = 212.49999 becomes 212.5) and then away from the
// nearest level.
uint8_t quantize(float c, int bits) {
  const double v = std::clamp(c == c ? double{c} : 0.0, 0.0, 1.0);
  if (bits >= 8 || bits <= 0) return static_cast<uint8_t>(std::lround(v * 255.0));
  const double m = static_cast<double>((1 << bits) - 1);
  const double q = std::nearbyint(v * m);
  return static_cast<uint8_t>(std::lround(q * 255.0 / m));
}

}  // namespace

// Sizes above 8 bits are stored in 8 (and reported as 8): the store is RGBA8.
std::optional<InternalFormat> internalFormatOf(GLenum f) {
  switch (f) {
    case GL_ALPHA:
    case GL_ALPHA8:
    case GL_ALPHA12:
    case GL_ALPHA16:
    case GL_COMPRESSED_ALPHA:
    case GL_ALPHA4:  // no 4-bit alpha store (as Mesa)
      return alpha(8);
    case 1:
    case GL_LUMINANCE:
    case GL_LUMINANCE8:
    case GL_LUMINANCE12:
    case GL_LUMINANCE16:
    case GL_COMPRESSED_LUMINANCE:
    case GL_LUMINANCE4:  // no 4-bit luminance store (as Mesa)
      return luminance(8);
    case 2:
    case GL_LUMINANCE_ALPHA:
    case GL_LUMINANCE8_ALPHA8:
    case GL_LUMINANCE12_ALPHA12:
    case GL_LUMINANCE16_ALPHA16:
    case GL_COMPRESSED_LUMINANCE_ALPHA:
      return luminanceAlpha(8, 8);
    case GL_LUMINANCE4_ALPHA4:
      return luminanceAlpha(4, 4);
    case GL_LUMINANCE6_ALPHA2:  // stored as LUMINANCE8_ALPHA8 (as Mesa)
      return luminanceAlpha(8, 8);
    case GL_LUMINANCE12_ALPHA4:
      return luminanceAlpha(8, 4);
    case GL_INTENSITY:
    case GL_INTENSITY8:
    case GL_INTENSITY12:
    case GL_INTENSITY16:
    case GL_COMPRESSED_INTENSITY:
    case GL_INTENSITY4:  // no 4-bit intensity store (as Mesa)
      return intensity(8);
    case 3:
    case GL_RGB:
    case GL_RGB8:
    case GL_RGB10:
    case GL_RGB12:
    case GL_RGB16:
    case GL_COMPRESSED_RGB:
      return rgb(8, 8, 8);
    case GL_R3_G3_B2:
      return rgb(3, 3, 2);
    case GL_RGB4:
      return rgb(4, 4, 4);
    case GL_RGB5:
      return rgb(5, 5, 5);
    case 4:
    case GL_RGBA:
    case GL_RGBA8:
    case GL_RGBA12:
    case GL_RGBA16:
    case GL_COMPRESSED_RGBA:
      return rgba(8, 8, 8, 8);
    case GL_RGBA2:  // stored as RGBA4 (as Mesa)
    case GL_RGBA4:
      return rgba(4, 4, 4, 4);
    case GL_RGB5_A1:
      return rgba(5, 5, 5, 1);
    case GL_RGB10_A2:
      return rgba(8, 8, 8, 2);
    case GL_DEPTH_COMPONENT:
    case GL_DEPTH_COMPONENT24:
      return depth(24);
    case GL_DEPTH_COMPONENT16:
      return depth(16);
    case GL_DEPTH_COMPONENT32:
      return depth(32);
    default:
      return std::nullopt;
  }
}

void storeTexels(const InternalFormat& f, const float* in, std::size_t count, uint8_t* out) {
  for (std::size_t i = 0; i < count; ++i, in += 4, out += 4) {
    switch (f.base) {
      case TexBaseFormat::Alpha:
        out[0] = out[1] = out[2] = 0;
        out[3] = quantize(in[3], f.alpha);
        break;
      case TexBaseFormat::Luminance:
        out[0] = out[1] = out[2] = quantize(in[0], f.luminance);
        out[3] = 255;
        break;
      case TexBaseFormat::LuminanceAlpha:
        out[0] = out[1] = out[2] = quantize(in[0], f.luminance);
        out[3] = quantize(in[3], f.alpha);
        break;
      case TexBaseFormat::Intensity:
        out[0] = out[1] = out[2] = out[3] = quantize(in[0], f.intensity);
        break;
      case TexBaseFormat::RGB:
        out[0] = quantize(in[0], f.red);
        out[1] = quantize(in[1], f.green);
        out[2] = quantize(in[2], f.blue);
        out[3] = 255;
        break;
      case TexBaseFormat::RGBA:
      case TexBaseFormat::Depth:
        out[0] = quantize(in[0], f.red);
        out[1] = quantize(in[1], f.green);
        out[2] = quantize(in[2], f.blue);
        out[3] = quantize(in[3], f.alpha);
        break;
    }
  }
}

void loadTexels(const InternalFormat& f, const uint8_t* t, std::size_t count, double* out) {
  for (std::size_t i = 0; i < count; ++i, t += 4, out += 4) {
    const double r = t[0] / 255.0, g = t[1] / 255.0, b = t[2] / 255.0, a = t[3] / 255.0;
    switch (f.base) {
      case TexBaseFormat::Alpha:
        out[0] = out[1] = out[2] = 0;
        out[3] = a;
        break;
      case TexBaseFormat::Luminance:
      case TexBaseFormat::Intensity:
        out[0] = r;
        out[1] = out[2] = 0;
        out[3] = 1;
        break;
      case TexBaseFormat::LuminanceAlpha:
        out[0] = r;
        out[1] = out[2] = 0;
        out[3] = a;
        break;
      case TexBaseFormat::RGB:
        out[0] = r;
        out[1] = g;
        out[2] = b;
        out[3] = 1;
        break;
      case TexBaseFormat::RGBA:
      case TexBaseFormat::Depth:
        out[0] = r;
        out[1] = g;
        out[2] = b;
        out[3] = a;
        break;
    }
  }
}

}  // namespace softgl::state
