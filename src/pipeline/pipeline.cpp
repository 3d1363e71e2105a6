#include "pipeline/pipeline.hpp"

#include <algorithm>
#include <cmath>

#include "pipeline/assembly.hpp"
#include "pipeline/fog.hpp"
#include "pipeline/lighting.hpp"
#include "pipeline/primitive_output.hpp"
#include "pipeline/shaded_point.hpp"
#include "pipeline/shaded_vertices.hpp"
#include "pipeline/texcoords.hpp"
#include "pipeline/vertex_transform.hpp"

namespace softgl::pipeline {

namespace {

// Hands the pipeline's primitives to the rasterizer.
class RasterizerSink final : public PrimitiveSink {
 public:
  explicit RasterizerSink(raster::Rasterizer& r) : r_(r) {}
  void triangle(const raster::Vertex& a, const raster::Vertex& b, const raster::Vertex& c,
                float depthOffset) override {
    r_.triangle(a, b, c, depthOffset);
  }
  void line(const raster::Vertex& a, const raster::Vertex& b, float depthOffset) override {
    r_.line(a, b, depthOffset);
  }
  void point(const raster::Vertex& p, float depthOffset) override { r_.point(p, depthOffset); }
  void resetLineStipple() override { r_.resetLineStipple(); }

 private:
  raster::Rasterizer& r_;
};

// GL 1.4 §3.3: derived point sizes from the eye distance of each vertex.
void setPointSizes(const VertexPlan& plan, ShadedVertices& sv) {
  const glm::vec3 k = plan.pointDistanceAttenuation;
  const std::size_t n = sv.count;
  const bool haveEye = sv.eye.size() == n;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = haveEye ? glm::length(glm::dvec3(sv.eye[i])) : 0.0;
    const double q = double{k.x} + double{k.y} * d + double{k.z} * d * d;
    double size = q > 0 ? double{plan.pointSize} / std::sqrt(q) : double{plan.pointSizeMax};
    if (!std::isfinite(size)) size = plan.pointSizeMax;
    sv.win[i].pointSize =
        static_cast<float>(std::clamp(size, double{plan.pointSizeMin}, double{plan.pointSizeMax}));
  }
}

}  // namespace

struct Pipeline::Impl {
  ShadedVertices sv;
  LightingScratch lightScratch;
  Assembly assembly;
  OutputScratch output;
  TexCoordScratch texScratch;

  void draw(const VertexPlan& plan, Primitive prim, const VertexBatch& batch, PrimitiveSink& sink);
  void shade(const VertexPlan& plan, const VertexBatch& batch);
};

void Pipeline::ImplDeleter::operator()(Impl* p) const {
  delete p;
}

// Colours (lit or passed through), texture coordinates and window positions
// into sv.win; back colours when two-sided lighting is on.
void Pipeline::Impl::shade(const VertexPlan& plan, const VertexBatch& batch) {
  const std::size_t n = batch.size();
  sv.win.ensure(n);
  sv.twoSided = plan.lighting && plan.twoSide;
  if (plan.lighting) {
    if (sv.twoSided) sv.lit.face[1].ensure(n);
    const ColorTarget faces[2] = {colorTarget(sv.win.data()), colorTarget(sv.lit.face[1].data())};
    lightVertices(plan, batch, sv.eye, lightScratch, faces);
  } else if (batch.color.size() == n) {
    const bool haveSecondary = batch.secondaryColor.size() == n;
    for (std::size_t i = 0; i < n; ++i) {
      const glm::vec4& c = batch.color[i];
      const glm::vec3 s = haveSecondary ? batch.secondaryColor[i] : glm::vec3(0.0f);
      setColors(sv.win[i],
                glm::vec4(clampColor(c.r), clampColor(c.g), clampColor(c.b), clampColor(c.a)),
                glm::vec3(clampColor(s.r), clampColor(s.g), clampColor(s.b)));
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) setColors(sv.win[i], glm::vec4(1.0f), glm::vec3(0.0f));
  }
  setFog(plan.fog, batch, sv);
  if (plan.pointAttenuation) setPointSizes(plan, sv);
  // Only the live units' coordinates: the rasterizer reads no others.
  if (plan.texcoord.liveUnits) texCoordVertices(plan, batch, sv.eye, texScratch, sv.win.data());
  windowVertices(plan, sv);
}

void Pipeline::Impl::draw(const VertexPlan& plan, Primitive prim, const VertexBatch& batch,
                          PrimitiveSink& sink) {
  const std::size_t n = batch.size();
  if (n == 0) return;
  const bool needEye = (plan.lighting && lightingNeedsEye(plan)) || plan.clipPlaneMask != 0 ||
                       plan.texcoord.needEye || plan.pointAttenuation ||
                       (plan.fog.enabled && !plan.fog.fromCoordinate);
  transformVertices(plan, batch, needEye, sv);
  shade(plan, batch);
  assemble(prim, uint32_t(n), assembly, batch.continuation);
  PrimitiveOutput out(plan, sv, batch.edgeFlag, sink, output);
  for (uint32_t i : assembly.points) out.point(i);
  for (const LineRef& l : assembly.lines) out.line(l);
  const uint32_t* indices = assembly.polygonIndices();
  for (const PolygonRef& p : assembly.polygons) out.polygon(indices + p.first, p);
}

void Pipeline::drawTo(const VertexPlan& plan, Primitive prim, const VertexBatch& batch,
                      PrimitiveSink& sink) {
  if (!impl_) impl_.reset(new Impl);
  impl_->draw(plan, prim, batch, sink);
}

void Pipeline::shadePoint(const VertexPlan& plan, const VertexBatch& batch, ShadedPoint& out) {
  out.visible = false;
  if (batch.size() == 0) return;
  if (!impl_) impl_.reset(new Impl);
  Impl& p = *impl_;
  // The raster position keeps every unit's coordinates after texgen and the
  // texture matrix (GL 1.5 §2.13), textured or not: every unit is read.
  VertexPlan all = plan;
  selectCoordUnits(all.texcoord, uint8_t((1u << kMaxTextureUnits) - 1));
  transformVertices(all, batch, true, p.sv);
  p.shade(all, batch);
  out.outcode = p.sv.outcode[0];
  out.visible = out.outcode == 0;
  out.win = p.sv.win[0];
  out.clip = p.sv.clip(0);
  out.eye = p.sv.eye.empty() ? glm::dvec4(0.0) : p.sv.eye[0];
}

void Pipeline::draw(const VertexPlan& plan, Primitive prim, const VertexBatch& batch,
                    raster::Rasterizer& rast) {
  RasterizerSink sink(rast);
  drawTo(plan, prim, batch, sink);
}

}  // namespace softgl::pipeline
