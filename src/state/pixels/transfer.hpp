#pragma once
// glPixelTransfer, glPixelMap, glGetPixelMap and glPixelZoom (GL 1.5 §3.6.3,
// §3.6.5, §6.1.3): the state raster::PixelTransfer applies.
#include <cstdint>
#include <optional>
#include <vector>

#include "state/core/context.hpp"

namespace softgl::state {

void pixelTransferf(Context& ctx, GLenum pname, GLfloat param);
void pixelTransferi(Context& ctx, GLenum pname, GLint param);
void pixelZoom(Context& ctx, GLfloat xfactor, GLfloat yfactor);

// The values a glPixelMap call passes, copied at call time (at most
// GL_MAX_PIXEL_MAP_TABLE; none for a size the command rejects).
template <typename T>
std::vector<T> pixelMapValues(GLsizei mapsize, const T* values) {
  if (!values || mapsize < 1 || mapsize > raster::kMaxPixelMapTable) return {};
  return std::vector<T>(values, values + mapsize);
}
void pixelMapfv(Context& ctx, GLenum map, GLsizei mapsize, const std::vector<GLfloat>& values);
void pixelMapuiv(Context& ctx, GLenum map, GLsizei mapsize, const std::vector<GLuint>& values);
void pixelMapusv(Context& ctx, GLenum map, GLsizei mapsize, const std::vector<GLushort>& values);
void getPixelMapfv(Context& ctx, GLenum map, GLfloat* values);
void getPixelMapuiv(Context& ctx, GLenum map, GLuint* values);
void getPixelMapusv(Context& ctx, GLenum map, GLushort* values);

// The scale or bias pname names (RED_SCALE .. DEPTH_BIAS), or null.
const float* transferScalar(const raster::PixelTransfer& t, GLenum pname);

}  // namespace softgl::state
