#include "state/core/enables.hpp"

#include "state/core/gl_checks.hpp"
#include "state/transform/lighting.hpp"
#include "state/texture/commands.hpp"

namespace softgl::state {

namespace {

constexpr GLenum kCapabilities[] = {
    GL_LIGHTING,
    GL_COLOR_MATERIAL,
    GL_NORMALIZE,
    GL_RESCALE_NORMAL,
    GL_CULL_FACE,
    GL_POLYGON_OFFSET_FILL,
    GL_POLYGON_OFFSET_LINE,
    GL_POLYGON_OFFSET_POINT,
    GL_LINE_STIPPLE,
    GL_POLYGON_STIPPLE,
    GL_DEPTH_TEST,
    GL_SCISSOR_TEST,
    GL_STENCIL_TEST,
    GL_DITHER,
    GL_POINT_SMOOTH,
    GL_LINE_SMOOTH,
    GL_POLYGON_SMOOTH,
    GL_LIGHT0,
    GL_LIGHT1,
    GL_LIGHT2,
    GL_LIGHT3,
    GL_LIGHT4,
    GL_LIGHT5,
    GL_LIGHT6,
    GL_LIGHT7,
    GL_CLIP_PLANE0,
    GL_CLIP_PLANE1,
    GL_CLIP_PLANE2,
    GL_CLIP_PLANE3,
    GL_CLIP_PLANE4,
    GL_CLIP_PLANE5,
    GL_ALPHA_TEST,
    GL_BLEND,
    GL_FOG,
    GL_COLOR_LOGIC_OP,
    GL_INDEX_LOGIC_OP,
    GL_COLOR_SUM,
    GL_AUTO_NORMAL,
    GL_MAP1_COLOR_4,
    GL_MAP1_INDEX,
    GL_MAP1_NORMAL,
    GL_MAP1_TEXTURE_COORD_1,
    GL_MAP1_TEXTURE_COORD_2,
    GL_MAP1_TEXTURE_COORD_3,
    GL_MAP1_TEXTURE_COORD_4,
    GL_MAP1_VERTEX_3,
    GL_MAP1_VERTEX_4,
    GL_MAP2_COLOR_4,
    GL_MAP2_INDEX,
    GL_MAP2_NORMAL,
    GL_MAP2_TEXTURE_COORD_1,
    GL_MAP2_TEXTURE_COORD_2,
    GL_MAP2_TEXTURE_COORD_3,
    GL_MAP2_TEXTURE_COORD_4,
    GL_MAP2_VERTEX_3,
    GL_MAP2_VERTEX_4,
    GL_MULTISAMPLE,
    GL_SAMPLE_ALPHA_TO_COVERAGE,
    GL_SAMPLE_ALPHA_TO_ONE,
    GL_SAMPLE_COVERAGE,
};
static_assert(kMaxLights == 8 && kMaxClipPlanes == 6, "kCapabilities lists each light and plane");
static_assert(kEvalTargets == 9, "kCapabilities lists each map");

}  // namespace

std::span<const GLenum> enableCapabilities() {
  return kCapabilities;
}

std::optional<EnableSlot> enableSlot(Context& ctx, GLenum cap) {
  if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + static_cast<GLenum>(kMaxLights))
    return EnableSlot{&ctx.lighting.lights[cap - GL_LIGHT0].enabled, kDirtyLighting};
  if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + static_cast<GLenum>(kMaxClipPlanes))
    return EnableSlot{&ctx.transform.clipPlaneEnabled[cap - GL_CLIP_PLANE0], kDirtyTransform};
  // Texture coordinate generation of the active unit. Not in kCapabilities:
  // glPushAttrib(GL_ENABLE_BIT) saves every unit's (attrib/server_stack.cpp).
  if (cap >= GL_TEXTURE_GEN_S && cap <= GL_TEXTURE_GEN_Q) {
    TexGenUnit& g = ctx.texture.env.gen[static_cast<size_t>(ctx.transform.activeTexture)];
    return EnableSlot{&g.enabled[cap - GL_TEXTURE_GEN_S], kDirtyTexture};
  }
  // The texture targets of the active unit. Not in kCapabilities:
  // glPushAttrib saves every unit's (attrib/server_stack.cpp).
  if (const int t = targetIndexOf(cap); t >= 0) {
    TextureUnitBinding& u =
        ctx.texture.objects.units[static_cast<size_t>(ctx.transform.activeTexture)];
    return EnableSlot{&u.enabled[static_cast<size_t>(t)], kDirtyTexture};
  }
  // Evaluator maps change no plan: evaluation happens before the vertex path.
  EvalAttribs& eval = ctx.evaluators.attribs;
  if (cap >= GL_MAP1_COLOR_4 && cap < GL_MAP1_COLOR_4 + static_cast<GLenum>(kEvalTargets))
    return EnableSlot{&eval.map1Enabled[cap - GL_MAP1_COLOR_4], 0};
  if (cap >= GL_MAP2_COLOR_4 && cap < GL_MAP2_COLOR_4 + static_cast<GLenum>(kEvalTargets))
    return EnableSlot{&eval.map2Enabled[cap - GL_MAP2_COLOR_4], 0};
  switch (cap) {
    case GL_AUTO_NORMAL:
      return EnableSlot{&eval.autoNormal, 0};
    case GL_LIGHTING:
      return EnableSlot{&ctx.lighting.enabled, kDirtyLighting};
    case GL_COLOR_MATERIAL:
      return EnableSlot{&ctx.lighting.colorMaterialEnabled, kDirtyLighting};
    case GL_NORMALIZE:
      return EnableSlot{&ctx.transform.normalize, kDirtyTransform};
    case GL_RESCALE_NORMAL:
      return EnableSlot{&ctx.transform.rescaleNormal, kDirtyTransform};
    case GL_CULL_FACE:
      return EnableSlot{&ctx.polygon.cullEnabled, kDirtyPrimitive};
    case GL_POLYGON_OFFSET_FILL:
      return EnableSlot{&ctx.polygon.offsetFill, kDirtyPrimitive};
    case GL_POLYGON_OFFSET_LINE:
      return EnableSlot{&ctx.polygon.offsetLine, kDirtyPrimitive};
    case GL_POLYGON_OFFSET_POINT:
      return EnableSlot{&ctx.polygon.offsetPoint, kDirtyPrimitive};
    case GL_LINE_STIPPLE:
      return EnableSlot{&ctx.line.stippleEnabled, kDirtyPrimitive};
    case GL_POLYGON_STIPPLE:
      return EnableSlot{&ctx.polygon.stippleEnabled, kDirtyPrimitive};
    case GL_DEPTH_TEST:
      return EnableSlot{&ctx.depth.test, kDirtyFragment};
    case GL_SCISSOR_TEST:
      return EnableSlot{&ctx.scissor.enabled, kDirtyFragment};
    case GL_STENCIL_TEST:
      return EnableSlot{&ctx.stencil.test, kDirtyFragment};
    // Dithering is the identity for our buffers (DESIGN.md, fragment operations).
    case GL_DITHER:
      return EnableSlot{&ctx.colorBuffer.dither, kDirtyFragment};
    case GL_ALPHA_TEST:
      return EnableSlot{&ctx.fragmentOps.alpha.enabled, kDirtyFragment};
    case GL_BLEND:
      return EnableSlot{&ctx.fragmentOps.blend.enabled, kDirtyFragment};
    case GL_FOG:
      return EnableSlot{&ctx.fragmentOps.fog.enabled, kDirtyFragment | kDirtyPrimitive};
    case GL_COLOR_LOGIC_OP:
      return EnableSlot{&ctx.fragmentOps.logicOp.colorEnabled, kDirtyFragment};
    case GL_INDEX_LOGIC_OP:  // stored only: contexts are RGBA
      return EnableSlot{&ctx.fragmentOps.logicOp.indexEnabled, kDirtyFragment};
    case GL_COLOR_SUM:
      return EnableSlot{&ctx.fragmentOps.fog.colorSum, kDirtyFragment | kDirtyPrimitive};
    case GL_POINT_SMOOTH:
      return EnableSlot{&ctx.point.smooth, kDirtyPrimitive};
    case GL_LINE_SMOOTH:
      return EnableSlot{&ctx.line.smooth, kDirtyPrimitive};
    case GL_POLYGON_SMOOTH:
      return EnableSlot{&ctx.polygon.smooth, kDirtyPrimitive};
    // Multisample enables: no stage reads them while GL_SAMPLE_BUFFERS is 0
    // (state/fragment/multisample_state.hpp), so nothing becomes dirty.
    case GL_MULTISAMPLE:
      return EnableSlot{&ctx.multisample.multisample, 0};
    case GL_SAMPLE_ALPHA_TO_COVERAGE:
      return EnableSlot{&ctx.multisample.alphaToCoverage, 0};
    case GL_SAMPLE_ALPHA_TO_ONE:
      return EnableSlot{&ctx.multisample.alphaToOne, 0};
    case GL_SAMPLE_COVERAGE:
      return EnableSlot{&ctx.multisample.sampleCoverage, 0};
    default:
      return std::nullopt;
  }
}

std::optional<bool> isEnabled(Context& ctx, GLenum cap) {
  const std::optional<EnableSlot> slot = enableSlot(ctx, cap);
  if (!slot) return std::nullopt;
  return *slot->flag;
}

void setEnabled(Context& ctx, GLenum cap, bool value) {
  if (rejectInsideBeginEnd(ctx)) return;
  const std::optional<EnableSlot> slot = enableSlot(ctx, cap);
  if (!slot) return ctx.setError(GL_INVALID_ENUM);
  if (*slot->flag == value) return;
  *slot->flag = value;
  ctx.dirty |= slot->dirty;
  // Enabling colour material copies the current colour at once (§2.14.3).
  if (cap == GL_COLOR_MATERIAL && value) applyColorMaterial(ctx);
}

}  // namespace softgl::state
