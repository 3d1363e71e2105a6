#include "state/fragment/framebuffer_control.hpp"

#include <algorithm>

#include "state/select_feedback/pixel_rects.hpp"
#include "state/core/gl_checks.hpp"
#include "state/core/validate.hpp"

namespace softgl::state {

void scissor(Context& ctx, GLint x, GLint y, GLsizei width, GLsizei height) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (width < 0 || height < 0) return ctx.setError(GL_INVALID_VALUE);
  ctx.scissor.x = x;
  ctx.scissor.y = y;
  ctx.scissor.width = width;
  ctx.scissor.height = height;
  ctx.dirty |= kDirtyFragment;
}

void depthFunc(Context& ctx, GLenum func) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (func < GL_NEVER || func > GL_ALWAYS) return ctx.setError(GL_INVALID_ENUM);
  ctx.depth.func = func;
  ctx.dirty |= kDirtyFragment;
}

void depthMask(Context& ctx, bool flag) {
  if (rejectInsideBeginEnd(ctx)) return;
  ctx.depth.mask = flag;
  ctx.dirty |= kDirtyFragment;
}

void colorMask(Context& ctx, bool r, bool g, bool b, bool a) {
  if (rejectInsideBeginEnd(ctx)) return;
  ctx.colorBuffer.colorMask = {r, g, b, a};
  ctx.dirty |= kDirtyFragment;
}

void stencilMask(Context& ctx, GLuint mask) {
  if (rejectInsideBeginEnd(ctx)) return;
  ctx.stencil.writeMask = mask;
  ctx.dirty |= kDirtyFragment;
}

void indexMask(Context& ctx, GLuint mask) {
  if (rejectInsideBeginEnd(ctx)) return;
  ctx.colorBuffer.indexMask = mask;
}

// Clear values are clamped when specified (GL 1.5 §4.2.3).
void clearColor(Context& ctx, float r, float g, float b, float a) {
  if (rejectInsideBeginEnd(ctx)) return;
  ctx.colorBuffer.clearColor = glm::clamp(glm::vec4(r, g, b, a), 0.0f, 1.0f);
}

void clearDepth(Context& ctx, double depth) {
  if (rejectInsideBeginEnd(ctx)) return;
  ctx.depth.clear = std::clamp(depth, 0.0, 1.0);
}

void clearStencil(Context& ctx, GLint s) {
  if (rejectInsideBeginEnd(ctx)) return;
  ctx.stencil.clear = s;
}

void clearIndex(Context& ctx, float c) {
  if (rejectInsideBeginEnd(ctx)) return;
  ctx.colorBuffer.clearIndex = c;
}

void clearAccum(Context& ctx, float r, float g, float b, float a) {
  if (rejectInsideBeginEnd(ctx)) return;
  ctx.accum.clear = glm::clamp(glm::vec4(r, g, b, a), -1.0f, 1.0f);
}

void clear(Context& ctx, GLbitfield mask) {
  if (rejectInsideBeginEnd(ctx)) return;
  constexpr GLbitfield kAll =
      GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
  if (mask & ~kAll) return ctx.setError(GL_INVALID_VALUE);
  raster::Framebuffer* fb = ctx.framebuffer;
  // Selection and feedback leave the framebuffer unchanged (GL 1.5 §5.2, §5.3).
  if (!fb || !rendersFragments(ctx)) return;
  raster::ClearRequest req;
  // Buffers the drawable lacks are silently not cleared, as GL specifies.
  req.drawBuffers = drawBuffersOf(ctx);
  req.color = (mask & GL_COLOR_BUFFER_BIT) && req.drawBuffers != raster::kDrawNone;
  req.depth = (mask & GL_DEPTH_BUFFER_BIT) && fb->depth.bits > 0;
  req.stencil = (mask & GL_STENCIL_BUFFER_BIT) && fb->stencil.bits > 0;
  req.accum = (mask & GL_ACCUM_BUFFER_BIT) && fb->accum.bits > 0;
  const glm::vec4& c = ctx.colorBuffer.clearColor;
  req.colorValue = {c.r, c.g, c.b, c.a};
  req.colorMask = ctx.colorBuffer.colorMask;
  req.depthValue = ctx.depth.clear;
  req.depthWrite = ctx.depth.mask;
  req.stencilValue = static_cast<uint32_t>(ctx.stencil.clear);
  req.stencilWriteMask = ctx.stencil.writeMask;
  const glm::vec4& a = ctx.accum.clear;
  req.accumValue = {a.r, a.g, a.b, a.a};
  req.scissorTest = ctx.scissor.enabled;
  req.scissor = {ctx.scissor.x, ctx.scissor.y, ctx.scissor.width, ctx.scissor.height};
  if (req.color || req.depth || req.stencil || req.accum) raster::clear(*fb, req);
}

namespace {

enum class BufferCheck { Ok, BadEnum, Missing };

// Which colour buffers exist: the front (left) one always, the back one in
// double-buffered contexts; no stereo, no aux buffers (GL_AUX_BUFFERS is 0).
BufferCheck checkColorBuffer(const Context& ctx, GLenum mode, bool forRead) {
  const bool back =
      ctx.config.doubleBuffer || (ctx.framebuffer && ctx.framebuffer->doubleBuffered());
  switch (mode) {
    case GL_FRONT:
    case GL_LEFT:
    case GL_FRONT_LEFT:
      return BufferCheck::Ok;
    case GL_BACK:
    case GL_BACK_LEFT:
      return back ? BufferCheck::Ok : BufferCheck::Missing;
    case GL_NONE:
    case GL_FRONT_AND_BACK:  // not a source for reading (§4.3.2)
      return forRead ? BufferCheck::BadEnum : BufferCheck::Ok;
    case GL_RIGHT:
    case GL_FRONT_RIGHT:
    case GL_BACK_RIGHT:
      return BufferCheck::Missing;
    default:
      if (mode >= GL_AUX0 && mode <= GL_AUX3) return BufferCheck::Missing;
      return BufferCheck::BadEnum;
  }
}

bool acceptBuffer(Context& ctx, GLenum mode, bool forRead) {
  switch (checkColorBuffer(ctx, mode, forRead)) {
    case BufferCheck::BadEnum:
      ctx.setError(GL_INVALID_ENUM);
      return false;
    case BufferCheck::Missing:
      ctx.setError(GL_INVALID_OPERATION);
      return false;
    default:
      return true;
  }
}

}  // namespace

void drawBuffer(Context& ctx, GLenum mode) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (!acceptBuffer(ctx, mode, false)) return;
  ctx.colorBuffer.drawBuffer = mode;
  ctx.dirty |= kDirtyFragment;
}

void readBuffer(Context& ctx, GLenum mode) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (!acceptBuffer(ctx, mode, true)) return;
  ctx.colorBuffer.readBuffer = mode;
  syncReadBuffer(ctx);
}

void syncReadBuffer(Context& ctx) {
  raster::Framebuffer* fb = readFramebufferOf(ctx);
  if (!fb) return;
  const GLenum m = ctx.colorBuffer.readBuffer;
  fb->readBack = m == GL_BACK || m == GL_BACK_LEFT;
}

}  // namespace softgl::state
