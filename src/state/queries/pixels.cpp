// Pixel transfer, pixel maps, zoom and the current raster position (GL 1.5
// tables 6.12, 6.17, 6.18).
#include "state/pixels/transfer.hpp"
#include "state/queries/value.hpp"

namespace softgl::state {

namespace {

QueryValue vec4(QueryKind kind, const std::array<float, 4>& v) {
  return makeValue(kind, {v[0], v[1], v[2], v[3]});
}

}  // namespace

QueryResult queryPixels(Context& ctx, GLenum pname) {
  const raster::PixelTransfer& t = ctx.pixel.transfer;
  const RasterPosition& rp = ctx.pixel.rasterPos;
  if (const float* s = transferScalar(t, pname)) return real(*s);
  if (pname >= GL_PIXEL_MAP_I_TO_I_SIZE && pname <= GL_PIXEL_MAP_A_TO_A_SIZE)
    return integer(static_cast<double>(t.maps[pname - GL_PIXEL_MAP_I_TO_I_SIZE].size()));
  switch (pname) {
    case GL_INDEX_SHIFT:
      return integer(t.indexShift);
    case GL_INDEX_OFFSET:
      return integer(t.indexOffset);
    case GL_MAP_COLOR:
      return boolean(t.mapColor);
    case GL_MAP_STENCIL:
      return boolean(t.mapStencil);
    case GL_MAX_PIXEL_MAP_TABLE:
      return integer(raster::kMaxPixelMapTable);
    case GL_ZOOM_X:
      return real(ctx.pixel.zoomX);
    case GL_ZOOM_Y:
      return real(ctx.pixel.zoomY);

    case GL_CURRENT_RASTER_POSITION:
      return vec4(QueryKind::Float, rp.window);
    case GL_CURRENT_RASTER_DISTANCE:
      return real(rp.distance);
    case GL_CURRENT_RASTER_COLOR:
      return vec4(QueryKind::Normalized, rp.color);
    case GL_CURRENT_RASTER_SECONDARY_COLOR:
      return vec4(QueryKind::Normalized, rp.secondaryColor);
    case GL_CURRENT_RASTER_INDEX:
      return real(rp.index);
    case GL_CURRENT_RASTER_TEXTURE_COORDS:
      // The active texture unit's, as GL_CURRENT_TEXTURE_COORDS.
      return vec4(QueryKind::Float,
                  rp.texcoord[static_cast<std::size_t>(ctx.transform.activeTexture)]);
    case GL_CURRENT_RASTER_POSITION_VALID:
      return boolean(rp.valid);
    default:
      return std::nullopt;
  }
}

}  // namespace softgl::state
