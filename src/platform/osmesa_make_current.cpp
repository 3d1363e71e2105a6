// OSMesaMakeCurrent and the calls that change how the bound buffer is laid
// out (OSMesaPixelStore, OSMesaColorClamp). The user's memory is the colour
// buffer itself: the raster layer writes into it through raster::ColorBuffer.
#include "platform/osmesa_context.hpp"

namespace softgl::platform {

void refreshDepth16(osmesa_context& ctx) {
  const auto& values = ctx.framebuffer.depth.values;
  ctx.depth16.assign(values.begin(), values.end());  // 16-bit values: no bits lost
}

namespace {

void refreshOnFlush(state::Context&, void* owner) {
  auto* ctx = static_cast<osmesa_context*>(owner);
  if (ctx->depth16Exported && ctx->framebuffer.depth.bits == 16) refreshDepth16(*ctx);
}

}  // namespace

void applyColorLayout(osmesa_context& ctx) {
  raster::ColorBuffer& c = ctx.framebuffer.color;
  c.base = ctx.buffer;
  c.width = ctx.width;
  c.height = ctx.height;
  const int rowPixels = ctx.rowLength > 0 ? ctx.rowLength : ctx.width;
  c.rowBytes = static_cast<std::ptrdiff_t>(rowPixels) * ctx.bytesPerPixel;
  c.yUp = ctx.yUp;
  state::bindFramebuffer(ctx.gl, &ctx.framebuffer);
}

namespace {

// Records the new binding in ctx and sizes the depth, stencil and
// accumulation buffers to it. On failure ctx is left as it was.
bool bindBuffer(osmesa_context& ctx, void* buffer, GLenum type, BufferLayout layout, int width,
                int height) {
  raster::Framebuffer& fb = ctx.framebuffer;
  const raster::ColorBuffer old = fb.color;
  fb.color.width = width;
  fb.color.height = height;
  fb.color.format = layout.format;
  if ((old.width != width || old.height != height) && !fb.resizeAncillary()) {
    fb.color = old;
    // The ancillary buffers must match the old size again; if even that
    // fails the context no longer has a drawable.
    if (!fb.resizeAncillary()) {
      const bool clamp = fb.color.clampFloat;  // OSMesaColorClamp outlives the drawable
      fb.color = raster::ColorBuffer{};
      fb.color.clampFloat = clamp;
      ctx.buffer = nullptr;
      ctx.width = ctx.height = 0;
      state::bindFramebuffer(ctx.gl, nullptr);
    }
    return false;
  }
  ctx.buffer = buffer;
  ctx.type = type;
  ctx.bytesPerPixel = layout.bytesPerPixel;
  ctx.width = width;
  ctx.height = height;
  return true;
}

}  // namespace
}  // namespace softgl::platform

using softgl::platform::kMaxDrawableSize;

extern "C" {

GLAPI GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext ctx, void* buffer, GLenum type,
                                             GLsizei width, GLsizei height) {
  namespace platform = softgl::platform;
  if (!ctx && !buffer) {
    platform::makeCurrent(nullptr);
    return GL_TRUE;
  }
  if (!ctx || !buffer || width < 1 || height < 1 || width > kMaxDrawableSize ||
      height > kMaxDrawableSize)
    return GL_FALSE;
  const auto layout = platform::colorFormatFor(ctx->format, type);
  if (!layout) return GL_FALSE;
  try {
    if (!platform::bindBuffer(*ctx, buffer, type, *layout, width, height)) return GL_FALSE;
  } catch (...) {  // std::bad_alloc from the ancillary buffers
    return GL_FALSE;
  }
  platform::makeCurrent(ctx);
  ctx->gl.onFlush = platform::refreshOnFlush;
  ctx->gl.flushOwner = ctx;
  platform::applyColorLayout(*ctx);
  return GL_TRUE;
}

GLAPI void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value) {
  OSMesaContext ctx = softgl::platform::currentOSMesaContext();
  if (!ctx) return;
  switch (pname) {
    case OSMESA_ROW_LENGTH:
      if (value < 0) {
        ctx->gl.setError(GL_INVALID_VALUE);
        return;
      }
      ctx->rowLength = value;
      break;
    case OSMESA_Y_UP:
      ctx->yUp = value != 0;
      break;
    default:
      ctx->gl.setError(GL_INVALID_ENUM);
      return;
  }
  softgl::platform::applyColorLayout(*ctx);
}

GLAPI void GLAPIENTRY OSMesaColorClamp(GLboolean enable) {
  OSMesaContext ctx = softgl::platform::currentOSMesaContext();
  if (!ctx) return;
  ctx->framebuffer.color.clampFloat = enable != GL_FALSE;
  softgl::state::bindFramebuffer(ctx->gl, &ctx->framebuffer);  // the fragment plan changes
}

}  // extern "C"
