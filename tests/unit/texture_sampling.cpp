// Texture sampling math (GL 1.5 §3.8.8-3.8.9): wrap modes, nearest/linear
// filters, lambda and level selection, LOD clamps, cube faces, depth compare.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "raster/texture_sampling.hpp"

namespace softgl::raster {
namespace {

// A square 2D image of n x n texels where texel (i, j) has red = i * 16 + j,
// green = level marker, and alpha 255.
struct Image {
  int n;
  std::vector<uint8_t> texels;
  Image(int size, uint8_t marker) : n(size), texels(static_cast<size_t>(4 * size * size)) {
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        uint8_t* t = &texels[static_cast<size_t>(4 * (j * n + i))];
        t[0] = static_cast<uint8_t>(i * 16 + j);
        t[1] = marker;
        t[2] = 0;
        t[3] = 255;
      }
  }
  TexLevel level() const {
    TexLevel l;
    l.rgba = texels.data();
    l.width = l.height = n;
    l.depth = 1;
    l.stride = l.rowsPerImage = n;
    l.fw = l.fh = static_cast<float>(n);
    l.fd = 1;
    return l;
  }
};

struct Sampled {
  float r, g, b, a;
};

// Samples one fragment of unit 0 at (s, t, r, q) with the given derivatives
// of s and t per pixel in x (texcoords per pixel, affine).
Sampled sampleAt(SamplerPlan p, float s, float t, float dsdx = 0, float dtdy = 0, float r = 0,
                 float q = 1) {
  selectSampler(p);
  auto span = std::make_unique<Span>();
  span->count = 1;
  span->live[0] = 1;
  span->var[kTexCoord0][0] = s;
  span->var[kTexCoord0 + 1][0] = t;
  span->var[kTexCoord0 + 2][0] = r;
  span->var[kTexCoord0 + 3][0] = q;
  span->texDeriv = TexDerivatives{};
  span->texDeriv.dx[0] = dsdx;
  span->texDeriv.dy[1] = dtdy;
  p.sample(p, *span, 0);
  return {span->texel[0][0][0], span->texel[0][1][0], span->texel[0][2][0], span->texel[0][3][0]};
}

uint8_t red(const Sampled& s) {
  return static_cast<uint8_t>(std::lround(s.r * 255.0f));
}

SamplerPlan plan2D(const Image& im, TexFilter f, TexWrap w) {
  SamplerPlan p;
  p.target = TexTarget::T2D;
  p.minFilter = p.magFilter = f;
  p.wrap = {w, w, w};
  p.levels[0][0] = im.level();
  return p;
}

TEST(TextureSampling, NearestRepeatWrapsBothWays) {
  const Image im(4, 0);
  const SamplerPlan p = plan2D(im, TexFilter::Nearest, TexWrap::Repeat);
  EXPECT_EQ(red(sampleAt(p, 0.3f, 0.6f)), 1 * 16 + 2);
  EXPECT_EQ(red(sampleAt(p, 1.3f, 0.6f)), 1 * 16 + 2);    // u = 5.2 -> 1
  EXPECT_EQ(red(sampleAt(p, -0.1f, -0.9f)), 3 * 16 + 0);  // u = -0.4 -> 3, v = -3.6 -> 0
}

TEST(TextureSampling, NearestClampModes) {
  const Image im(4, 0);
  EXPECT_EQ(red(sampleAt(plan2D(im, TexFilter::Nearest, TexWrap::Clamp), 1.0f, 0.0f)), 3 * 16);
  EXPECT_EQ(red(sampleAt(plan2D(im, TexFilter::Nearest, TexWrap::ClampToEdge), 7.0f, -2.0f)),
            3 * 16);
  // Mirrored: s = 1.1 reads as 0.9 -> texel 3; s = 1.9 as 0.1 -> texel 0.
  const SamplerPlan m = plan2D(im, TexFilter::Nearest, TexWrap::MirroredRepeat);
  EXPECT_EQ(red(sampleAt(m, 1.1f, 0.1f)), 3 * 16);
  EXPECT_EQ(red(sampleAt(m, 1.9f, 0.1f)), 0);
}

TEST(TextureSampling, ClampToBorderReadsTheBorderColour) {
  const Image im(4, 0);
  SamplerPlan p = plan2D(im, TexFilter::Nearest, TexWrap::ClampToBorder);
  p.borderColor = {0.25f, 0.5f, 0.75f, 1.0f};
  const Sampled s = sampleAt(p, -0.1f, 0.5f);
  EXPECT_FLOAT_EQ(s.r, 0.25f);
  EXPECT_FLOAT_EQ(s.b, 0.75f);
  // Linear at s = 0 with CLAMP mixes texel 0 and the border half and half.
  SamplerPlan l = plan2D(im, TexFilter::Linear, TexWrap::Clamp);
  l.borderColor = {1, 1, 1, 1};
  const Sampled c = sampleAt(l, 0.0f, 0.375f);  // v = 1.5 - 0.5: exactly row 1
  EXPECT_NEAR(c.r, 0.5f * (1.0f / 255.0f) + 0.5f, 1e-6f);
}

TEST(TextureSampling, LinearWeightsAtTexelCentres) {
  const Image im(4, 0);
  const SamplerPlan p = plan2D(im, TexFilter::Linear, TexWrap::Repeat);
  // Centre of texel (1, 2): exactly that texel.
  EXPECT_EQ(red(sampleAt(p, 1.5f / 4, 2.5f / 4)), 1 * 16 + 2);
  // Half way between texels (1, 2) and (2, 2).
  EXPECT_NEAR(sampleAt(p, 2.0f / 4, 2.5f / 4).r * 255.0f, (18 + 34) / 2.0f, 1e-3f);
  // Repeat wraps the second texel of the last column to column 0.
  EXPECT_NEAR(sampleAt(p, 0.0f, 2.5f / 4).r * 255.0f, (50 + 2) / 2.0f, 1e-3f);
}

// Levels 0..3 of an 8x8 texture; green marks the level (0, 80, 160, 240).
struct Mipmap {
  std::vector<Image> levels;
  Mipmap() {
    for (int l = 0; l < 4; ++l) levels.emplace_back(8 >> l, static_cast<uint8_t>(80 * l));
  }
  SamplerPlan plan(TexFilter min, TexFilter mag) const {
    SamplerPlan p;
    p.target = TexTarget::T2D;
    p.minFilter = min;
    p.magFilter = mag;
    p.levelCount = 4;
    for (int l = 0; l < 4; ++l)
      p.levels[0][static_cast<size_t>(l)] = levels[static_cast<size_t>(l)].level();
    return p;
  }
};

float levelOf(const Sampled& s) {
  return s.g * 255.0f / 80.0f;
}

TEST(TextureSampling, LambdaSelectsTheLevel) {
  const Mipmap mm;
  const SamplerPlan nn = mm.plan(TexFilter::NearestMipmapNearest, TexFilter::Nearest);
  // rho = 8 texels * ds/dx: 4 texels per pixel -> lambda 2 -> level ceil(2.5) - 1 = 2.
  EXPECT_FLOAT_EQ(levelOf(sampleAt(nn, 0.5f, 0.5f, 0.5f)), 2.0f);
  // lambda 0.4 (<= 1/2) stays at the base level; it is minification (> c = 0).
  EXPECT_FLOAT_EQ(levelOf(sampleAt(nn, 0.5f, 0.5f, std::exp2(0.4f) / 8)), 0.0f);
  // lambda 0.6 rounds to level 1.
  EXPECT_FLOAT_EQ(levelOf(sampleAt(nn, 0.5f, 0.5f, std::exp2(0.6f) / 8)), 1.0f);
  // Beyond the last level: the last level.
  EXPECT_FLOAT_EQ(levelOf(sampleAt(nn, 0.5f, 0.5f, 100.0f)), 3.0f);
  // The larger of the x and y derivatives decides.
  EXPECT_FLOAT_EQ(levelOf(sampleAt(nn, 0.5f, 0.5f, 0.125f, 0.5f)), 2.0f);
}

TEST(TextureSampling, LinearMipmapLinearBlendsTwoLevels) {
  const Mipmap mm;
  const SamplerPlan ll = mm.plan(TexFilter::NearestMipmapLinear, TexFilter::Nearest);
  // lambda 1.25: level 1 weighted 0.75, level 2 weighted 0.25.
  EXPECT_NEAR(levelOf(sampleAt(ll, 0.5f, 0.5f, std::exp2(1.25f) / 8)), 1.25f, 1e-4f);
}

TEST(TextureSampling, LodClampsAndBias) {
  const Mipmap mm;
  SamplerPlan p = mm.plan(TexFilter::NearestMipmapNearest, TexFilter::Nearest);
  p.minLod = 2.0f;  // magnified fragments become level-2 minification
  EXPECT_FLOAT_EQ(levelOf(sampleAt(p, 0.5f, 0.5f, 1.0f / 16)), 2.0f);
  p.minLod = -1000;
  p.maxLod = 1.0f;
  EXPECT_FLOAT_EQ(levelOf(sampleAt(p, 0.5f, 0.5f, 4.0f)), 1.0f);
  p.maxLod = 1000;
  p.lodBias = 1.0f;  // lambda 1 + 1 -> level 2
  EXPECT_FLOAT_EQ(levelOf(sampleAt(p, 0.5f, 0.5f, 2.0f / 8)), 2.0f);
}

TEST(TextureSampling, MagnificationSwitchPoint) {
  const Mipmap mm;
  // LINEAR magnification with NEAREST_MIPMAP_NEAREST: c = 0.5 (§3.8.9).
  SamplerPlan p = mm.plan(TexFilter::NearestMipmapNearest, TexFilter::Linear);
  p.magSwitch = 0.5f;
  // lambda 0.4 <= c: magnified, level 0 sampled linearly at a texel centre.
  EXPECT_FLOAT_EQ(levelOf(sampleAt(p, 1.5f / 8, 1.5f / 8, std::exp2(0.4f) / 8)), 0.0f);
}

TEST(TextureSampling, CubeFacesFollowTheMajorAxis) {
  std::vector<Image> faces;
  for (int f = 0; f < 6; ++f) faces.emplace_back(2, static_cast<uint8_t>(40 * f));
  SamplerPlan p;
  p.target = TexTarget::Cube;
  p.wrap = {TexWrap::ClampToEdge, TexWrap::ClampToEdge, TexWrap::ClampToEdge};
  for (int f = 0; f < 6; ++f)
    p.levels[static_cast<size_t>(f)][0] = faces[static_cast<size_t>(f)].level();
  const float dirs[6][3] = {{1, 0.1f, 0.2f},  {-1, 0.1f, 0.2f}, {0.1f, 1, 0.2f},
                            {0.1f, -1, 0.2f}, {0.1f, 0.2f, 1},  {0.1f, 0.2f, -1}};
  for (int f = 0; f < 6; ++f) {
    const Sampled s = sampleAt(p, dirs[f][0], dirs[f][1], 0, 0, dirs[f][2]);
    EXPECT_FLOAT_EQ(s.g * 255.0f, 40.0f * f) << "face " << f;
  }
  // +X: sc = -rz, tc = -ry. Direction (1, -0.5, -0.5) -> s = t = 0.75 -> texel (1, 1).
  EXPECT_EQ(red(sampleAt(p, 1, -0.5f, 0, 0, -0.5f)), 1 * 16 + 1);
}

TEST(TextureSampling, DepthComparison) {
  std::vector<float> depth = {0.25f, 0.5f, 0.75f, 1.0f};
  SamplerPlan p;
  p.target = TexTarget::T2D;
  p.depth = true;
  p.compare = DepthCompare::LEqual;
  p.depthMode = DepthMode::Luminance;
  TexLevel l;
  l.depthTexels = depth.data();
  l.width = l.height = 2;
  l.depth = 1;
  l.stride = l.rowsPerImage = 2;
  l.fw = l.fh = 2;
  l.fd = 1;
  p.levels[0][0] = l;
  // Texel (1, 0) holds 0.5: r = 0.4 <= 0.5 passes, r = 0.6 fails.
  EXPECT_FLOAT_EQ(sampleAt(p, 0.75f, 0.25f, 0, 0, 0.4f).r, 1.0f);
  EXPECT_FLOAT_EQ(sampleAt(p, 0.75f, 0.25f, 0, 0, 0.6f).r, 0.0f);
  EXPECT_FLOAT_EQ(sampleAt(p, 0.75f, 0.25f, 0, 0, 0.6f).a, 1.0f);
  p.compare = DepthCompare::None;
  p.depthMode = DepthMode::Alpha;
  const Sampled a = sampleAt(p, 0.75f, 0.75f);
  EXPECT_FLOAT_EQ(a.r, 0.0f);
  EXPECT_FLOAT_EQ(a.a, 1.0f);
  // r is divided by q: 0.8 / 2 = 0.4 passes against 0.5.
  p.compare = DepthCompare::LEqual;
  p.depthMode = DepthMode::Luminance;
  EXPECT_FLOAT_EQ(sampleAt(p, 1.5f, 0.5f, 0, 0, 0.8f, 2.0f).r, 1.0f);
}

TEST(TextureSampling, NonFiniteCoordinatesStayInside) {
  const Image im(4, 0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (TexWrap w : {TexWrap::Repeat, TexWrap::Clamp, TexWrap::ClampToEdge, TexWrap::ClampToBorder,
                    TexWrap::MirroredRepeat}) {
    for (TexFilter f : {TexFilter::Nearest, TexFilter::Linear}) {
      const SamplerPlan p = plan2D(im, f, w);
      for (float v : {nan, inf, -inf, 1e30f, -1e30f}) {
        const Sampled s = sampleAt(p, v, v, v, v, v, v);
        EXPECT_TRUE(std::isfinite(s.r) || std::isnan(s.r));
      }
    }
  }
  const Mipmap mm;
  const SamplerPlan p = mm.plan(TexFilter::LinearMipmapLinear, TexFilter::Linear);
  const Sampled s = sampleAt(p, 0.5f, 0.5f, nan, inf);
  EXPECT_GE(s.a, 0.0f);
}

}  // namespace
}  // namespace softgl::raster
