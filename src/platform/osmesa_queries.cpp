// OSMesaGetIntegerv, OSMesaGetDepthBuffer, OSMesaGetColorBuffer.
#include <cstdint>

#include "platform/osmesa_context.hpp"

namespace {

// What OSMesaGetDepthBuffer / OSMesaGetColorBuffer report; all zero (and a
// null memory) when there is no such buffer.
struct BufferReport {
  GLint width = 0, height = 0, third = 0;  // bytes per value, or the format
  void* memory = nullptr;
};

GLboolean report(const BufferReport& r, GLint* width, GLint* height, GLint* third, void** memory) {
  if (width) *width = r.width;
  if (height) *height = r.height;
  if (third) *third = r.third;
  if (memory) *memory = r.memory;
  return r.memory ? GL_TRUE : GL_FALSE;
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint* value) {
  using softgl::platform::kMaxDrawableSize;
  if (!value) return;
  // The limits hold without a context.
  if (pname == OSMESA_MAX_WIDTH || pname == OSMESA_MAX_HEIGHT) {
    *value = kMaxDrawableSize;
    return;
  }
  OSMesaContext ctx = softgl::platform::currentOSMesaContext();
  if (!ctx) return;
  switch (pname) {
    case OSMESA_WIDTH:
      *value = ctx->width;
      break;
    case OSMESA_HEIGHT:
      *value = ctx->height;
      break;
    case OSMESA_FORMAT:
      *value = static_cast<GLint>(ctx->format);
      break;
    case OSMESA_TYPE:
      *value = static_cast<GLint>(ctx->type);
      break;
    case OSMESA_ROW_LENGTH:
      *value = ctx->rowLength;
      break;
    case OSMESA_Y_UP:
      *value = ctx->yUp ? 1 : 0;
      break;
    default:
      ctx->gl.setError(GL_INVALID_ENUM);
      break;
  }
}

// The depth buffer holds one uint32_t per pixel (the depth value in its low
// `bits` bits), rows bottom to top, `width` values per row.
GLAPI GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext c, GLint* width, GLint* height,
                                                GLint* bytesPerValue, void** buffer) {
  BufferReport r;
  if (c && c->framebuffer.depth.bits != 0 && !c->framebuffer.depth.values.empty()) {
    if (c->framebuffer.depth.bits == 16) {
      softgl::platform::refreshDepth16(*c);
      c->depth16Exported = true;
      r = {c->width, c->height, static_cast<GLint>(sizeof(uint16_t)), c->depth16.data()};
    } else {
      r = {c->width, c->height, static_cast<GLint>(sizeof(uint32_t)),
           c->framebuffer.depth.values.data()};
    }
  }
  return report(r, width, height, bytesPerValue, buffer);
}

GLAPI GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext c, GLint* width, GLint* height,
                                                GLint* format, void** buffer) {
  BufferReport r;
  if (c && c->buffer) r = {c->width, c->height, static_cast<GLint>(c->format), c->buffer};
  return report(r, width, height, format, buffer);
}

}  // extern "C"
