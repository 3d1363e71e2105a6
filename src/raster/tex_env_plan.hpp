#pragma once
// How one texture unit combines its texel with the incoming colour (GL 1.5
// §3.13, tables 3.22-3.24). Resolved by state::buildTextureEnvPlans: the
// environment stage is a template instance for the mode (and base format or
// combine functions), so no per-fragment code branches on these.
#include <array>
#include <cstdint>

namespace softgl::raster {

enum class TexEnvMode : uint8_t { Replace, Modulate, Decal, Blend, Add, Combine };

enum class CombineFunc : uint8_t {
  Replace,
  Modulate,
  Add,
  AddSigned,
  Interpolate,
  Subtract,
  Dot3Rgb,
  Dot3Rgba
};

// Where a combine argument comes from. Texture0..3 are units (GL_TEXTURE is
// resolved to the unit's own); a unit that is not live reads (0,0,0,0)
// (GL 1.5 §3.13.2 leaves the result undefined; Mesa reads zero as well).
// Primary reads the fragment's colour before texturing.
enum class CombineSource : uint8_t {
  Texture0,
  Texture1,
  Texture2,
  Texture3,
  Constant,
  Primary,
  Previous,
  Zero
};

enum class CombineOperand : uint8_t { SrcColor, OneMinusSrcColor, SrcAlpha, OneMinusSrcAlpha };

struct TexEnvPlan {
  TexEnvMode mode = TexEnvMode::Modulate;
  std::array<float, 4> color{};  // GL_TEXTURE_ENV_COLOR (BLEND and CONSTANT)
  CombineFunc rgbFunc = CombineFunc::Modulate, alphaFunc = CombineFunc::Modulate;
  std::array<CombineSource, 3> rgbSource{CombineSource::Texture0, CombineSource::Previous,
                                         CombineSource::Constant};
  std::array<CombineSource, 3> alphaSource{CombineSource::Texture0, CombineSource::Previous,
                                           CombineSource::Constant};
  std::array<CombineOperand, 3> rgbOperand{CombineOperand::SrcColor, CombineOperand::SrcColor,
                                           CombineOperand::SrcAlpha};
  std::array<CombineOperand, 3> alphaOperand{CombineOperand::SrcAlpha, CombineOperand::SrcAlpha,
                                             CombineOperand::SrcAlpha};
  float rgbScale = 1.0f, alphaScale = 1.0f;
};

}  // namespace softgl::raster
