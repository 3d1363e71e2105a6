#include "state/attrib/server_stack.hpp"

#include "state/core/enables.hpp"
#include "state/fragment/framebuffer_control.hpp"
#include "state/core/gl_checks.hpp"

namespace softgl::state {

// GL_MULTISAMPLE_BIT: with no multisample buffers its state is the enables
// (saved under GL_ENABLE_BIT) and the sample coverage value.

namespace {

void saveTextureEnables(const Context& ctx, AttribFrame& f) {
  for (size_t u = 0; u < f.textureEnabled.size(); ++u)
    f.textureEnabled[u] = ctx.texture.objects.units[u].enabled;
}

void saveTextureBindings(const Context& ctx, AttribFrame& f) {
  for (size_t u = 0; u < f.textureBound.size(); ++u) {
    f.textureBound[u] = ctx.texture.objects.units[u].bound;
    for (size_t t = 0; t < f.textureBound[u].size(); ++t)
      f.textureParams[u][t] = f.textureBound[u][t]->params;
  }
}

// Rebinds the saved objects and restores their parameters; an object deleted
// since the push is replaced by the default of its target.
void restoreTextureBindings(Context& ctx, const AttribFrame& f) {
  TextureObjectState& s = ctx.texture.objects;
  for (size_t u = 0; u < f.textureBound.size(); ++u) {
    for (size_t t = 0; t < f.textureBound[u].size(); ++t) {
      std::shared_ptr<TextureObject> obj = f.textureBound[u][t];
      bool alive = obj->name == 0;
      if (!alive) {
        const std::lock_guard<std::mutex> lock(s.names->mutex);
        const auto it = s.names->named.find(obj->name);
        alive = it != s.names->named.end() && it->second == obj;
      }
      if (!alive) obj = s.defaults[t];
      obj->params = f.textureParams[u][t];
      s.units[u].bound[t] = std::move(obj);
    }
  }
}

}  // namespace

void pushAttrib(Context& ctx, GLbitfield mask) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (static_cast<int>(ctx.attribStack.size()) >= kMaxAttribStackDepth)
    return ctx.setError(GL_STACK_OVERFLOW);
  AttribFrame& f = ctx.attribStack.emplace_back();
  f.mask = mask;
  if (mask & GL_CURRENT_BIT) {
    f.current = ctx.current;
    f.rasterPos = ctx.pixel.rasterPos;
  }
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
    saveTextureEnables(ctx, f);
  }
  if (mask & GL_COLOR_BUFFER_BIT) f.colorBuffer = ctx.colorBuffer;
  if (mask & GL_PIXEL_MODE_BIT) {
    f.readBuffer = ctx.colorBuffer.readBuffer;
    f.pixelTransfer = ctx.pixel.transfer;
    f.zoomX = ctx.pixel.zoomX;
    f.zoomY = ctx.pixel.zoomY;
  }
  if (mask & GL_HINT_BIT) f.hints = ctx.hints;
  if (mask & GL_SCISSOR_BIT) f.scissor = ctx.scissor;
  if (mask & GL_LIST_BIT) f.listBase = ctx.lists.base;
  if (mask & GL_TEXTURE_BIT) {
    f.activeTexture = ctx.transform.activeTexture;
    f.textureEnv = ctx.texture.env;
    saveTextureEnables(ctx, f);
    saveTextureBindings(ctx, f);
  }
  if (mask & (GL_FOG_BIT | GL_COLOR_BUFFER_BIT | GL_POINT_BIT)) f.fragmentOps = ctx.fragmentOps;
  if (mask & GL_EVAL_BIT) f.eval = ctx.evaluators.attribs;
  if (mask & GL_MULTISAMPLE_BIT) f.multisample = ctx.multisample;
}

void popAttrib(Context& ctx) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (ctx.attribStack.empty()) return ctx.setError(GL_STACK_UNDERFLOW);
  const AttribFrame& f = ctx.attribStack.back();
  const GLbitfield mask = f.mask;
  if (mask & GL_CURRENT_BIT) {
    ctx.current = f.current;
    ctx.pixel.rasterPos = f.rasterPos;
  }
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
  if (mask & (GL_ENABLE_BIT | GL_TEXTURE_BIT)) {
    for (size_t u = 0; u < f.textureEnabled.size(); ++u)
      ctx.texture.objects.units[u].enabled = f.textureEnabled[u];
  }
  if (mask & GL_COLOR_BUFFER_BIT) {
    const GLenum readBuffer = ctx.colorBuffer.readBuffer;
    ctx.colorBuffer = f.colorBuffer;
    ctx.colorBuffer.readBuffer = readBuffer;
  }
  if (mask & GL_PIXEL_MODE_BIT) {
    ctx.colorBuffer.readBuffer = f.readBuffer;
    static_cast<raster::PixelTransferModes&>(ctx.pixel.transfer) = f.pixelTransfer;
    ctx.pixel.zoomX = f.zoomX;
    ctx.pixel.zoomY = f.zoomY;
  }
  if (mask & GL_HINT_BIT) ctx.hints = f.hints;
  if (mask & GL_SCISSOR_BIT) ctx.scissor = f.scissor;
  if (mask & GL_LIST_BIT) ctx.lists.base = f.listBase;
  if (mask & GL_EVAL_BIT) ctx.evaluators.attribs = f.eval;
  if (mask & GL_TEXTURE_BIT) {
    ctx.transform.activeTexture = f.activeTexture;
    ctx.texture.env = f.textureEnv;
    restoreTextureBindings(ctx, f);
  }
  FragmentOpsState& ops = ctx.fragmentOps;
  if (mask & GL_FOG_BIT) ops.fog = f.fragmentOps.fog;
  if (mask & GL_COLOR_BUFFER_BIT) {
    ops.alpha = f.fragmentOps.alpha;
    ops.blend = f.fragmentOps.blend;
    ops.logicOp = f.fragmentOps.logicOp;
  }
  if (mask & GL_POINT_BIT) ops.pointParams = f.fragmentOps.pointParams;
  if (mask & (GL_PIXEL_MODE_BIT | GL_COLOR_BUFFER_BIT)) syncReadBuffer(ctx);
  if (mask & GL_MULTISAMPLE_BIT) ctx.multisample = f.multisample;
  ctx.attribStack.pop_back();
  ctx.dirty |= kDirtyAll & ~static_cast<uint32_t>(kDirtyFramebuffer);
}

}  // namespace softgl::state
