// Per-fragment operations, framebuffer control and hints (GL 1.5 tables
// 6.17, 6.18, 6.25).
#include <algorithm>

#include "state/queries/value.hpp"

namespace softgl::state {

QueryResult queryFragment(Context& ctx, GLenum pname) {
  const StencilState& s = ctx.stencil;
  const ColorBufferState& cb = ctx.colorBuffer;
  const HintState& h = ctx.hints;
  switch (pname) {
    case GL_SCISSOR_BOX: {
      const ScissorState& sc = ctx.scissor;
      return makeValue(QueryKind::Integer,
                       {double(sc.x), double(sc.y), double(sc.width), double(sc.height)});
    }
    case GL_DEPTH_FUNC:
      return integer(ctx.depth.func);
    case GL_DEPTH_WRITEMASK:
      return boolean(ctx.depth.mask);
    case GL_DEPTH_CLEAR_VALUE:
      return makeValue(QueryKind::Normalized, {ctx.depth.clear});

    case GL_STENCIL_FUNC:
      return integer(s.func);
    case GL_STENCIL_REF: {  // clamped to the buffer's range (GL 1.5 §4.1.5)
      const int bits = ctx.framebuffer ? ctx.framebuffer->stencil.bits : ctx.config.stencilBits;
      const int top = bits >= 31 ? 0x7FFFFFFF : (1 << bits) - 1;
      return integer(std::clamp(s.ref, 0, top));
    }
    case GL_STENCIL_VALUE_MASK:
      return integer(s.valueMask);
    case GL_STENCIL_FAIL:
      return integer(s.fail);
    case GL_STENCIL_PASS_DEPTH_FAIL:
      return integer(s.zfail);
    case GL_STENCIL_PASS_DEPTH_PASS:
      return integer(s.zpass);
    case GL_STENCIL_WRITEMASK:
      return integer(s.writeMask);
    case GL_STENCIL_CLEAR_VALUE:
      return integer(s.clear);

    case GL_COLOR_WRITEMASK: {
      const auto& m = cb.colorMask;
      return makeValue(QueryKind::Boolean,
                       {double(m[0]), double(m[1]), double(m[2]), double(m[3])});
    }
    case GL_COLOR_CLEAR_VALUE:
      return vec(QueryKind::Normalized, cb.clearColor);
    case GL_INDEX_CLEAR_VALUE:
      return real(cb.clearIndex);
    case GL_INDEX_WRITEMASK:
      return integer(cb.indexMask);
    case GL_DRAW_BUFFER:
      return integer(cb.drawBuffer);
    case GL_READ_BUFFER:
      return integer(cb.readBuffer);
    case GL_ACCUM_CLEAR_VALUE:
      return vec(QueryKind::Normalized, ctx.accum.clear);

    case GL_PERSPECTIVE_CORRECTION_HINT:
      return integer(h.perspectiveCorrection);
    case GL_POINT_SMOOTH_HINT:
      return integer(h.pointSmooth);
    case GL_LINE_SMOOTH_HINT:
      return integer(h.lineSmooth);
    case GL_POLYGON_SMOOTH_HINT:
      return integer(h.polygonSmooth);
    case GL_FOG_HINT:
      return integer(h.fog);
    case GL_TEXTURE_COMPRESSION_HINT:
      return integer(h.textureCompression);
    case GL_GENERATE_MIPMAP_HINT:
      return integer(h.generateMipmap);
    default:
      return std::nullopt;
  }
}

}  // namespace softgl::state
