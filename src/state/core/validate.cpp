// validate(): GL state -> the immutable plans the pipeline and the rasterizer
// read. Each section runs only when a dirty bit says its inputs changed.
#include <algorithm>
#include <cmath>

#include "state/core/finite.hpp"
#include "state/core/validate.hpp"

namespace softgl::state {

namespace {

pipeline::Face faceOf(GLenum face) {
  return face == GL_FRONT  ? pipeline::Face::Front
         : face == GL_BACK ? pipeline::Face::Back
                           : pipeline::Face::FrontAndBack;
}

pipeline::PolygonMode polygonModeOf(GLenum mode) {
  return mode == GL_POINT  ? pipeline::PolygonMode::Point
         : mode == GL_LINE ? pipeline::PolygonMode::Line
                           : pipeline::PolygonMode::Fill;
}

pipeline::ColorMaterialMode colorMaterialModeOf(GLenum mode) {
  switch (mode) {
    case GL_AMBIENT:
      return pipeline::ColorMaterialMode::Ambient;
    case GL_DIFFUSE:
      return pipeline::ColorMaterialMode::Diffuse;
    case GL_SPECULAR:
      return pipeline::ColorMaterialMode::Specular;
    case GL_EMISSION:
      return pipeline::ColorMaterialMode::Emission;
    default:
      return pipeline::ColorMaterialMode::AmbientAndDiffuse;
  }
}

raster::CompareFunc compareFuncOf(GLenum func) {
  // GL_NEVER..GL_ALWAYS are consecutive and in CompareFunc's order.
  return static_cast<raster::CompareFunc>(func - GL_NEVER);
}

}  // namespace

// Inverse transpose of the upper 3x3. For a singular matrix (no inverse) the
// cofactor matrix is used: it equals det * inverse-transpose where that
// exists, so it gives the limit normal direction and stays finite.
glm::mat3 normalMatrixOf(const glm::dmat4& modelview) {
  const glm::dmat3 m(modelview);
  glm::dmat3 cof;
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) {
      const int c1 = (c + 1) % 3, c2 = (c + 2) % 3, r1 = (r + 1) % 3, r2 = (r + 2) % 3;
      cof[c][r] = m[c1][r1] * m[c2][r2] - m[c2][r1] * m[c1][r2];
    }
  }
  const double det = m[0][0] * cof[0][0] + m[0][1] * cof[0][1] + m[0][2] * cof[0][2];
  if (det != 0.0 && std::isfinite(det)) {
    const glm::dmat3 n = cof / det;
    if (allFinite(n)) return glm::mat3(n);
  }
  return allFinite(cof) ? glm::mat3(cof) : glm::mat3(1.0f);
}

