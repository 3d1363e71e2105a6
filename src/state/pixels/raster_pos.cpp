#include "state/pixels/raster_pos.hpp"

#include <cmath>

#include "pipeline/lighting.hpp"
#include "pipeline/shaded_point.hpp"
#include "pipeline/shaded_vertices.hpp"
#include "state/select_feedback/pixel_rects.hpp"
#include "state/core/gl_checks.hpp"

namespace softgl::state {

namespace {

std::array<float, 4> clamped(const glm::vec4& c) {
  using pipeline::clampColor;
  return {clampColor(c.r), clampColor(c.g), clampColor(c.b), clampColor(c.a)};
}

}  // namespace

void rasterPos(Context& ctx, float x, float y, float z, float w) {
  if (rejectInsideBeginEnd(ctx)) return;
  validate(ctx);
  // The batch is empty outside Begin/End: borrow it for the one vertex.
  pipeline::VertexBatch& b = ctx.batch;
  const CurrentState& cur = ctx.current;
  b.clear();
  b.position.emplace_back(x, y, z, w);
  b.color.push_back(cur.color);
  b.normal.push_back(cur.normal);
  for (std::size_t u = 0; u < b.texcoord.size(); ++u) b.texcoord[u].push_back(cur.texcoord[u]);
  b.edgeFlag.push_back(1);
  pipeline::ShadedPoint p;
  ctx.pipeline.shadePoint(ctx.vertexPlan, b, p);
  b.clear();

  RasterPosition& rp = ctx.pixel.rasterPos;
  // Clip coordinates (0, 0, 0, 0) satisfy -w <= x, y, z <= w: the position is
  // valid (GL 1.5 §2.13 clips it as a point), only the pipeline's w > 0 plane
  // rejects it. It maps to the viewport centre (no division by w = 0), as Mesa.
  constexpr uint16_t kOutMinW = uint16_t{1} << 6;  // the w >= kMinClipW plane
  const bool origin = p.outcode == kOutMinW && p.clip == glm::dvec4(0.0);
  rp.valid = p.visible || origin;
  if (!rp.valid) return;
  raster::Vertex v = p.win;
  if (origin) {
    const pipeline::VertexPlan& vp = ctx.vertexPlan;
    v.x = static_cast<float>(vp.viewportX + 0.5 * vp.viewportW);
    v.y = static_cast<float>(vp.viewportY + 0.5 * vp.viewportH);
    v.z = static_cast<float>(0.5 * (vp.depthNear + vp.depthFar));
  }
  rp.window = {v.x, v.y, v.z, static_cast<float>(p.clip.w)};
  // The eye distance, or with GL_FOG_COORDINATE_SOURCE = GL_FOG_COORDINATE
  // the current fog coordinate (GL 1.5 §2.13).
  rp.distance = ctx.fragmentOps.fog.coordSource == GL_FOG_COORDINATE
                    ? cur.fogCoord
                    : static_cast<float>(
                          std::sqrt(p.eye.x * p.eye.x + p.eye.y * p.eye.y + p.eye.z * p.eye.z));
  rp.color = {v.v[raster::kColorR], v.v[raster::kColorG], v.v[raster::kColorB],
              v.v[raster::kColorA]};
  if (ctx.lighting.enabled) {
    rp.secondaryColor = {v.v[raster::kSecondaryR], v.v[raster::kSecondaryG],
                         v.v[raster::kSecondaryB], 1.0f};
  } else {
    rp.secondaryColor = clamped(cur.secondaryColor);
  }
  // Contexts are RGBA: the raster index is not set (GL 1.5 §2.13 sets the
  // colour in RGBA mode, the index in colour index mode) and stays 1.
  for (std::size_t u = 0; u < rp.texcoord.size(); ++u)
    for (std::size_t k = 0; k < 4; ++k)
      rp.texcoord[u][k] = v.v[static_cast<std::size_t>(raster::kTexCoord0) + 4 * u + k];
  // A valid raster position is a selection hit at its window z (GL 1.5 §5.2).
  selectRasterPosHit(ctx, rp.window[2]);
}

void windowPos(Context& ctx, float x, float y, float z) {
  if (rejectInsideBeginEnd(ctx)) return;
  const CurrentState& cur = ctx.current;
  RasterPosition& rp = ctx.pixel.rasterPos;
  const double zc = z > 0.0f ? (z < 1.0f ? static_cast<double>(z) : 1.0) : 0.0;  // NaN -> 0
  const double n = ctx.viewport.depthNear, f = ctx.viewport.depthFar;
  rp.window = {x, y, static_cast<float>(n + zc * (f - n)), 1.0f};
  rp.valid = true;
  // GL 1.5 §2.13: the fog coordinate with GL_FOG_COORDINATE source, else 0.
  rp.distance = ctx.fragmentOps.fog.coordSource == GL_FOG_COORDINATE ? cur.fogCoord : 0.0f;
  rp.color = clamped(cur.color);
  rp.secondaryColor = clamped(cur.secondaryColor);
  for (std::size_t u = 0; u < rp.texcoord.size(); ++u)
    for (std::size_t k = 0; k < 4; ++k) rp.texcoord[u][k] = cur.texcoord[u][static_cast<int>(k)];
  // glWindowPos sets the same always-valid raster position (§2.13), so it
  // is a hit like glRasterPos (Mesa agrees).
  selectRasterPosHit(ctx, rp.window[2]);
}

}  // namespace softgl::state
