// validate(): the fragment operations after texturing (GL 1.5 §3.10-4.1) and
// the colour buffers drawn into. Disabled operations stay `enabled = false`
// and get no stage.
#include <algorithm>

#include "state/core/validate.hpp"

namespace softgl::state {
namespace {

raster::CompareFunc compareOf(GLenum func) {
  // GL_NEVER..GL_ALWAYS are consecutive and in CompareFunc's order.
  return static_cast<raster::CompareFunc>(func - GL_NEVER);
}

raster::StencilOp stencilOpOf(GLenum op) {
  switch (op) {
    case GL_ZERO:
      return raster::StencilOp::Zero;
    case GL_REPLACE:
      return raster::StencilOp::Replace;
    case GL_INCR:
      return raster::StencilOp::Incr;
    case GL_DECR:
      return raster::StencilOp::Decr;
    case GL_INVERT:
      return raster::StencilOp::Invert;
    case GL_INCR_WRAP:
      return raster::StencilOp::IncrWrap;
    case GL_DECR_WRAP:
      return raster::StencilOp::DecrWrap;
    default:
      return raster::StencilOp::Keep;
  }
}

raster::BlendFactor blendFactorOf(GLenum f) {
  using B = raster::BlendFactor;
  switch (f) {
    case GL_ZERO:
      return B::Zero;
    case GL_SRC_COLOR:
      return B::SrcColor;
    case GL_ONE_MINUS_SRC_COLOR:
      return B::OneMinusSrcColor;
    case GL_DST_COLOR:
      return B::DstColor;
    case GL_ONE_MINUS_DST_COLOR:
      return B::OneMinusDstColor;
    case GL_SRC_ALPHA:
      return B::SrcAlpha;
    case GL_ONE_MINUS_SRC_ALPHA:
      return B::OneMinusSrcAlpha;
    case GL_DST_ALPHA:
      return B::DstAlpha;
    case GL_ONE_MINUS_DST_ALPHA:
      return B::OneMinusDstAlpha;
    case GL_CONSTANT_COLOR:
      return B::ConstantColor;
    case GL_ONE_MINUS_CONSTANT_COLOR:
      return B::OneMinusConstantColor;
    case GL_CONSTANT_ALPHA:
      return B::ConstantAlpha;
    case GL_ONE_MINUS_CONSTANT_ALPHA:
      return B::OneMinusConstantAlpha;
    case GL_SRC_ALPHA_SATURATE:
      return B::SrcAlphaSaturate;
    default:
      return B::One;
  }
}

raster::BlendEquation blendEquationOf(GLenum e) {
  using E = raster::BlendEquation;
  switch (e) {
    case GL_FUNC_SUBTRACT:
      return E::Subtract;
    case GL_FUNC_REVERSE_SUBTRACT:
      return E::ReverseSubtract;
    case GL_MIN:
      return E::Min;
    case GL_MAX:
      return E::Max;
    default:
      return E::Add;
  }
}

raster::FogMode fogModeOf(GLenum m) {
  return m == GL_LINEAR ? raster::FogMode::Linear
         : m == GL_EXP2 ? raster::FogMode::Exp2
                        : raster::FogMode::Exp;
}

}  // namespace

uint8_t drawBuffersOf(const Context& ctx) {
  const raster::Framebuffer* fb = ctx.framebuffer;
  const bool back = fb && fb->doubleBuffered();
  switch (ctx.colorBuffer.drawBuffer) {
    case GL_NONE:
      return raster::kDrawNone;
    case GL_BACK:
    case GL_BACK_LEFT:
      return back ? raster::kDrawBack : raster::kDrawNone;
    case GL_FRONT_AND_BACK:
    case GL_LEFT:
      return back ? raster::kDrawFrontAndBack : raster::kDrawFront;
    default:  // GL_FRONT, GL_FRONT_LEFT
      return raster::kDrawFront;
  }
}

void buildFragmentOps(Context& ctx, pipeline::VertexPlan& vp, raster::FragmentPlan& fp) {
  const FragmentOpsState& s = ctx.fragmentOps;
  raster::FragmentOpsPlan& ops = fp.ops;

  const FogState& fog = s.fog;
  ops.fog.enabled = fog.enabled;
  ops.fog.perVertex = fog.enabled && ctx.hints.fog == GL_FASTEST;
  ops.fog.mode = fogModeOf(fog.mode);
  ops.fog.start = fog.start;
  ops.fog.end = fog.end;
  ops.fog.density = fog.density;
  ops.fog.color = {fog.color.r, fog.color.g, fog.color.b};
  pipeline::FogPlan& vf = vp.fog;
  vf.enabled = fog.enabled;
  vf.fromCoordinate = fog.coordSource == GL_FOG_COORDINATE;
  vf.perVertexFactor = ops.fog.perVertex;
  vf.mode = static_cast<uint8_t>(ops.fog.mode);
  vf.start = fog.start;
  vf.end = fog.end;
  vf.density = fog.density;

  ops.alpha.enabled = s.alpha.enabled && s.alpha.func != GL_ALWAYS;
  ops.alpha.func = compareOf(s.alpha.func);
  ops.alpha.ref = s.alpha.ref;

  const StencilState& st = ctx.stencil;
  const int stencilBits = ctx.framebuffer ? ctx.framebuffer->stencil.bits : 0;
  ops.stencil.enabled = st.test && stencilBits > 0;
  ops.stencil.func = compareOf(st.func);
  const int maxStencil = stencilBits >= 8 ? 255 : (1 << std::max(stencilBits, 0)) - 1;
  ops.stencil.ref = static_cast<uint8_t>(std::clamp(st.ref, 0, maxStencil));
  ops.stencil.valueMask = static_cast<uint8_t>(st.valueMask & 0xFFu);
  ops.stencil.writeMask = static_cast<uint8_t>(st.writeMask & 0xFFu);
  ops.stencil.fail = stencilOpOf(st.fail);
  ops.stencil.zfail = stencilOpOf(st.zfail);
  ops.stencil.zpass = stencilOpOf(st.zpass);

  const BlendState& b = s.blend;
  ops.logicOpEnabled = s.logicOp.colorEnabled;
  ops.logicOp = static_cast<raster::LogicOp>(s.logicOp.op - GL_CLEAR);
  ops.blend.enabled = b.enabled && !ops.logicOpEnabled;
  ops.blend.srcRGB = blendFactorOf(b.srcRGB);
  ops.blend.dstRGB = blendFactorOf(b.dstRGB);
  ops.blend.srcAlpha = blendFactorOf(b.srcAlpha);
  ops.blend.dstAlpha = blendFactorOf(b.dstAlpha);
  ops.blend.equation = blendEquationOf(b.equation);
  ops.blend.color = {b.color.r, b.color.g, b.color.b, b.color.a};

  ops.drawBuffers = drawBuffersOf(ctx);
}

}  // namespace softgl::state