namespace {

// GL 1.5 §3.9: with lighting the colour sum always applies, but the secondary
// colour is zero unless GL_SEPARATE_SPECULAR_COLOR; without lighting
// GL_COLOR_SUM adds the current/array secondary colour.
bool colorSumOn(const Context& ctx) {
  if (ctx.lighting.enabled) return ctx.lighting.colorControl == GL_SEPARATE_SPECULAR_COLOR;
  return ctx.fragmentOps.fog.colorSum;
}

void buildTransform(Context& ctx, pipeline::VertexPlan& vp) {
  const TransformState& t = ctx.transform;
  vp.modelview = glm::mat4(t.modelview.top());
  vp.projection = glm::mat4(t.projection.top());
  vp.normalMatrix = normalMatrixOf(t.modelview.top());
  vp.normalMode = t.normalize       ? pipeline::NormalMode::Normalize
                  : t.rescaleNormal ? pipeline::NormalMode::Rescale
                                    : pipeline::NormalMode::AsIs;
  // GL 1.5 §2.11.3: f = 1 / |third row of M^-1| = 1 / |third column of M^-T|.
  const float len = glm::length(vp.normalMatrix[2]);
  vp.rescaleFactor = len > 0.0f && std::isfinite(len) ? 1.0f / len : 1.0f;
  vp.clipPlaneMask = 0;
  for (int i = 0; i < kMaxClipPlanes; ++i) {
    if (!t.clipPlaneEnabled[static_cast<size_t>(i)]) continue;
    vp.clipPlaneMask |= static_cast<uint8_t>(1u << i);
    vp.clipPlanes[static_cast<size_t>(i)] = glm::vec4(t.clipPlaneEye[static_cast<size_t>(i)]);
  }
}

void buildLighting(Context& ctx, pipeline::VertexPlan& vp) {
  const LightingState& ls = ctx.lighting;
  vp.lighting = ls.enabled;
  vp.numLights = 0;
  if (!ls.enabled) return;
  for (const Light& l : ls.lights) {
    if (!l.enabled) continue;
    pipeline::LightPlan& p = vp.lights[static_cast<size_t>(vp.numLights++)];
    p.ambient = l.ambient;
    p.diffuse = l.diffuse;
    p.specular = l.specular;
    p.positionEye = l.positionEye;
    p.spotDirectionEye = l.spotDirectionEye;
    p.spotExponent = l.spotExponent;
    p.spotCutoffDeg = l.spotCutoff;
    p.spotCosCutoff = l.spotCutoff == 180.0f
                          ? -1.0f
                          : static_cast<float>(std::cos(glm::radians(double{l.spotCutoff})));
    p.constantAttenuation = l.constantAttenuation;
    p.linearAttenuation = l.linearAttenuation;
    p.quadraticAttenuation = l.quadraticAttenuation;
  }
  vp.material = ls.material;
  vp.lightModelAmbient = ls.modelAmbient;
  vp.localViewer = ls.localViewer;
  vp.twoSide = ls.twoSide;
  vp.separateSpecular = ls.colorControl == GL_SEPARATE_SPECULAR_COLOR;
  vp.colorMaterial = ls.colorMaterialEnabled;
  vp.colorMaterialFace = faceOf(ls.colorMaterialFace);
  vp.colorMaterialMode = colorMaterialModeOf(ls.colorMaterialMode);
}

void buildPrimitive(Context& ctx, pipeline::VertexPlan& vp, raster::PrimitivePlan& pp) {
  const PolygonState& poly = ctx.polygon;
  vp.flatShade = pp.flatShade = ctx.lighting.shadeModel == GL_FLAT;
  vp.cullEnabled = poly.cullEnabled;
  vp.cullFace = faceOf(poly.cullFace);
  vp.frontFaceCCW = poly.frontFace == GL_CCW;
  vp.polygonModeFront = polygonModeOf(poly.modeFront);
  vp.polygonModeBack = polygonModeOf(poly.modeBack);
  vp.offsetPoint = poly.offsetPoint;
  vp.offsetLine = poly.offsetLine;
  vp.offsetFill = poly.offsetFill;
  vp.offsetFactor = poly.offsetFactor;
  vp.offsetUnits = poly.offsetUnits;

  pp.perspective = ctx.hints.perspectiveCorrection != GL_FASTEST;
  // GL 1.4 §3.3: the derived size is clamped to [POINT_SIZE_MIN, POINT_SIZE_MAX],
  // then to what the rasterizer supports.
  const PointParameterState& ptp = ctx.fragmentOps.pointParams;
  const float lo = std::clamp(ptp.sizeMin, kMinPointSize, kMaxPointSize);
  const float hi = std::clamp(ptp.sizeMax, lo, kMaxPointSize);
  pp.pointSize = std::clamp(ctx.point.size, lo, hi);
  vp.pointAttenuation = ptp.distanceAttenuation != glm::vec3(1, 0, 0);
  vp.pointDistanceAttenuation = ptp.distanceAttenuation;
  vp.pointSize = ctx.point.size;
  vp.pointSizeMin = lo;
  vp.pointSizeMax = hi;
  pp.pointSizePerVertex = vp.pointAttenuation;
  pp.pointSmooth = ctx.point.smooth;
  pp.lineSmooth = ctx.line.smooth;
  pp.polygonSmooth = poly.smooth;
  pp.polygonSmoothExact = ctx.hints.polygonSmooth != GL_FASTEST;
  pp.lineWidth = std::clamp(ctx.line.width, kMinLineWidth, kMaxLineWidth);
  pp.lineStipple = ctx.line.stippleEnabled;
  pp.lineStippleFactor = ctx.line.stippleFactor;
  pp.lineStipplePattern = ctx.line.stipplePattern;
  pp.polygonStipple = poly.stippleEnabled;
  for (size_t row = 0; row < 32; ++row) {
    const uint8_t* b = &poly.stipple[row * 4];
    pp.polygonStipplePattern[row] =
        uint32_t{b[0]} << 24 | uint32_t{b[1]} << 16 | uint32_t{b[2]} << 8 | uint32_t{b[3]};
  }
  // Primary colour, plus the secondary colour when the colour sum reads it and
  // the fog coordinate (slot kFog, after the secondary) for fog.
  pp.varyingCount = ctx.fragmentOps.fog.enabled ? raster::kFog + 1
                    : colorSumOn(ctx)           ? raster::kSecondaryB + 1
                                                : raster::kColorA + 1;
  pp.varyingCount = std::max(pp.varyingCount, textureVaryings(ctx.fragmentPlan.texture.liveUnits));
}

void buildViewport(Context& ctx, pipeline::VertexPlan& vp) {
  vp.viewportX = ctx.viewport.x;
  vp.viewportY = ctx.viewport.y;
  vp.viewportW = ctx.viewport.width;
  vp.viewportH = ctx.viewport.height;
  vp.depthNear = ctx.viewport.depthNear;
  vp.depthFar = ctx.viewport.depthFar;
}

void buildFragment(Context& ctx, raster::FragmentPlan& fp) {
  const int depthBits = ctx.framebuffer ? ctx.framebuffer->depth.bits : 0;
  fp.scissorTest = ctx.scissor.enabled;
  fp.scissor = {ctx.scissor.x, ctx.scissor.y, ctx.scissor.width, ctx.scissor.height};
  // Without a depth buffer the depth test always passes and nothing is written.
  fp.depthTest = ctx.depth.test && depthBits > 0;
  fp.depthFunc = compareFuncOf(ctx.depth.func);
  fp.depthWrite = ctx.depth.mask;
  fp.colorMask = ctx.colorBuffer.colorMask;
  fp.colorSum = colorSumOn(ctx);
  if (ctx.colorBuffer.drawBuffer == GL_NONE) fp.colorMask = {false, false, false, false};
}

}  // namespace

