// Client array state: the gl*Pointer commands, client-state enables,
// glClientActiveTexture, glInterleavedArrays and glGetPointerv (GL 1.5 §2.8).
#include "state/vertex/arrays.hpp"

#include <initializer_list>

#include "state/core/gl_checks.hpp"

namespace softgl::state {

namespace {

bool oneOf(GLenum v, std::initializer_list<GLenum> allowed) {
  for (const GLenum a : allowed)
    if (v == a) return true;
  return false;
}

// The common tail of every gl*Pointer: errors in the order Mesa reports
// them (stride, type, size), then the store. GL 1.5 §2.6.3 leaves client
// state commands between Begin and End undefined; we reject them.
void setPointer(Context& ctx, ArrayPointer& array, bool sizeOk, bool typeOk, GLint size,
                GLenum type, GLsizei stride, const void* pointer) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (stride < 0) return ctx.setError(GL_INVALID_VALUE);
  if (!typeOk) return ctx.setError(GL_INVALID_ENUM);
  if (!sizeOk) return ctx.setError(GL_INVALID_VALUE);
  array.size = size;
  array.type = type;
  array.stride = stride;
  array.pointer = pointer;
  array.buffer = ctx.buffers.arrayBuffer;  // GL 1.5 §2.9.1: the pointer is then an offset
}

ArrayPointer& activeTexCoords(Context& ctx) {
  return ctx.arrays.texcoord[static_cast<size_t>(ctx.arrays.clientActiveTexture - GL_TEXTURE0)];
}

}  // namespace

void vertexPointer(Context& ctx, GLint size, GLenum type, GLsizei stride, const void* pointer) {
  setPointer(ctx, ctx.arrays.vertex, size >= 2 && size <= 4,
             oneOf(type, {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE}), size, type, stride, pointer);
}

void normalPointer(Context& ctx, GLenum type, GLsizei stride, const void* pointer) {
  setPointer(ctx, ctx.arrays.normal, true,
             oneOf(type, {GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE}), 3, type, stride,
             pointer);
}

void colorPointer(Context& ctx, GLint size, GLenum type, GLsizei stride, const void* pointer) {
  setPointer(ctx, ctx.arrays.color, size == 3 || size == 4,
             oneOf(type, {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT,
                          GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE}),
             size, type, stride, pointer);
}

void texCoordPointer(Context& ctx, GLint size, GLenum type, GLsizei stride, const void* pointer) {
  setPointer(ctx, activeTexCoords(ctx), size >= 1 && size <= 4,
             oneOf(type, {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE}), size, type, stride, pointer);
}

void secondaryColorPointer(Context& ctx, GLint size, GLenum type, GLsizei stride,
                           const void* pointer) {
  setPointer(ctx, ctx.arrays.secondaryColor, size == 3,
             oneOf(type, {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT,
                          GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE}),
             size, type, stride, pointer);
}

void fogCoordPointer(Context& ctx, GLenum type, GLsizei stride, const void* pointer) {
  setPointer(ctx, ctx.arrays.fogCoord, true, oneOf(type, {GL_FLOAT, GL_DOUBLE}), 1, type, stride,
             pointer);
}

void edgeFlagPointer(Context& ctx, GLsizei stride, const void* pointer) {
  setPointer(ctx, ctx.arrays.edgeFlag, true, true, 1, GL_UNSIGNED_BYTE, stride, pointer);
}

void indexPointer(Context& ctx, GLenum type, GLsizei stride, const void* pointer) {
  setPointer(ctx, ctx.arrays.index, true,
             oneOf(type, {GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE}), 1, type,
             stride, pointer);
}

ArrayPointer* clientArray(Context& ctx, GLenum array) {
  switch (array) {
    case GL_VERTEX_ARRAY:
      return &ctx.arrays.vertex;
    case GL_NORMAL_ARRAY:
      return &ctx.arrays.normal;
    case GL_COLOR_ARRAY:
      return &ctx.arrays.color;
    case GL_INDEX_ARRAY:
      return &ctx.arrays.index;
    case GL_EDGE_FLAG_ARRAY:
      return &ctx.arrays.edgeFlag;
    case GL_TEXTURE_COORD_ARRAY:
      return &activeTexCoords(ctx);
    case GL_SECONDARY_COLOR_ARRAY:
      return &ctx.arrays.secondaryColor;
    case GL_FOG_COORDINATE_ARRAY:
      return &ctx.arrays.fogCoord;
    default:
      return nullptr;
  }
}

namespace {
void setClientState(Context& ctx, GLenum array, bool enabled) {
  if (rejectInsideBeginEnd(ctx)) return;
  ArrayPointer* a = clientArray(ctx, array);
  if (!a) return ctx.setError(GL_INVALID_ENUM);
  a->enabled = enabled;
}
}  // namespace

void enableClientState(Context& ctx, GLenum array) {
  setClientState(ctx, array, true);
}
void disableClientState(Context& ctx, GLenum array) {
  setClientState(ctx, array, false);
}

void clientActiveTexture(Context& ctx, GLenum texture) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + static_cast<GLenum>(kMaxTextureUnits))
    return ctx.setError(GL_INVALID_ENUM);
  ctx.arrays.clientActiveTexture = texture;
}

