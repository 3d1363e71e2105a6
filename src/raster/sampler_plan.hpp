#pragma once
// How one texture unit samples (GL 1.5 §3.8.8-3.8.9, §3.8.14): target,
// filters, wrap modes, LOD clamps and the complete levels of the image,
// resolved from GL state by state::buildTexturePlans. The pointers refer to
// the texture object's store; any change to it marks the plan dirty.
#include <array>
#include <cstdint>

#include "raster/texture_image.hpp"

namespace softgl::raster {

enum class TexTarget : uint8_t { T1D, T2D, T3D, Cube };
enum class TexFilter : uint8_t {
  Nearest,
  Linear,
  NearestMipmapNearest,
  LinearMipmapNearest,
  NearestMipmapLinear,
  LinearMipmapLinear
};
enum class TexWrap : uint8_t { Repeat, Clamp, ClampToEdge, ClampToBorder, MirroredRepeat };
// How a depth texel becomes a colour: its value, or the result of the
// comparison with r (GL_TEXTURE_COMPARE_MODE).
enum class DepthCompare : uint8_t {
  None,
  Never,
  Less,
  Equal,
  LEqual,
  Greater,
  NotEqual,
  GEqual,
  Always
};

// Where a depth texel's value goes (GL_DEPTH_TEXTURE_MODE).
enum class DepthMode : uint8_t { Luminance, Intensity, Alpha };

constexpr int kSamplerLevels = 12;

struct SamplerPlan;
struct Span;
// The routine chosen for a plan (raster/texture_sampling.hpp): fills
// Span::texel[unit] for the span's live fragments.
using SampleFn = void (*)(const SamplerPlan&, Span&, int unit);

struct SamplerPlan {
  TexTarget target = TexTarget::T2D;
  TexFilter minFilter = TexFilter::Nearest, magFilter = TexFilter::Nearest;
  std::array<TexWrap, 3> wrap{TexWrap::Repeat, TexWrap::Repeat, TexWrap::Repeat};  // s, t, r
  std::array<float, 4> borderColor{};  // already in the base format's convention
  float minLod = -1000, maxLod = 1000, lodBias = 0;
  float magSwitch = 0;  // c of §3.8.9: lambda <= c magnifies
  int levelCount = 1;   // levels[0] is the base level, levels[q - base] the last
  // Depth textures: the comparison and where the result goes (the base
  // format says: Luminance, Intensity or Alpha).
  bool depth = false;
  DepthCompare compare = DepthCompare::None;
  DepthMode depthMode = DepthMode::Luminance;
  SampleFn sample = nullptr;  // set by selectSampler()
  // [face][level - base]; face 0 unless a cube map (+X, -X, +Y, -Y, +Z, -Z).
  std::array<std::array<TexLevel, kSamplerLevels>, 6> levels{};
};

}  // namespace softgl::raster
