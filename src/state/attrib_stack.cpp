#include "state/attrib_stack.hpp"

#include "state/enables.hpp"
#include "state/gl_checks.hpp"

namespace softgl::state {

// GL_FOG_BIT and GL_EVAL_BIT are accepted; their state
// does not exist yet (later issues), so there is nothing of theirs to save.
// When that state arrives it must be added to AttribFrame and to both
// functions below.

void pushAttrib(Context& ctx, GLbitfield mask) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (static_cast<int>(ctx.attribStack.size()) >= kMaxAttribStackDepth)
    return ctx.setError(GL_STACK_OVERFLOW);
  AttribFrame& f = ctx.attribStack.emplace_back();
  f.mask = mask;
  if (mask & GL_CURRENT_BIT) f.current = ctx.current;
  if (mask & GL_POINT_BIT) f.point = ctx.point;
  if (mask & GL_LINE_BIT) f.line = ctx.line;
  if (mask & GL_POLYGON_BIT) f.polygon = ctx.polygon;
  if (mask & GL_POLYGON_STIPPLE_BIT) f.polygonStipple = ctx.polygon.stipple;
  if (mask & GL_LIGHTING_BIT) f.lighting = ctx.lighting;
  if (mask & GL_DEPTH_BUFFER_BIT) f.depth = ctx.depth;
  if (mask & GL_STENCIL_BUFFER_BIT) f.stencil = ctx.stencil;
  if (mask & GL_ACCUM_BUFFER_BIT) f.accum = ctx.accum;
  if (mask & GL_VIEWPORT_BIT) f.viewport = ctx.viewport;
  if (mask & GL_TRANSFORM_BIT) {
    const TransformState& t = ctx.transform;
    f.transform = {t.matrixMode, t.clipPlaneEye, t.clipPlaneEnabled, t.normalize, t.rescaleNormal};
  }
  if (mask & GL_ENABLE_BIT) {
    for (GLenum cap : enableCapabilities()) f.enables.push_back(*enableSlot(ctx, cap)->flag);
    for (size_t u = 0; u < f.texGenEnabled.size(); ++u)
      f.texGenEnabled[u] = ctx.texture.env.gen[u].enabled;
  }
  if (mask & GL_COLOR_BUFFER_BIT) f.colorBuffer = ctx.colorBuffer;
  if (mask & GL_PIXEL_MODE_BIT) f.readBuffer = ctx.colorBuffer.readBuffer;
  if (mask & GL_HINT_BIT) f.hints = ctx.hints;
  if (mask & GL_SCISSOR_BIT) f.scissor = ctx.scissor;
  if (mask & GL_LIST_BIT) f.listBase = ctx.lists.base;
  if (mask & GL_TEXTURE_BIT) {
    f.activeTexture = ctx.transform.activeTexture;
    f.textureEnv = ctx.texture.env;
  }
  if (mask & GL_MULTISAMPLE_BIT) f.multisample = ctx.multisample;
}

void popAttrib(Context& ctx) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (ctx.attribStack.empty()) return ctx.setError(GL_STACK_UNDERFLOW);
  const AttribFrame& f = ctx.attribStack.back();
  const GLbitfield mask = f.mask;
  if (mask & GL_CURRENT_BIT) ctx.current = f.current;
  if (mask & GL_POINT_BIT) ctx.point = f.point;
  if (mask & GL_LINE_BIT) ctx.line = f.line;
  if (mask & GL_POLYGON_BIT) {
    const std::array<uint8_t, 128> pattern = ctx.polygon.stipple;
    ctx.polygon = f.polygon;
    ctx.polygon.stipple = pattern;
  }
  if (mask & GL_POLYGON_STIPPLE_BIT) ctx.polygon.stipple = f.polygonStipple;
  if (mask & GL_LIGHTING_BIT) ctx.lighting = f.lighting;
  if (mask & GL_DEPTH_BUFFER_BIT) ctx.depth = f.depth;
  if (mask & GL_STENCIL_BUFFER_BIT) ctx.stencil = f.stencil;
  if (mask & GL_ACCUM_BUFFER_BIT) ctx.accum = f.accum;
  if (mask & GL_VIEWPORT_BIT) ctx.viewport = f.viewport;
  if (mask & GL_TRANSFORM_BIT) {
    TransformState& t = ctx.transform;
    t.matrixMode = f.transform.matrixMode;
    t.clipPlaneEye = f.transform.clipPlaneEye;
    t.clipPlaneEnabled = f.transform.clipPlaneEnabled;
    t.normalize = f.transform.normalize;
    t.rescaleNormal = f.transform.rescaleNormal;
  }
  if (mask & GL_ENABLE_BIT) {
    size_t i = 0;
    for (GLenum cap : enableCapabilities()) *enableSlot(ctx, cap)->flag = f.enables[i++];
    for (size_t u = 0; u < f.texGenEnabled.size(); ++u)
      ctx.texture.env.gen[u].enabled = f.texGenEnabled[u];
  }
  if (mask & GL_COLOR_BUFFER_BIT) {
    const GLenum readBuffer = ctx.colorBuffer.readBuffer;
    ctx.colorBuffer = f.colorBuffer;
    ctx.colorBuffer.readBuffer = readBuffer;
  }
  if (mask & GL_PIXEL_MODE_BIT) ctx.colorBuffer.readBuffer = f.readBuffer;
  if (mask & GL_HINT_BIT) ctx.hints = f.hints;
  if (mask & GL_SCISSOR_BIT) ctx.scissor = f.scissor;
  if (mask & GL_LIST_BIT) ctx.lists.base = f.listBase;
  if (mask & GL_TEXTURE_BIT) {
    ctx.transform.activeTexture = f.activeTexture;
    ctx.texture.env = f.textureEnv;
  }
  if (mask & GL_MULTISAMPLE_BIT) ctx.multisample = f.multisample;
  ctx.attribStack.pop_back();
  ctx.dirty |= kDirtyAll & ~static_cast<uint32_t>(kDirtyFramebuffer);
}

}  // namespace softgl::state
