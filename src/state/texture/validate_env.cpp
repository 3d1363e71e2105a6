// validate(): the environment of each live unit (raster::TexEnvPlan) and the
// texture coordinate work of the vertex stage (pipeline::TexCoordPlan).
// Called by buildTexturePlans once liveUnits and the base formats are known.
#include "pipeline/texcoords.hpp"
#include "state/core/validate.hpp"

namespace softgl::state {

namespace {

raster::TexEnvMode modeOf(GLenum m) {
  switch (m) {
    case GL_REPLACE:
      return raster::TexEnvMode::Replace;
    case GL_DECAL:
      return raster::TexEnvMode::Decal;
    case GL_BLEND:
      return raster::TexEnvMode::Blend;
    case GL_ADD:
      return raster::TexEnvMode::Add;
    case GL_COMBINE:
      return raster::TexEnvMode::Combine;
    default:
      return raster::TexEnvMode::Modulate;
  }
}

raster::CombineFunc funcOf(GLenum f) {
  switch (f) {
    case GL_REPLACE:
      return raster::CombineFunc::Replace;
    case GL_ADD:
      return raster::CombineFunc::Add;
    case GL_ADD_SIGNED:
      return raster::CombineFunc::AddSigned;
    case GL_INTERPOLATE:
      return raster::CombineFunc::Interpolate;
    case GL_SUBTRACT:
      return raster::CombineFunc::Subtract;
    case GL_DOT3_RGB:
      return raster::CombineFunc::Dot3Rgb;
    case GL_DOT3_RGBA:
      return raster::CombineFunc::Dot3Rgba;
    default:
      return raster::CombineFunc::Modulate;
  }
}

raster::CombineOperand operandOf(GLenum o) {
  switch (o) {
    case GL_ONE_MINUS_SRC_COLOR:
      return raster::CombineOperand::OneMinusSrcColor;
    case GL_SRC_ALPHA:
      return raster::CombineOperand::SrcAlpha;
    case GL_ONE_MINUS_SRC_ALPHA:
      return raster::CombineOperand::OneMinusSrcAlpha;
    default:
      return raster::CombineOperand::SrcColor;
  }
}

// GL_TEXTURE is the unit's own texel, TEXTUREn another live unit's (a unit
// that is not live reads zero); PRIMARY_COLOR of the first live unit is its
// incoming colour, so no copy is kept for it.
raster::CombineSource sourceOf(GLenum s, int unit, uint8_t live, bool firstLive) {
  int tex = -1;
  if (s == GL_TEXTURE) tex = unit;
  if (s >= GL_TEXTURE0 && s < GL_TEXTURE0 + static_cast<GLenum>(kMaxTextureUnits))
    tex = static_cast<int>(s - GL_TEXTURE0);
  if (tex >= 0)
    return (live & (1u << tex)) ? static_cast<raster::CombineSource>(tex)
                                : raster::CombineSource::Zero;
  switch (s) {
    case GL_CONSTANT:
      return raster::CombineSource::Constant;
    case GL_PRIMARY_COLOR:
      return firstLive ? raster::CombineSource::Previous : raster::CombineSource::Primary;
    default:
      return raster::CombineSource::Previous;
  }
}

raster::TexEnvPlan envPlanOf(const TexEnvUnit& e, int unit, uint8_t live, bool firstLive) {
  raster::TexEnvPlan p;
  p.mode = modeOf(e.mode);
  for (int c = 0; c < 4; ++c) p.color[static_cast<size_t>(c)] = e.color[c];
  p.rgbFunc = funcOf(e.combineRgb);
  p.alphaFunc = funcOf(e.combineAlpha);
  for (size_t j = 0; j < 3; ++j) {
    p.rgbSource[j] = sourceOf(e.sourceRgb[j], unit, live, firstLive);
    p.alphaSource[j] = sourceOf(e.sourceAlpha[j], unit, live, firstLive);
    p.rgbOperand[j] = operandOf(e.operandRgb[j]);
    p.alphaOperand[j] = operandOf(e.operandAlpha[j]);
  }
  p.rgbScale = e.rgbScale;
  p.alphaScale = e.alphaScale;
  return p;
}

pipeline::TexGenMode genModeOf(GLenum m) {
  switch (m) {
    case GL_OBJECT_LINEAR:
      return pipeline::TexGenMode::ObjectLinear;
    case GL_SPHERE_MAP:
      return pipeline::TexGenMode::SphereMap;
    case GL_REFLECTION_MAP:
      return pipeline::TexGenMode::ReflectionMap;
    case GL_NORMAL_MAP:
      return pipeline::TexGenMode::NormalMap;
    default:
      return pipeline::TexGenMode::EyeLinear;
  }
}

pipeline::TexCoordUnitPlan coordPlanOf(const TexGenUnit& g, const MatrixStack& matrix) {
  pipeline::TexCoordUnitPlan p;
  for (size_t k = 0; k < 4; ++k) {
    if (!g.enabled[k]) continue;
    p.genMask |= static_cast<uint8_t>(1u << k);
    const TexGenCoord& c = g.coord[k];
    p.mode[k] = genModeOf(c.mode);
    p.plane[k] = c.mode == GL_EYE_LINEAR ? c.eyePlane : c.objectPlane;
  }
  const glm::dmat4& m = matrix.top();
  p.matrix = m != glm::dmat4(1.0);
  p.textureMatrix = glm::mat4(m);
  return p;
}

}  // namespace

void buildTextureEnvPlans(Context& ctx, pipeline::VertexPlan& vp, raster::FragmentPlan& fp) {
  const uint8_t live = fp.texture.liveUnits;
  pipeline::TexCoordPlan& tc = vp.texcoord;
  tc = {};
  bool first = true;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    const auto su = static_cast<size_t>(u);
    if (live & (1u << u)) {
      fp.texture.units[su].env = envPlanOf(ctx.texture.env.units[su], u, live, first);
      first = false;
    }
    // Every unit's texgen and matrix: the raster position reads them all.
    tc.units[su] = coordPlanOf(ctx.texture.env.gen[su], ctx.transform.texture[su]);
  }
  // Primitives' coordinates are read by the fragment stages (the live
  // units) and, in GL_FEEDBACK mode, by feedback, which reports unit 0's
  // after texgen and the texture matrix (GL 1.5 §5.3) whether it textures
  // or not.
  const uint8_t readers =
      ctx.selectFeedback.renderMode == GL_FEEDBACK ? static_cast<uint8_t>(live | 1u) : live;
  pipeline::selectCoordUnits(tc, readers);
}

}  // namespace softgl::state
