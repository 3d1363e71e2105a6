// The array draws (GL 1.5 §2.8): glArrayElement, glDrawArrays,
// glDrawElements, glDrawRangeElements, executed now or compiled into a list.
// An element is read from its arrays and fed through immediate_input.hpp, in the
// specification's order with the vertex last.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <type_traits>

#include "state/core/gl_checks.hpp"
#include "state/core/int_conversion.hpp"
#include "state/vertex/array_buffers.hpp"
#include "state/vertex/arrays.hpp"
#include "state/vertex/immediate_input.hpp"

namespace softgl::state {

namespace {

// The attributes an element can carry, in the order they are issued.
enum Attr : int {
  kEdge,
  kTex0,
  kColor = kTex0 + kMaxTextureUnits,
  kSecondaryColor,
  kFogCoord,
  kIndex,
  kNormal,
  kVertex,
  kAttrs
};
constexpr uint32_t bit(int a) {
  return 1u << a;
}

const ArrayPointer& arrayOf(const ArrayState& s, int a) {
  switch (a) {
    case kEdge:
      return s.edgeFlag;
    case kColor:
      return s.color;
    case kSecondaryColor:
      return s.secondaryColor;
    case kFogCoord:
      return s.fogCoord;
    case kIndex:
      return s.index;
    case kNormal:
      return s.normal;
    case kVertex:
      return s.vertex;
    default:
      return s.texcoord[static_cast<size_t>(a - kTex0)];
  }
}

// Colours and normals of integer types are normalized (table 2.6); the
// other attributes convert integers as they are.
bool normalizes(int a) {
  return a == kColor || a == kSecondaryColor || a == kNormal;
}

template <typename T>
float component(const unsigned char* p, int i, bool normalized) {
  T v;
  std::memcpy(&v, p + static_cast<size_t>(i) * sizeof(T), sizeof(T));
  if constexpr (std::is_integral_v<T>) {
    if (normalized) return normalizeInt(v);
  }
  return static_cast<float>(v);
}

template <typename T>
glm::vec4 loadElement(const unsigned char* p, int size, bool normalized) {
  glm::vec4 v{0, 0, 0, 1};
  for (int i = 0; i < size; ++i) v[i] = component<T>(p, i, normalized);
  return v;
}

glm::vec4 fetch(const ArrayPointer& a, const unsigned char* base, bool normalized, GLint i) {
  // Signed index arithmetic: a negative element lies before the pointer as GL
  // defines it (the caller's memory, the caller's responsibility; elements
  // in buffers are bounds-checked before the draw).
  const unsigned char* p =
      base + static_cast<std::ptrdiff_t>(i) * static_cast<std::ptrdiff_t>(arrayStride(a));
  switch (a.type) {
    case GL_BYTE:
      return loadElement<GLbyte>(p, a.size, normalized);
    case GL_UNSIGNED_BYTE:
      return loadElement<GLubyte>(p, a.size, normalized);
    case GL_SHORT:
      return loadElement<GLshort>(p, a.size, normalized);
    case GL_UNSIGNED_SHORT:
      return loadElement<GLushort>(p, a.size, normalized);
    case GL_INT:
      return loadElement<GLint>(p, a.size, normalized);
    case GL_UNSIGNED_INT:
      return loadElement<GLuint>(p, a.size, normalized);
    case GL_DOUBLE:
      return loadElement<GLdouble>(p, a.size, normalized);
    default:
      return loadElement<GLfloat>(p, a.size, normalized);
  }
}

// The enabled arrays, in client memory or in buffers. An enabled array
// without data (no pointer) is skipped rather than read through null.
struct ClientArrays {
  const Context& ctx;
  uint32_t mask = 0;
  std::array<const unsigned char*, kAttrs> base{};
  explicit ClientArrays(const Context& c) : ctx(c) {
    for (int a = 0; a < kAttrs; ++a) {
      const ArrayPointer& p = arrayOf(c.arrays, a);
      if (!p.enabled) continue;
      base[static_cast<size_t>(a)] = arrayData(c, p);
      if (base[static_cast<size_t>(a)]) mask |= bit(a);
    }
  }
  glm::vec4 get(int a, GLint i) const {
    return fetch(arrayOf(ctx.arrays, a), base[static_cast<size_t>(a)], normalizes(a), i);
  }
  // GL_INVALID_OPERATION if elements lo..hi reach outside a buffer's store
  // or a source is mapped (array_buffers.hpp).
  GLenum readError(int64_t lo, int64_t hi) const {
    for (int a = 0; a < kAttrs; ++a) {
      if (!(mask & bit(a))) continue;
      const GLenum e = checkArrayRead(ctx, arrayOf(ctx.arrays, a), lo, hi);
      if (e != GL_NO_ERROR) return e;
    }
    return GL_NO_ERROR;
  }
};

// The same arrays read at compile time: element k of the draw is values[a][k].
struct CapturedArrays {
  uint32_t mask = 0;
  std::array<std::vector<glm::vec4>, kAttrs> values;
  glm::vec4 get(int a, GLint k) const {
    return values[static_cast<size_t>(a)][static_cast<size_t>(k)];
  }
};

template <class Source>
void emitElement(Context& ctx, const Source& src, GLint i) {
  const uint32_t m = src.mask;
  if (m & bit(kEdge)) edgeFlag(ctx, src.get(kEdge, i).x != 0.0f);
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (m & bit(kTex0 + u)) {
      const glm::vec4 t = src.get(kTex0 + u, i);
      texCoord(ctx, u, t.x, t.y, t.z, t.w);
    }
  }
  if (m & bit(kColor)) {
    const glm::vec4 c = src.get(kColor, i);
    color(ctx, c.x, c.y, c.z, c.w);
  }
  if (m & bit(kSecondaryColor)) {
    const glm::vec4 c = src.get(kSecondaryColor, i);
    secondaryColor(ctx, c.x, c.y, c.z);
  }
  if (m & bit(kFogCoord)) fogCoord(ctx, src.get(kFogCoord, i).x);
  // Colour index mode is not offered; the index is kept as current state.
  if (m & bit(kIndex)) ctx.current.index = src.get(kIndex, i).x;
  if (m & bit(kNormal)) {
    const glm::vec3 n = src.get(kNormal, i);
    normal(ctx, n.x, n.y, n.z);
  }
  if (m & bit(kVertex)) {
    const glm::vec4 v = src.get(kVertex, i);
    vertex(ctx, v.x, v.y, v.z, v.w);
  }
}

// Begin(mode); the elements; End. Like Mesa, an array draw leaves the current
// attributes as they were before it (GL 1.5 §2.8 makes them indeterminate),
// and without a vertex array nothing is drawn.
template <class Source, class Element>
void drawElementsFrom(Context& ctx, GLenum mode, const Source& src, GLsizei count,
                      Element element) {
  if (!(src.mask & bit(kVertex)) || count == 0) return;
  const CurrentState saved = ctx.current;
  const std::array<pipeline::Material, 2> savedMaterial = ctx.lighting.material;
  begin(ctx, mode);
  if (!ctx.insideBeginEnd) return;
  for (GLsizei k = 0; k < count; ++k) emitElement(ctx, src, element(k));
  end(ctx);
  ctx.current = saved;
  if (ctx.lighting.colorMaterialEnabled) {
    // glColor inside the draw moved the tracked material; put it back with
    // the colour it tracks.
    ctx.lighting.material = savedMaterial;
    ctx.dirty |= kDirtyLighting;
  }
}

bool validMode(GLenum mode) {
  return mode <= GL_POLYGON;
}  // GL_POINTS == 0
bool validIndexType(GLenum type) {
  return type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT || type == GL_UNSIGNED_INT;
}

GLuint indexAt(GLenum type, const void* indices, GLsizei k) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
      return static_cast<const GLubyte*>(indices)[k];
    case GL_UNSIGNED_SHORT: {
      GLushort v;
      std::memcpy(&v, static_cast<const unsigned char*>(indices) + 2 * static_cast<size_t>(k), 2);
      return v;
    }
    default: {
      GLuint v;
      std::memcpy(&v, static_cast<const unsigned char*>(indices) + 4 * static_cast<size_t>(k), 4);
      return v;
    }
  }
}

