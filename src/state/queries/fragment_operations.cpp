// Fog, colour sum, alpha test, stencil reference, blending, logic op and
// point parameters (GL 1.5 tables 6.10, 6.12, 6.19, 6.20).
#include <algorithm>

#include "state/queries/value.hpp"

namespace softgl::state {

QueryResult queryFragmentOps(Context& ctx, GLenum pname) {
  const FragmentOpsState& s = ctx.fragmentOps;
  const FogState& f = s.fog;
  const BlendState& b = s.blend;
  const PointParameterState& pp = s.pointParams;
  switch (pname) {
    case GL_FOG_MODE:
      return integer(f.mode);
    case GL_FOG_DENSITY:
      return real(f.density);
    case GL_FOG_START:
      return real(f.start);
    case GL_FOG_END:
      return real(f.end);
    case GL_FOG_INDEX:
      return real(f.index);
    case GL_FOG_COLOR:
      return vec(QueryKind::Normalized, f.color);
    case GL_FOG_COORDINATE_SOURCE:
      return integer(f.coordSource);
    case GL_ALPHA_TEST_FUNC:
      return integer(s.alpha.func);
    case GL_ALPHA_TEST_REF:
      return makeValue(QueryKind::Normalized, {s.alpha.ref});
    case GL_BLEND_SRC:
    case GL_BLEND_SRC_RGB:
      return integer(b.srcRGB);
    case GL_BLEND_DST:
    case GL_BLEND_DST_RGB:
      return integer(b.dstRGB);
    case GL_BLEND_SRC_ALPHA:
      return integer(b.srcAlpha);
    case GL_BLEND_DST_ALPHA:
      return integer(b.dstAlpha);
    case GL_BLEND_EQUATION:
      return integer(b.equation);
    case GL_BLEND_COLOR:
      return vec(QueryKind::Normalized, b.color);
    case GL_LOGIC_OP_MODE:
      return integer(s.logicOp.op);
    case GL_POINT_SIZE_MIN:
      return real(pp.sizeMin);
    case GL_POINT_SIZE_MAX:
      return real(pp.sizeMax);
    case GL_POINT_FADE_THRESHOLD_SIZE:
      return real(pp.fadeThreshold);
    case GL_POINT_DISTANCE_ATTENUATION:
      return vec(QueryKind::Float, pp.distanceAttenuation);
    default:
      return std::nullopt;
  }
}

}  // namespace softgl::state
