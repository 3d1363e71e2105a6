// Current values and transformation state (GL 1.5 tables 6.5, 6.9).
#include "state/queries/value.hpp"

namespace softgl::state {

namespace {
const MatrixStack& textureStack(const Context& ctx) {
  return ctx.transform.texture[static_cast<size_t>(ctx.transform.activeTexture)];
}
double depth(const MatrixStack& s) {
  return static_cast<double>(s.stack.size());
}
}  // namespace

QueryResult queryCurrent(Context& ctx, GLenum pname) {
  const CurrentState& cur = ctx.current;
  const TransformState& t = ctx.transform;
  switch (pname) {
    case GL_CURRENT_COLOR:
      return vec(QueryKind::Normalized, cur.color);
    case GL_CURRENT_SECONDARY_COLOR:
      return vec(QueryKind::Normalized, cur.secondaryColor);
    case GL_CURRENT_INDEX:
      return real(cur.index);
    case GL_CURRENT_NORMAL:
      return vec(QueryKind::Normalized, cur.normal);
    case GL_CURRENT_TEXTURE_COORDS:
      // The active (server) texture unit's, as for the texture matrix.
      return vec(QueryKind::Float, cur.texcoord[static_cast<size_t>(t.activeTexture)]);
    case GL_CURRENT_FOG_COORDINATE:
      return real(cur.fogCoord);
    case GL_EDGE_FLAG:
      return boolean(cur.edgeFlag);

    case GL_MATRIX_MODE:
      return integer(t.matrixMode);
    case GL_ACTIVE_TEXTURE:
      return integer(GL_TEXTURE0 + t.activeTexture);
    case GL_MODELVIEW_MATRIX:
      return matrix(t.modelview.top(), false);
    case GL_PROJECTION_MATRIX:
      return matrix(t.projection.top(), false);
    case GL_TEXTURE_MATRIX:
      return matrix(textureStack(ctx).top(), false);
    case GL_TRANSPOSE_MODELVIEW_MATRIX:
      return matrix(t.modelview.top(), true);
    case GL_TRANSPOSE_PROJECTION_MATRIX:
      return matrix(t.projection.top(), true);
    case GL_TRANSPOSE_TEXTURE_MATRIX:
      return matrix(textureStack(ctx).top(), true);
    case GL_MODELVIEW_STACK_DEPTH:
      return integer(depth(t.modelview));
    case GL_PROJECTION_STACK_DEPTH:
      return integer(depth(t.projection));
    case GL_TEXTURE_STACK_DEPTH:
      return integer(depth(textureStack(ctx)));

    case GL_VIEWPORT: {
      const ViewportState& v = ctx.viewport;
      return makeValue(QueryKind::Integer,
                       {double(v.x), double(v.y), double(v.width), double(v.height)});
    }
    case GL_DEPTH_RANGE:
      return makeValue(QueryKind::Normalized, {ctx.viewport.depthNear, ctx.viewport.depthFar});
    default:
      return std::nullopt;
  }
}

}  // namespace softgl::state