// The checks every draw makes, in Mesa's order; the error, or GL_NO_ERROR.
GLenum drawError(const Context& ctx, GLenum mode, GLsizei count) {
  if (ctx.insideBeginEnd) return GL_INVALID_OPERATION;
  if (count < 0) return GL_INVALID_VALUE;
  if (!validMode(mode)) return GL_INVALID_ENUM;
  return GL_NO_ERROR;
}

GLenum elementsError(const Context& ctx, GLenum mode, GLsizei count, GLenum type) {
  const GLenum e = drawError(ctx, mode, count);
  if (e != GL_NO_ERROR) return e;
  return validIndexType(type) ? GL_NO_ERROR : GL_INVALID_ENUM;
}

// Reads `count` elements (element(k) gives the array index) into a capture.
template <class Element>
std::shared_ptr<const CapturedArrays> capture(const Context& ctx, GLsizei count, Element element) {
  const ClientArrays src(ctx);
  auto cap = std::make_shared<CapturedArrays>();
  cap->mask = src.mask;
  for (int a = 0; a < kAttrs; ++a) {
    if (!(src.mask & bit(a))) continue;
    auto& v = cap->values[static_cast<size_t>(a)];
    v.reserve(static_cast<size_t>(count));
    for (GLsizei k = 0; k < count; ++k) v.push_back(src.get(a, element(k)));
  }
  return cap;
}

