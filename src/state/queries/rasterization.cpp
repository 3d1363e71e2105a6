// Rasterization state (GL 1.5 table 6.13): points, lines and polygons.
#include "state/queries/value.hpp"

namespace softgl::state {

QueryResult queryRaster(Context& ctx, GLenum pname) {
  const PolygonState& p = ctx.polygon;
  switch (pname) {
    case GL_POINT_SIZE:
      return real(ctx.point.size);
    case GL_LINE_WIDTH:
      return real(ctx.line.width);
    case GL_LINE_STIPPLE_PATTERN:
      return integer(ctx.line.stipplePattern);
    case GL_LINE_STIPPLE_REPEAT:
      return integer(ctx.line.stippleFactor);
    case GL_CULL_FACE_MODE:
      return integer(p.cullFace);
    case GL_FRONT_FACE:
      return integer(p.frontFace);
    case GL_POLYGON_MODE:
      return makeValue(QueryKind::Integer, {double(p.modeFront), double(p.modeBack)});
    case GL_POLYGON_OFFSET_FACTOR:
      return real(p.offsetFactor);
    case GL_POLYGON_OFFSET_UNITS:
      return real(p.offsetUnits);
    default:
      return std::nullopt;
  }
}

}  // namespace softgl::state
