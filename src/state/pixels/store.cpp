#include "state/pixels/store.hpp"

#include <cmath>
#include <limits>

#include "state/core/gl_checks.hpp"

namespace softgl::state {

namespace {

enum class Kind { Boolean, Count, Alignment };

struct Field {
  Kind kind;
  bool PixelStore::*flag = nullptr;
  GLint PixelStore::*value = nullptr;
};

// Which parameter of which block (pack or unpack) pname names.
std::optional<Field> field(GLenum pname, bool& pack) {
  pack = true;
  switch (pname) {
    case GL_UNPACK_SWAP_BYTES:
      pack = false;
      [[fallthrough]];
    case GL_PACK_SWAP_BYTES:
      return Field{Kind::Boolean, &PixelStore::swapBytes};
    case GL_UNPACK_LSB_FIRST:
      pack = false;
      [[fallthrough]];
    case GL_PACK_LSB_FIRST:
      return Field{Kind::Boolean, &PixelStore::lsbFirst};
    case GL_UNPACK_ROW_LENGTH:
      pack = false;
      [[fallthrough]];
    case GL_PACK_ROW_LENGTH:
      return Field{Kind::Count, nullptr, &PixelStore::rowLength};
    case GL_UNPACK_SKIP_ROWS:
      pack = false;
      [[fallthrough]];
    case GL_PACK_SKIP_ROWS:
      return Field{Kind::Count, nullptr, &PixelStore::skipRows};
    case GL_UNPACK_SKIP_PIXELS:
      pack = false;
      [[fallthrough]];
    case GL_PACK_SKIP_PIXELS:
      return Field{Kind::Count, nullptr, &PixelStore::skipPixels};
    case GL_UNPACK_ALIGNMENT:
      pack = false;
      [[fallthrough]];
    case GL_PACK_ALIGNMENT:
      return Field{Kind::Alignment, nullptr, &PixelStore::alignment};
    case GL_UNPACK_IMAGE_HEIGHT:
      pack = false;
      [[fallthrough]];
    case GL_PACK_IMAGE_HEIGHT:
      return Field{Kind::Count, nullptr, &PixelStore::imageHeight};
    case GL_UNPACK_SKIP_IMAGES:
      pack = false;
      [[fallthrough]];
    case GL_PACK_SKIP_IMAGES:
      return Field{Kind::Count, nullptr, &PixelStore::skipImages};
    default:
      return std::nullopt;
  }
}

// `param` is the value already converted: booleans as (param != 0), integers
// rounded.
void store(Context& ctx, GLenum pname, bool nonZero, GLint param) {
  if (rejectInsideBeginEnd(ctx)) return;
  bool pack = true;
  const std::optional<Field> f = field(pname, pack);
  if (!f) {
    ctx.setError(GL_INVALID_ENUM);
    return;
  }
  PixelStore& block = pack ? ctx.pixelStore.pack : ctx.pixelStore.unpack;
  switch (f->kind) {
    case Kind::Boolean:
      block.*(f->flag) = nonZero;
      return;
    case Kind::Count:
      if (param < 0) {
        ctx.setError(GL_INVALID_VALUE);
        return;
      }
      block.*(f->value) = param;
      return;
    case Kind::Alignment:
      if (param != 1 && param != 2 && param != 4 && param != 8) {
        ctx.setError(GL_INVALID_VALUE);
        return;
      }
      block.*(f->value) = param;
      return;
  }
}

}  // namespace

void pixelStorei(Context& ctx, GLenum pname, GLint param) {
  store(ctx, pname, param != 0, param);
}

void pixelStoref(Context& ctx, GLenum pname, GLfloat param) {
  // GL 1.5 §3.6.1: a float for an integer parameter is rounded to the
  // nearest integer; NaN and values beyond GLint are out of range.
  constexpr float kLimit = 2147483520.0f;  // largest float below 2^31
  GLint rounded = -1;
  if (std::isfinite(param) && param > -kLimit && param < kLimit) {
    rounded = static_cast<GLint>(std::lround(param));
  } else if (param >= kLimit) {
    rounded = std::numeric_limits<GLint>::max();
  }
  store(ctx, pname, param != 0.0f, rounded);
}

std::optional<GLint> pixelStoreValue(const Context& ctx, GLenum pname) {
  bool pack = true;
  const std::optional<Field> f = field(pname, pack);
  if (!f) return std::nullopt;
  const PixelStore& block = pack ? ctx.pixelStore.pack : ctx.pixelStore.unpack;
  if (f->kind == Kind::Boolean) return (block.*(f->flag)) ? 1 : 0;
  return block.*(f->value);
}

}  // namespace softgl::state
