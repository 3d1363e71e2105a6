#pragma once
// The texture half of the fragment plan. liveUnits has bit u set when unit u
// has an enabled, complete texture: only those units are interpolated,
// sampled and combined.
#include <array>
#include <cstdint>

#include "raster/sampler_plan.hpp"
#include "raster/tex_env_plan.hpp"

namespace softgl::raster {

constexpr int kTextureUnits = 4;

// What a texel contributes (GL 1.5 table 3.15 / 3.22): the sampler writes
// (R,G,B,A) with Alpha -> (0,0,0,A), Luminance -> (L,L,L,1),
// LuminanceAlpha -> (L,L,L,A), Intensity -> (I,I,I,I), RGB -> (R,G,B,1);
// the environment reads the base format to choose its formulas.
enum class TexBaseFormat : uint8_t {
  Alpha,
  Luminance,
  LuminanceAlpha,
  Intensity,
  RGB,
  RGBA,
  Depth
};

struct TextureUnitPlan {
  TexBaseFormat baseFormat = TexBaseFormat::RGBA;
  SamplerPlan sampler;
  TexEnvPlan env;
};

struct TexturePlan {
  uint8_t liveUnits = 0;
  std::array<TextureUnitPlan, kTextureUnits> units{};
};

}  // namespace softgl::raster
