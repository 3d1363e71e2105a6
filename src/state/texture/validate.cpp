// validate(): the texture plans (GL 1.5 §3.8.10, §3.8.15). A unit is live
// when its highest-priority enabled target (cube > 3D > 2D > 1D) has a
// complete texture; only live units are interpolated, sampled and combined.
#include <algorithm>

#include <GL/glext.h>

#include "raster/texture_sampling.hpp"
#include "state/texture/commands.hpp"
#include "state/texture/internal_formats.hpp"
#include "state/core/validate.hpp"

namespace softgl::state {

namespace {

raster::TexFilter filterOf(GLenum f) {
  switch (f) {
    case GL_NEAREST:
      return raster::TexFilter::Nearest;
    case GL_LINEAR:
      return raster::TexFilter::Linear;
    case GL_NEAREST_MIPMAP_NEAREST:
      return raster::TexFilter::NearestMipmapNearest;
    case GL_LINEAR_MIPMAP_NEAREST:
      return raster::TexFilter::LinearMipmapNearest;
    case GL_NEAREST_MIPMAP_LINEAR:
      return raster::TexFilter::NearestMipmapLinear;
    default:
      return raster::TexFilter::LinearMipmapLinear;
  }
}

raster::TexWrap wrapOf(GLenum w) {
  switch (w) {
    case GL_CLAMP:
      return raster::TexWrap::Clamp;
    case GL_CLAMP_TO_EDGE:
      return raster::TexWrap::ClampToEdge;
    case GL_CLAMP_TO_BORDER:
      return raster::TexWrap::ClampToBorder;
    case GL_MIRRORED_REPEAT:
      return raster::TexWrap::MirroredRepeat;
    default:
      return raster::TexWrap::Repeat;
  }
}

raster::TexTarget targetOf(int t) {
  return t == kTex1D     ? raster::TexTarget::T1D
         : t == kTex3D   ? raster::TexTarget::T3D
         : t == kTexCube ? raster::TexTarget::Cube
                         : raster::TexTarget::T2D;
}

raster::TexLevel levelOf(const TexImage& im, int target) {
  raster::TexLevel l;
  const int b = im.border;
  l.rgba = im.texels.rgba.empty() ? nullptr : im.texels.rgba.data();
  l.depthTexels = im.texels.depth.empty() ? nullptr : im.texels.depth.data();
  l.border = b;
  l.width = im.width - 2 * b;
  l.height = target == kTex1D ? 1 : im.height - 2 * b;
  l.depth = target == kTex3D ? im.depth - 2 * b : 1;
  l.stride = im.width;
  l.rowsPerImage = im.height;
  l.fw = static_cast<float>(l.width);
  l.fh = static_cast<float>(l.height);
  l.fd = static_cast<float>(l.depth);
  return l;
}

// The border colour as the base format sees it (as Mesa converts it).
std::array<float, 4> borderFor(raster::TexBaseFormat f, const std::array<float, 4>& c) {
  switch (f) {
    case raster::TexBaseFormat::Alpha:
      return {0, 0, 0, c[3]};
    case raster::TexBaseFormat::Luminance:
      return {c[0], c[0], c[0], 1};
    case raster::TexBaseFormat::LuminanceAlpha:
      return {c[0], c[0], c[0], c[3]};
    case raster::TexBaseFormat::Intensity:
      return {c[0], c[0], c[0], c[0]};
    case raster::TexBaseFormat::RGB:
      return {c[0], c[1], c[2], 1};
    default:
      return c;
  }
}

// The unit's live target, or -1.
int liveTarget(const TextureUnitBinding& u) {
  for (int t = kTexCube; t >= kTex1D; --t) {
    if (!u.enabled[static_cast<size_t>(t)]) continue;
    return textureComplete(*u.bound[static_cast<size_t>(t)]) ? t : -1;
  }
  return -1;
}

void buildUnit(const TextureObject& obj, float unitBias, raster::TextureUnitPlan& up) {
  const TexParams& p = obj.params;
  const int base = p.baseLevel;
  const TexImage& b0 = obj.images[0][static_cast<size_t>(base)];
  const InternalFormat fmt = *internalFormatOf(b0.internalFormat);
  raster::SamplerPlan& s = up.sampler;
  s = raster::SamplerPlan{};
  s.target = targetOf(obj.target);
  s.minFilter = filterOf(p.minFilter);
  s.magFilter = filterOf(p.magFilter);
  s.wrap = {wrapOf(p.wrapS), wrapOf(p.wrapT), wrapOf(p.wrapR)};
  s.depth = fmt.base == raster::TexBaseFormat::Depth;
  if (s.depth) {
    up.baseFormat = p.depthTextureMode == GL_INTENSITY ? raster::TexBaseFormat::Intensity
                    : p.depthTextureMode == GL_ALPHA   ? raster::TexBaseFormat::Alpha
                                                       : raster::TexBaseFormat::Luminance;
    s.depthMode = p.depthTextureMode == GL_INTENSITY ? raster::DepthMode::Intensity
                  : p.depthTextureMode == GL_ALPHA   ? raster::DepthMode::Alpha
                                                     : raster::DepthMode::Luminance;
    s.compare = p.compareMode == GL_COMPARE_R_TO_TEXTURE
                    ? static_cast<raster::DepthCompare>(1 + (p.compareFunc - GL_NEVER))
                    : raster::DepthCompare::None;
    s.borderColor = p.borderColor;
  } else {
    up.baseFormat = fmt.base;
    s.borderColor = borderFor(fmt.base, p.borderColor);
  }
  s.minLod = p.minLod;
  s.maxLod = p.maxLod;
  // GL 1.4 §3.8.8: the sum of the biases, clamped to +-MAX_TEXTURE_LOD_BIAS.
  s.lodBias = std::clamp(p.lodBias + unitBias, -kMaxTextureLodBias, kMaxTextureLodBias);
  // §3.8.9: c = 0.5 for a LINEAR magnification with a NEAREST_MIPMAP_* minification.
  s.magSwitch = p.magFilter == GL_LINEAR && (p.minFilter == GL_NEAREST_MIPMAP_NEAREST ||
                                             p.minFilter == GL_NEAREST_MIPMAP_LINEAR)
                    ? 0.5f
                    : 0.0f;
  const bool mip = p.minFilter != GL_NEAREST && p.minFilter != GL_LINEAR;
  const int q = mip ? lastMipLevel(obj) : base;
  s.levelCount = std::clamp(q - base + 1, 1, raster::kSamplerLevels);
  const int faces = obj.target == kTexCube ? 6 : 1;
  for (int f = 0; f < faces; ++f)
    for (int l = 0; l < s.levelCount; ++l)
      s.levels[static_cast<size_t>(f)][static_cast<size_t>(l)] =
          levelOf(obj.images[static_cast<size_t>(f)][static_cast<size_t>(base + l)], obj.target);
  raster::selectSampler(s);
}

}  // namespace

int textureVaryings(uint8_t liveUnits) {
  int n = 0;
  for (int u = 0; u < kMaxTextureUnits; ++u)
    if (liveUnits & (1u << u)) n = raster::kTexCoord0 + 4 * (u + 1);
  return n;
}

void buildTexturePlans(Context& ctx, pipeline::VertexPlan& vp, raster::FragmentPlan& fp) {
  raster::TexturePlan& tp = fp.texture;
  tp.liveUnits = 0;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    const TextureUnitBinding& b = ctx.texture.objects.units[static_cast<size_t>(u)];
    const int t = liveTarget(b);
    if (t < 0) continue;
    tp.liveUnits |= static_cast<uint8_t>(1u << u);
    buildUnit(*b.bound[static_cast<size_t>(t)], ctx.texture.env.units[static_cast<size_t>(u)].lodBias,
              tp.units[static_cast<size_t>(u)]);
  }
  buildTextureEnvPlans(ctx, vp, fp);
}

}  // namespace softgl::state