GLint identity(GLsizei k) {
  return k;
}

// The smallest and largest of count > 0 indices.
struct IndexRange {
  int64_t lo = 0, hi = 0;
};
IndexRange indexRange(GLenum type, const void* indices, GLsizei count) {
  IndexRange r{INT64_MAX, 0};
  for (GLsizei k = 0; k < count; ++k) {
    const int64_t i = indexAt(type, indices, k);
    r.lo = std::min(r.lo, i);
    r.hi = std::max(r.hi, i);
  }
  return r;
}

// What the arrays of glDrawArrays(first, count) read, or the error.
GLenum arraysReadError(const ClientArrays& src, GLint first, GLsizei count) {
  if (count == 0) return GL_NO_ERROR;
  return src.readError(first, int64_t{first} + count - 1);
}

// The indices of glDrawElements in memory (null: nothing to draw) and the
// error of reading them and the elements they name.
struct ElementRead {
  const void* indices = nullptr;
  GLenum error = GL_NO_ERROR;
};
ElementRead readElements(const Context& ctx, const ClientArrays& src, GLsizei count, GLenum type,
                         const void* indices) {
  ElementRead r;
  if (count == 0) return r;
  r.indices = elementIndices(ctx, count, type, indices, r.error);
  if (!r.indices) return r;
  const IndexRange range = indexRange(type, r.indices, count);
  r.error = src.readError(range.lo, range.hi);
  if (r.error != GL_NO_ERROR) r.indices = nullptr;
  return r;
}

// The compiled draw: the checks that only the context at execution time can
// answer (inside Begin/End) come first, then the argument error found at
// compile time, then the draw.
void recordDraw(Context& ctx, GLenum mode, GLenum argError, GLsizei count,
                std::shared_ptr<const CapturedArrays> cap) {
  ctx.lists.pending.commands.emplace_back([mode, argError, count, cap](Context& c) {
    if (rejectInsideBeginEnd(c)) return;
    if (argError != GL_NO_ERROR) return c.setError(argError);
    drawElementsFrom(c, mode, *cap, count, identity);
  });
}

// The argument errors a compiled draw carries (inside Begin/End is decided
// when the list runs).
GLenum argumentError(GLenum mode, GLsizei count) {
  if (count < 0) return GL_INVALID_VALUE;
  return validMode(mode) ? GL_NO_ERROR : GL_INVALID_ENUM;
}

}  // namespace

