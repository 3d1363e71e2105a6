#include "state/pixels/rect_fragment.hpp"

#include "state/select_feedback/pixel_rects.hpp"

namespace softgl::state {

raster::Vertex rasterFragment(const RasterPosition& rp) {
  raster::Vertex v;
  v.x = rp.window[0];
  v.y = rp.window[1];
  v.z = rp.window[2];
  v.invW = 1.0f;
  for (std::size_t c = 0; c < 4; ++c) v.v[raster::kColorR + c] = rp.color[c];
  for (std::size_t c = 0; c < 3; ++c) v.v[raster::kSecondaryR + c] = rp.secondaryColor[c];
  v.v[raster::kFog] = rp.distance;
  for (std::size_t u = 0; u < rp.texcoord.size(); ++u)
    for (std::size_t k = 0; k < 4; ++k)
      v.v[static_cast<std::size_t>(raster::kTexCoord0) + 4 * u + k] = rp.texcoord[u][k];
  return v;
}

bool drawsPixelRect(Context& ctx, GLenum token) {
  if (rendersFragments(ctx)) return true;
  const RasterPosition& rp = ctx.pixel.rasterPos;
  raster::Vertex v = rasterFragment(rp);
  v.invW = 1.0f / rp.window[3];  // GL_4D_COLOR_TEXTURE reports the raster position's clip w
  feedbackPixelToken(ctx, token, v);
  return false;
}

void clampColors(float* rgba, std::size_t pixels) {
  for (std::size_t i = 0; i < 4 * pixels; ++i)
    rgba[i] = rgba[i] > 0.0f ? (rgba[i] < 1.0f ? rgba[i] : 1.0f) : 0.0f;
}

void drawPixelRect(Context& ctx, const raster::PixelRectDraw& d, raster::PixelRectSource& src) {
  if (!ctx.framebuffer) return;
  validate(ctx);
  ctx.rasterizer.pixelRect(d, src);
}

}  // namespace softgl::state