namespace {

// One row of GL 1.5 table 2.5: which arrays a format enables and their
// sizes; 0 means the array is disabled. Colours are unsigned bytes when
// colorUbyte, else floats. Offsets and the stride follow from the sizes.
struct InterleavedFormat {
  GLenum format;
  int texSize, colorSize;
  bool colorUbyte;
  bool normal;
  int vertexSize;
};

constexpr InterleavedFormat kInterleaved[] = {
    {GL_V2F, 0, 0, false, false, 2},
    {GL_V3F, 0, 0, false, false, 3},
    {GL_C4UB_V2F, 0, 4, true, false, 2},
    {GL_C4UB_V3F, 0, 4, true, false, 3},
    {GL_C3F_V3F, 0, 3, false, false, 3},
    {GL_N3F_V3F, 0, 0, false, true, 3},
    {GL_C4F_N3F_V3F, 0, 4, false, true, 3},
    {GL_T2F_V3F, 2, 0, false, false, 3},
    {GL_T4F_V4F, 4, 0, false, false, 4},
    {GL_T2F_C4UB_V3F, 2, 4, true, false, 3},
    {GL_T2F_C3F_V3F, 2, 3, false, false, 3},
    {GL_T2F_N3F_V3F, 2, 0, false, true, 3},
    {GL_T2F_C4F_N3F_V3F, 2, 4, false, true, 3},
    {GL_T4F_C4F_N3F_V4F, 4, 4, false, true, 4},
};

}  // namespace

void interleavedArrays(Context& ctx, GLenum format, GLsizei stride, const void* pointer) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (stride < 0) return ctx.setError(GL_INVALID_VALUE);
  const InterleavedFormat* f = nullptr;
  for (const InterleavedFormat& row : kInterleaved)
    if (row.format == format) f = &row;
  if (!f) return ctx.setError(GL_INVALID_ENUM);

  constexpr GLsizei kF = sizeof(GLfloat);
  const GLsizei texBytes = f->texSize * kF;
  // Four unsigned bytes already fill a multiple of sizeof(float) (c in table 2.5).
  const GLsizei colorBytes = f->colorUbyte ? 4 : f->colorSize * kF;
  const GLsizei normalBytes = f->normal ? 3 * kF : 0;
  const GLsizei colorOffset = texBytes;
  const GLsizei normalOffset = colorOffset + colorBytes;
  const GLsizei vertexOffset = normalOffset + normalBytes;
  const GLsizei s = stride != 0 ? stride : vertexOffset + f->vertexSize * kF;
  const auto* base = static_cast<const unsigned char*>(pointer);
  const GLuint buffer = ctx.buffers.arrayBuffer;  // every array it sets sources it

  ArrayState& a = ctx.arrays;
  a.edgeFlag.enabled = false;
  a.index.enabled = false;
  ArrayPointer& tex = activeTexCoords(ctx);
  tex.enabled = f->texSize != 0;
  if (tex.enabled) tex = {true, f->texSize, GL_FLOAT, s, base, buffer};
  a.color.enabled = f->colorSize != 0;
  if (a.color.enabled)
    a.color = {
        true, f->colorSize,       f->colorUbyte ? GLenum(GL_UNSIGNED_BYTE) : GLenum(GL_FLOAT),
        s,    base + colorOffset, buffer};
  a.normal.enabled = f->normal;
  if (a.normal.enabled) a.normal = {true, 3, GL_FLOAT, s, base + normalOffset, buffer};
  a.vertex = {true, f->vertexSize, GL_FLOAT, s, base + vertexOffset, buffer};
}

void getPointerv(Context& ctx, GLenum pname, void** params) {
  if (rejectInsideBeginEnd(ctx)) return;
  const ArrayPointer* a = nullptr;
  switch (pname) {
    case GL_VERTEX_ARRAY_POINTER:
      a = &ctx.arrays.vertex;
      break;
    case GL_NORMAL_ARRAY_POINTER:
      a = &ctx.arrays.normal;
      break;
    case GL_COLOR_ARRAY_POINTER:
      a = &ctx.arrays.color;
      break;
    case GL_INDEX_ARRAY_POINTER:
      a = &ctx.arrays.index;
      break;
    case GL_EDGE_FLAG_ARRAY_POINTER:
      a = &ctx.arrays.edgeFlag;
      break;
    case GL_TEXTURE_COORD_ARRAY_POINTER:
      a = &activeTexCoords(ctx);
      break;
    case GL_SECONDARY_COLOR_ARRAY_POINTER:
      a = &ctx.arrays.secondaryColor;
      break;
    case GL_FOG_COORDINATE_ARRAY_POINTER:
      a = &ctx.arrays.fogCoord;
      break;
    case GL_FEEDBACK_BUFFER_POINTER:
      if (params) *params = ctx.selectFeedback.feedback.data;
      return;
    case GL_SELECTION_BUFFER_POINTER:
      if (params) *params = ctx.selectFeedback.selectBuffer;
      return;
    default:
      return ctx.setError(GL_INVALID_ENUM);
  }
  if (params) *params = const_cast<void*>(a->pointer);
}

}  // namespace softgl::state