void arrayElement(Context& ctx, GLint i) {
  const ClientArrays src(ctx);
  const GLenum e = src.readError(i, i);
  if (e != GL_NO_ERROR) return ctx.setError(e);
  emitElement(ctx, src, i);
}

void drawArrays(Context& ctx, GLenum mode, GLint first, GLsizei count) {
  GLenum e =
      first < 0 && !ctx.insideBeginEnd ? GLenum(GL_INVALID_VALUE) : drawError(ctx, mode, count);
  if (e != GL_NO_ERROR) return ctx.setError(e);
  const ClientArrays src(ctx);
  e = arraysReadError(src, first, count);
  if (e != GL_NO_ERROR) return ctx.setError(e);
  drawElementsFrom(ctx, mode, src, count, [first](GLsizei k) { return first + k; });
}

void drawElements(Context& ctx, GLenum mode, GLsizei count, GLenum type, const void* indices) {
  const GLenum e = elementsError(ctx, mode, count, type);
  if (e != GL_NO_ERROR) return ctx.setError(e);
  const ClientArrays src(ctx);
  const ElementRead r = readElements(ctx, src, count, type, indices);
  if (r.error != GL_NO_ERROR) return ctx.setError(r.error);
  if (!r.indices) return;  // null client indices: nothing to read
  drawElementsFrom(ctx, mode, src, count, [type, ind = r.indices](GLsizei k) {
    return static_cast<GLint>(indexAt(type, ind, k));
  });
}

void drawRangeElements(Context& ctx, GLenum mode, GLuint start, GLuint end, GLsizei count,
                       GLenum type, const void* indices) {
  if (!ctx.insideBeginEnd && end < start) return ctx.setError(GL_INVALID_VALUE);
  // Indices outside [start, end] are drawn anyway: GL 1.5 leaves them
  // undefined and reading them is as safe as glDrawElements.
  drawElements(ctx, mode, count, type, indices);
}

void recordArrayElement(Context& ctx, GLint i) {
  const GLenum e = ClientArrays(ctx).readError(i, i);
  if (e != GL_NO_ERROR) {
    ctx.lists.pending.commands.emplace_back([e](Context& c) { c.setError(e); });
    return;
  }
  auto cap = capture(ctx, 1, [i](GLsizei) { return i; });
  ctx.lists.pending.commands.emplace_back([cap](Context& c) { emitElement(c, *cap, 0); });
}

void recordDrawArrays(Context& ctx, GLenum mode, GLint first, GLsizei count) {
  GLenum e = first < 0 ? GLenum(GL_INVALID_VALUE) : argumentError(mode, count);
  if (e == GL_NO_ERROR) e = arraysReadError(ClientArrays(ctx), first, count);
  const GLsizei n = e == GL_NO_ERROR ? count : 0;
  recordDraw(ctx, mode, e, n, capture(ctx, n, [first](GLsizei k) { return first + k; }));
}

void recordDrawElements(Context& ctx, GLenum mode, GLsizei count, GLenum type,
                        const void* indices) {
  GLenum e = argumentError(mode, count);
  if (e == GL_NO_ERROR && !validIndexType(type)) e = GL_INVALID_ENUM;
  ElementRead r;
  if (e == GL_NO_ERROR) {
    r = readElements(ctx, ClientArrays(ctx), count, type, indices);
    e = r.error;
  }
  const GLsizei n = e == GL_NO_ERROR && r.indices ? count : 0;
  recordDraw(ctx, mode, e, n, capture(ctx, n, [type, ind = r.indices](GLsizei k) {
               return static_cast<GLint>(indexAt(type, ind, k));
             }));
}

void recordDrawRangeElements(Context& ctx, GLenum mode, GLuint start, GLuint end, GLsizei count,
                             GLenum type, const void* indices) {
  if (end < start) {
    recordDraw(ctx, mode, GL_INVALID_VALUE, 0, std::make_shared<const CapturedArrays>());
    return;
  }
  recordDrawElements(ctx, mode, count, type, indices);
}

}  // namespace softgl::state
