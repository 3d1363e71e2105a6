#include "state/pixels/transfer.hpp"

#include <cmath>
#include <limits>

#include "state/core/gl_checks.hpp"

namespace softgl::state {

namespace {

using raster::PixelMapId;

std::optional<PixelMapId> mapOf(GLenum map) {
  if (map < GL_PIXEL_MAP_I_TO_I || map > GL_PIXEL_MAP_A_TO_A) return std::nullopt;
  return static_cast<PixelMapId>(map - GL_PIXEL_MAP_I_TO_I);
}

bool isIndexMap(PixelMapId id) {
  return id == PixelMapId::IToI || id == PixelMapId::SToS;
}

// Maps indexed by an index (I_TO_*, S_TO_S) need a power-of-two size, as
// the lookup masks the index (GL 1.5 §3.6.3).
bool indexedByIndex(PixelMapId id) {
  return id <= PixelMapId::IToA;
}

}  // namespace

const float* transferScalar(const raster::PixelTransfer& t, GLenum pname) {
  switch (pname) {
    case GL_RED_SCALE:
      return &t.scale[0];
    case GL_GREEN_SCALE:
      return &t.scale[1];
    case GL_BLUE_SCALE:
      return &t.scale[2];
    case GL_ALPHA_SCALE:
      return &t.scale[3];
    case GL_RED_BIAS:
      return &t.bias[0];
    case GL_GREEN_BIAS:
      return &t.bias[1];
    case GL_BLUE_BIAS:
      return &t.bias[2];
    case GL_ALPHA_BIAS:
      return &t.bias[3];
    case GL_DEPTH_SCALE:
      return &t.depthScale;
    case GL_DEPTH_BIAS:
      return &t.depthBias;
    default:
      return nullptr;
  }
}

namespace {

// GL 1.5 §2.3.1-style rounding of a float to an integer parameter; NaN and
// out-of-range values saturate.
GLint roundToInt(double v) {
  if (std::isnan(v)) return 0;
  constexpr double kMax = static_cast<double>(std::numeric_limits<GLint>::max());
  constexpr double kMin = static_cast<double>(std::numeric_limits<GLint>::min());
  return static_cast<GLint>(std::clamp(std::round(v), kMin, kMax));
}

// `f` is the float value, `i` the integer one (the rounded float for
// glPixelTransferf).
void transfer(Context& ctx, GLenum pname, double f, GLint i) {
  if (rejectInsideBeginEnd(ctx)) return;
  raster::PixelTransfer& t = ctx.pixel.transfer;
  if (const float* s = transferScalar(t, pname)) {
    *const_cast<float*>(s) = static_cast<float>(f);  // t is ours to change
    return;
  }
  switch (pname) {
    case GL_MAP_COLOR:
      t.mapColor = f != 0.0;
      return;
    case GL_MAP_STENCIL:
      t.mapStencil = f != 0.0;
      return;
    case GL_INDEX_SHIFT:
      t.indexShift = i;
      return;
    case GL_INDEX_OFFSET:
      t.indexOffset = i;
      return;
    default:
      // Includes the imaging subset's POST_CONVOLUTION_* and
      // POST_COLOR_MATRIX_* pnames: not implemented, not advertised.
      ctx.setError(GL_INVALID_ENUM);
      return;
  }
}

// Stores a map; `convert` turns a value into the float GL keeps.
template <typename T, typename Convert>
void storeMap(Context& ctx, GLenum map, GLsizei mapsize, const std::vector<T>& values,
              Convert convert) {
  if (rejectInsideBeginEnd(ctx)) return;
  // Size before enum, as Mesa orders the checks.
  if (mapsize < 1 || mapsize > raster::kMaxPixelMapTable) return ctx.setError(GL_INVALID_VALUE);
  const std::optional<PixelMapId> id = mapOf(map);
  const bool powerOfTwo = (mapsize & (mapsize - 1)) == 0;
  if (id && indexedByIndex(*id) && !powerOfTwo) return ctx.setError(GL_INVALID_VALUE);
  if (!id) return ctx.setError(GL_INVALID_ENUM);
  if (values.size() != static_cast<std::size_t>(mapsize)) return;  // no client data to read
  std::vector<float>& m = ctx.pixel.transfer.maps[static_cast<std::size_t>(*id)];
  m.resize(static_cast<std::size_t>(mapsize));
  for (std::size_t k = 0; k < m.size(); ++k) m[k] = convert(values[k], isIndexMap(*id));
}

template <typename T, typename Convert>
void readMap(Context& ctx, GLenum map, T* values, Convert convert) {
  if (rejectInsideBeginEnd(ctx)) return;
  const std::optional<PixelMapId> id = mapOf(map);
  if (!id) return ctx.setError(GL_INVALID_ENUM);
  if (!values) return;
  const std::vector<float>& m = ctx.pixel.transfer.map(*id);
  for (std::size_t k = 0; k < m.size(); ++k) values[k] = convert(m[k], isIndexMap(*id));
}

// An index entry as an unsigned integer of the query's width: truncated,
// wrapped like any index (negative entries keep their low bits).
template <typename T>
T indexEntry(float v) {
  if (!std::isfinite(v) || std::fabs(v) >= 2147483648.0f) return 0;
  return static_cast<T>(static_cast<int64_t>(v));
}

// A colour entry in [0,1] as an unsigned normalized integer (table 2.9 inverse).
template <typename T>
T colorEntry(float v) {
  const double max = static_cast<double>(std::numeric_limits<T>::max());
  return static_cast<T>(std::floor(static_cast<double>(v) * max + 0.5));
}

}  // namespace

void pixelTransferf(Context& ctx, GLenum pname, GLfloat param) {
  transfer(ctx, pname, param, roundToInt(param));
}
void pixelTransferi(Context& ctx, GLenum pname, GLint param) {
  transfer(ctx, pname, param, param);
}

void pixelZoom(Context& ctx, GLfloat xfactor, GLfloat yfactor) {
  if (rejectInsideBeginEnd(ctx)) return;
  ctx.pixel.zoomX = xfactor;
  ctx.pixel.zoomY = yfactor;
}

void pixelMapfv(Context& ctx, GLenum map, GLsizei mapsize, const std::vector<GLfloat>& values) {
  storeMap(ctx, map, mapsize, values, [](GLfloat v, bool index) {
    // Colour maps hold [0,1] (NaN as 0); index maps keep the value.
    if (index) return v;
    return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
  });
}
void pixelMapuiv(Context& ctx, GLenum map, GLsizei mapsize, const std::vector<GLuint>& values) {
  storeMap(ctx, map, mapsize, values, [](GLuint v, bool index) {
    return index ? static_cast<float>(v)
                 : static_cast<float>(static_cast<double>(v) / 4294967295.0);
  });
}
void pixelMapusv(Context& ctx, GLenum map, GLsizei mapsize, const std::vector<GLushort>& values) {
  storeMap(ctx, map, mapsize, values, [](GLushort v, bool index) {
    return index ? static_cast<float>(v) : static_cast<float>(static_cast<double>(v) / 65535.0);
  });
}

void getPixelMapfv(Context& ctx, GLenum map, GLfloat* values) {
  readMap(ctx, map, values, [](float v, bool) { return v; });
}
void getPixelMapuiv(Context& ctx, GLenum map, GLuint* values) {
  readMap(ctx, map, values, [](float v, bool index) {
    return index ? indexEntry<GLuint>(v) : colorEntry<GLuint>(v);
  });
}
void getPixelMapusv(Context& ctx, GLenum map, GLushort* values) {
  readMap(ctx, map, values, [](float v, bool index) {
    return index ? indexEntry<GLushort>(v) : colorEntry<GLushort>(v);
  });
}

}  // namespace softgl::state