void validate(Context& ctx) {
  uint32_t d = ctx.dirty;
  if (!d) return;
  // Lighting decides the colour sum, which the raster plans carry.
  if ((d & kDirtyLighting) && colorSumOn(ctx) != ctx.fragmentPlan.colorSum)
    d |= kDirtyPrimitive | kDirtyFragment;
  pipeline::VertexPlan& vp = ctx.vertexPlan;
  // Texture plans first: the live units decide the interpolated varyings.
  if (d & (kDirtyTexture | kDirtyTransform)) {
    const uint8_t live = ctx.fragmentPlan.texture.liveUnits;
    buildTexturePlans(ctx, vp, ctx.fragmentPlan);
    if (ctx.fragmentPlan.texture.liveUnits != live) d |= kDirtyPrimitive;
  }
  if (d & kDirtyTransform) buildTransform(ctx, vp);
  if (d & kDirtyLighting) buildLighting(ctx, vp);
  if (d & kDirtyPrimitive) buildPrimitive(ctx, vp, ctx.primitivePlan);
  if (d & kDirtyViewport) buildViewport(ctx, vp);
  if (d & (kDirtyFragment | kDirtyFramebuffer)) buildFragment(ctx, ctx.fragmentPlan);
  if (d & (kDirtyFragment | kDirtyFramebuffer)) buildFragmentOps(ctx, vp, ctx.fragmentPlan);
  if (d & kDirtyFramebuffer) vp.depthBits = ctx.framebuffer ? ctx.framebuffer->depth.bits : 0;
  ctx.dirty = 0;
  if (ctx.framebuffer) {
    if (d & (kDirtyPrimitive | kDirtyFragment | kDirtyFramebuffer | kDirtyTexture))
      ctx.rasterizer.begin(ctx.primitivePlan, ctx.fragmentPlan, *ctx.framebuffer);
  } else {
    ctx.dirty = kDirtyFramebuffer;  // the rasterizer still needs begin() once bound
  }
}

}  // namespace softgl::state
