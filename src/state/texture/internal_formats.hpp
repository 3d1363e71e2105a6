#pragma once
// Texture internal formats (GL 1.5 tables 3.15-3.16, GL 1.4 depth formats):
// the base format and the bits each component keeps in our store. Every
// component is held in 8 bits (depth in a float); a sized format with fewer
// bits is quantized to them first, as Mesa's drivers store it.
#include <cstdint>
#include <optional>

#include "raster/texture_plan.hpp"
#include "state/core/gl_types.hpp"

namespace softgl::state {

struct InternalFormat {
  raster::TexBaseFormat base = raster::TexBaseFormat::RGBA;
  GLenum baseEnum = GL_RGBA;  // GL_ALPHA, GL_LUMINANCE, ..., GL_DEPTH_COMPONENT
  // Bits reported by glGetTexLevelParameter (GL_TEXTURE_RED_SIZE ...) and kept.
  uint8_t red = 0, green = 0, blue = 0, alpha = 0, luminance = 0, intensity = 0, depth = 0;
};

std::optional<InternalFormat> internalFormatOf(GLenum internalFormat);

// Converts unpacked RGBA (after pixel transfer) to stored texels: picks the
// components of the base format (table 3.15), clamps to [0,1], quantizes to
// the format's bits and expands to the sampler's convention (texture_image.hpp).
void storeTexels(const InternalFormat& f, const float* rgba, std::size_t count, uint8_t* out);
// The inverse for glGetTexImage: GL 1.5 table 6.1 (L -> (L,0,0,1), I -> (I,0,0,1), ...).
// Doubles, so that a stored byte b reaches the 32-bit types as exactly b / 255.
void loadTexels(const InternalFormat& f, const uint8_t* texels, std::size_t count, double* rgba);

}  // namespace softgl::state
