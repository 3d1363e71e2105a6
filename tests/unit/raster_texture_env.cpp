// Texture environment stages (GL 1.5 §3.13, tables 3.22-3.24), fed with
// texels directly: each mode against each base format, combine functions,
// operands, scales, the crossbar and GL_PRIMARY_COLOR.
#include <gtest/gtest.h>

#include "raster/texture_env_stages.hpp"
#include "raster/texture_stages.hpp"

namespace softgl::raster {
namespace {

using Rgba = std::array<float, 4>;

// The texel as the sampler writes it for a base format (texture_plan.hpp).
Rgba expand(TexBaseFormat f, Rgba t) {
  switch (f) {
    case TexBaseFormat::Alpha:
      return {0, 0, 0, t[3]};
    case TexBaseFormat::Luminance:
      return {t[0], t[0], t[0], 1};
    case TexBaseFormat::LuminanceAlpha:
      return {t[0], t[0], t[0], t[3]};
    case TexBaseFormat::Intensity:
      return {t[0], t[0], t[0], t[0]};
    case TexBaseFormat::RGB:
      return {t[0], t[1], t[2], 1};
    default:
      return t;
  }
}

struct EnvFixture {
  TexturePlan plan;
  Span span;
  FragmentContext ctx;
  EnvFixture() {
    ctx.texture = &plan;
    span.count = 1;
  }
  void setColor(Rgba c) {
    for (int k = 0; k < 4; ++k) span.var[kColorR + k][0] = c[std::size_t(k)];
  }
  void setTexel(int u, Rgba t) {
    for (int k = 0; k < 4; ++k) span.texel[u][k][0] = t[std::size_t(k)];
  }
  Rgba color() const {
    Rgba c;
    for (int k = 0; k < 4; ++k) c[std::size_t(k)] = span.var[kColorR + k][0];
    return c;
  }
  Rgba runUnit(int u) {
    envStageFor(plan.units[std::size_t(u)], u)(ctx, span);
    return color();
  }
};

void expectRgba(const Rgba& got, const Rgba& want) {
  for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(got[k], want[k], 1e-6f) << "channel " << k;
}

constexpr Rgba kCf{0.5f, 0.25f, 1.0f, 0.5f};
constexpr Rgba kTex{0.75f, 0.5f, 0.25f, 0.25f};  // R(=L=I), G, B, A
constexpr Rgba kEnv{0.25f, 1.0f, 0.0f, 0.75f};

// Table 3.22 written out per format: the expected (Cv, Av).
Rgba expected(TexEnvMode m, TexBaseFormat f) {
  const Rgba t = expand(f, kTex);
  const bool color = f != TexBaseFormat::Alpha;
  const bool alpha = f == TexBaseFormat::Alpha || f == TexBaseFormat::LuminanceAlpha ||
                     f == TexBaseFormat::Intensity || f == TexBaseFormat::RGBA;
  Rgba v = kCf;
  for (std::size_t c = 0; c < 3; ++c) {
    if (!color) break;
    switch (m) {
      case TexEnvMode::Replace:
        v[c] = t[c];
        break;
      case TexEnvMode::Modulate:
        v[c] = kCf[c] * t[c];
        break;
      case TexEnvMode::Decal:
        if (f == TexBaseFormat::RGB) v[c] = t[c];
        if (f == TexBaseFormat::RGBA) v[c] = kCf[c] * (1 - t[3]) + t[c] * t[3];
        break;
      case TexEnvMode::Blend:
        v[c] = kCf[c] * (1 - t[c]) + kEnv[c] * t[c];
        break;
      case TexEnvMode::Add:
        v[c] = std::min(kCf[c] + t[c], 1.0f);
        break;
      default:
        break;
    }
  }
  if (alpha && m != TexEnvMode::Decal) {
    if (m == TexEnvMode::Replace)
      v[3] = t[3];
    else if (f == TexBaseFormat::Intensity && m == TexEnvMode::Blend)
      v[3] = kCf[3] * (1 - t[3]) + kEnv[3] * t[3];
    else if (f == TexBaseFormat::Intensity && m == TexEnvMode::Add)
      v[3] = std::min(kCf[3] + t[3], 1.0f);
    else
      v[3] = kCf[3] * t[3];
  }
  return v;
}

class FixedEnv : public testing::TestWithParam<std::tuple<TexEnvMode, TexBaseFormat>> {};

TEST_P(FixedEnv, FollowsTable322) {
  const auto [mode, format] = GetParam();
  for (int u = 0; u < kTextureUnits; ++u) {
    EnvFixture f;
    f.plan.units[std::size_t(u)].baseFormat = format;
    f.plan.units[std::size_t(u)].env.mode = mode;
    f.plan.units[std::size_t(u)].env.color = kEnv;
    f.setColor(kCf);
    f.setTexel(u, expand(format, kTex));
    expectRgba(f.runUnit(u), expected(mode, format));
  }
}

std::string fixedEnvName(
    const testing::TestParamInfo<std::tuple<TexEnvMode, TexBaseFormat>>& info) {
  static const char* const modes[] = {"Replace", "Modulate", "Decal", "Blend", "Add"};
  static const char* const formats[] = {"Alpha",     "Luminance", "LuminanceAlpha",
                                        "Intensity", "RGB",       "RGBA"};
  return std::string(modes[int(std::get<0>(info.param))]) + formats[int(std::get<1>(info.param))];
}

INSTANTIATE_TEST_SUITE_P(
    AllModesAndFormats, FixedEnv,
    testing::Combine(testing::Values(TexEnvMode::Replace, TexEnvMode::Modulate, TexEnvMode::Decal,
                                     TexEnvMode::Blend, TexEnvMode::Add),
                     testing::Values(TexBaseFormat::Alpha, TexBaseFormat::Luminance,
                                     TexBaseFormat::LuminanceAlpha, TexBaseFormat::Intensity,
                                     TexBaseFormat::RGB, TexBaseFormat::RGBA)),
    fixedEnvName);

TEST(TextureEnvAdd, ClampsToOne) {
  EnvFixture f;
  f.plan.units[0].env.mode = TexEnvMode::Add;
  f.setColor({0.75f, 0.75f, 0.75f, 1});
  f.setTexel(0, {0.5f, 0.5f, 0.5f, 1});
  expectRgba(f.runUnit(0), {1, 1, 1, 1});
}

// One combine function with A0 = texture, A1 = previous, A2 = constant.
Rgba combineWith(CombineFunc rgb, CombineFunc alpha, float rgbScale = 1, float alphaScale = 1) {
  EnvFixture f;
  TexEnvPlan& e = f.plan.units[0].env;
  e.mode = TexEnvMode::Combine;
  e.rgbFunc = rgb;
  e.alphaFunc = alpha;
  e.rgbOperand = {CombineOperand::SrcColor, CombineOperand::SrcColor, CombineOperand::SrcColor};
  e.color = kEnv;
  e.rgbScale = rgbScale;
  e.alphaScale = alphaScale;
  f.setColor(kCf);
  f.setTexel(0, kTex);
  return f.runUnit(0);
}

TEST(TextureEnvCombine, EachFunction) {
  auto each = [](auto fn) {
    Rgba v;
    for (std::size_t c = 0; c < 4; ++c) v[c] = std::clamp(fn(kTex[c], kCf[c], kEnv[c]), 0.0f, 1.0f);
    return v;
  };
  expectRgba(combineWith(CombineFunc::Replace, CombineFunc::Replace),
             each([](float a, float, float) { return a; }));
  expectRgba(combineWith(CombineFunc::Modulate, CombineFunc::Modulate),
             each([](float a, float b, float) { return a * b; }));
  expectRgba(combineWith(CombineFunc::Add, CombineFunc::Add),
             each([](float a, float b, float) { return a + b; }));
  expectRgba(combineWith(CombineFunc::AddSigned, CombineFunc::AddSigned),
             each([](float a, float b, float) { return a + b - 0.5f; }));
  expectRgba(combineWith(CombineFunc::Subtract, CombineFunc::Subtract),
             each([](float a, float b, float) { return a - b; }));
  // Alpha's A2 operand is SRC_ALPHA of the constant: the constant's alpha.
  const Rgba interp = combineWith(CombineFunc::Interpolate, CombineFunc::Interpolate);
  for (std::size_t c = 0; c < 4; ++c)
    EXPECT_NEAR(interp[c], kTex[c] * kEnv[c] + kCf[c] * (1 - kEnv[c]), 1e-6f);
}

TEST(TextureEnvCombine, Dot3RgbAndRgba) {
  float d = 0;
  for (std::size_t c = 0; c < 3; ++c) d += (kTex[c] - 0.5f) * (kCf[c] - 0.5f);
  d = std::clamp(4 * d, 0.0f, 1.0f);
  const Rgba rgb = combineWith(CombineFunc::Dot3Rgb, CombineFunc::Replace);
  expectRgba(rgb, {d, d, d, kTex[3]});  // alpha from its own function
  const Rgba rgba = combineWith(CombineFunc::Dot3Rgba, CombineFunc::Replace);
  expectRgba(rgba, {d, d, d, d});
}

TEST(TextureEnvCombine, ScalesThenClamps) {
  const Rgba v = combineWith(CombineFunc::Modulate, CombineFunc::Modulate, 4, 2);
  expectRgba(v, {std::min(4 * kTex[0] * kCf[0], 1.0f), std::min(4 * kTex[1] * kCf[1], 1.0f),
                 std::min(4 * kTex[2] * kCf[2], 1.0f), std::min(2 * kTex[3] * kCf[3], 1.0f)});
}

TEST(TextureEnvCombine, Operands) {
  EnvFixture f;
  TexEnvPlan& e = f.plan.units[0].env;
  e.mode = TexEnvMode::Combine;
  e.rgbFunc = CombineFunc::Modulate;
  e.alphaFunc = CombineFunc::Replace;
  e.rgbSource = {CombineSource::Texture0, CombineSource::Previous, CombineSource::Constant};
  e.rgbOperand = {CombineOperand::OneMinusSrcColor, CombineOperand::SrcAlpha,
                  CombineOperand::SrcColor};
  e.alphaSource[0] = CombineSource::Previous;
  e.alphaOperand[0] = CombineOperand::OneMinusSrcAlpha;
  f.setColor(kCf);
  f.setTexel(0, kTex);
  const Rgba v = f.runUnit(0);
  for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(v[c], (1 - kTex[c]) * kCf[3], 1e-6f);
  EXPECT_NEAR(v[3], 1 - kCf[3], 1e-6f);
}

TEST(TextureEnvChain, CrossbarPrimaryAndZero) {
  // Unit 0 replaces with its texel; unit 1 adds unit 0's texel (crossbar) to
  // the primary colour, saved before unit 0; unit 2 reads a unit that is not
  // live (zero) -- only 0, 1 and 2 are live.
  EnvFixture f;
  f.plan.liveUnits = 0b0111;
  f.plan.units[0].env.mode = TexEnvMode::Replace;
  f.plan.units[0].baseFormat = TexBaseFormat::RGBA;
  TexEnvPlan& e1 = f.plan.units[1].env;
  e1.mode = TexEnvMode::Combine;
  e1.rgbFunc = CombineFunc::Add;
  e1.alphaFunc = CombineFunc::Add;
  e1.rgbSource = {CombineSource::Texture0, CombineSource::Primary, CombineSource::Constant};
  e1.alphaSource = e1.rgbSource;
  TexEnvPlan& e2 = f.plan.units[2].env;
  e2.mode = TexEnvMode::Combine;
  e2.rgbFunc = CombineFunc::Add;
  e2.alphaFunc = CombineFunc::Replace;
  e2.rgbSource = {CombineSource::Previous, CombineSource::Zero, CombineSource::Constant};
  e2.alphaSource = e2.rgbSource;
  f.setColor({0.125f, 0.25f, 0.5f, 0.25f});
  f.setTexel(0, {0.25f, 0.25f, 0.25f, 0.5f});
  f.setTexel(1, {9, 9, 9, 9});  // not read: unit 1's combine does not name TEXTURE
  savePrimaryStage()(f.ctx, f.span);
  for (int u = 0; u < 3; ++u) f.runUnit(u);
  expectRgba(f.color(), {0.375f, 0.5f, 0.75f, 0.75f});
}

TEST(TextureEnvChain, PrimaryIsCopiedOnlyForAReader) {
  TexturePlan plan;
  plan.liveUnits = 0b0011;
  FragmentChain without;
  appendTextureStages(without, plan);
  EXPECT_NE(without.stages[0], savePrimaryStage());
  plan.units[1].env.mode = TexEnvMode::Combine;
  plan.units[1].env.rgbSource[2] = CombineSource::Primary;
  FragmentChain with;
  appendTextureStages(with, plan);
  EXPECT_EQ(with.count, without.count + 1);
  EXPECT_EQ(with.stages[0], savePrimaryStage());
}

}  // namespace
}  // namespace softgl::raster
