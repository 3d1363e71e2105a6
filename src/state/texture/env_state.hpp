#pragma once
// Per-unit texture environment, combine and texture coordinate generation
// (GL 1.5 §2.11.4, §3.8.13; tables 6.17, 6.21). Written by env.cpp
// and texgen.cpp; glTexEnv/glTexGen act on ctx.transform.activeTexture.
#include <array>

#include <glm/glm.hpp>

#include "state/core/gl_types.hpp"

namespace softgl::state {

constexpr int kTexEnvUnits = 4;  // = kMaxTextureUnits (static_assert in env.cpp)

struct TexEnvUnit {
  GLenum mode = GL_MODULATE;
  glm::vec4 color{0.0f};  // GL_TEXTURE_ENV_COLOR, clamped to [0,1] when set
  GLenum combineRgb = GL_MODULATE, combineAlpha = GL_MODULATE;
  std::array<GLenum, 3> sourceRgb{GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
  std::array<GLenum, 3> sourceAlpha{GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
  std::array<GLenum, 3> operandRgb{GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA};
  std::array<GLenum, 3> operandAlpha{GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA};
  float rgbScale = 1.0f, alphaScale = 1.0f;
  float lodBias = 0.0f;  // GL_TEXTURE_FILTER_CONTROL / GL_TEXTURE_LOD_BIAS (1.4): read by sampling
};

// One of S, T, R, Q.
struct TexGenCoord {
  GLenum mode = GL_EYE_LINEAR;
  glm::dvec4 objectPlane{0.0};
  glm::dvec4 eyePlane{0.0};  // transformed by the inverse modelview at glTexGen time
};

struct TexGenUnit {
  std::array<TexGenCoord, 4> coord{
      TexGenCoord{GL_EYE_LINEAR, {1, 0, 0, 0}, {1, 0, 0, 0}},
      TexGenCoord{GL_EYE_LINEAR, {0, 1, 0, 0}, {0, 1, 0, 0}},
      TexGenCoord{},
      TexGenCoord{},
  };
  std::array<bool, 4> enabled{};  // GL_TEXTURE_GEN_S..Q
};

struct TextureEnvState {
  std::array<TexEnvUnit, kTexEnvUnits> units{};
  std::array<TexGenUnit, kTexEnvUnits> gen{};
};

}  // namespace softgl::state
