#pragma once
// Texture objects, bindings per unit and target, unit enables (GL 1.5 §3.8.12,
// tables 6.17-6.20). An object's images are stored expanded to RGBA8 in the
// sampler's convention (raster/texture_image.hpp); depth images as floats.
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "raster/texture_image.hpp"
#include "state/core/gl_types.hpp"
#include "state/core/state_groups.hpp"

namespace softgl::state {

// Target index: also the priority order of the unit enables, reversed
// (cube > 3D > 2D > 1D).
enum TexTargetIndex : int { kTex1D = 0, kTex2D, kTex3D, kTexCube, kTexTargetCount };

constexpr int kMaxTextureSize = 2048;  // 2^11: levels 0..11
constexpr int kMaxTextureLevels = 12;
constexpr int kMax3DTextureSize = 256;  // 2^8: levels 0..8
constexpr int kMax3DTextureLevels = 9;
constexpr int kMaxCubeMapTextureSize = 2048;
constexpr float kMaxTextureLodBias = 16.0f;

// One level of one face: its size (with the border), the internal format as
// given, and the stored texels.
struct TexImage {
  int width = 0, height = 0, depth = 0;  // including the border (GL_TEXTURE_WIDTH etc.)
  int border = 0;
  GLenum internalFormat = 1;  // GL_TEXTURE_INTERNAL_FORMAT: 1 while undefined
  raster::TexelStore texels;
  bool defined() const { return width > 0 && height > 0 && depth > 0; }
};

// Everything glTexParameter sets (GL_TEXTURE_BIT saves these per bound object).
struct TexParams {
  GLenum minFilter = GL_NEAREST_MIPMAP_LINEAR;
  GLenum magFilter = GL_LINEAR;
  GLenum wrapS = GL_REPEAT, wrapT = GL_REPEAT, wrapR = GL_REPEAT;
  std::array<float, 4> borderColor{0, 0, 0, 0};
  float minLod = -1000.0f, maxLod = 1000.0f;
  int baseLevel = 0, maxLevel = 1000;
  float lodBias = 0.0f;  // GL 1.4 per-object bias (Mesa accepts it in TexParameter)
  float priority = 1.0f;
  bool generateMipmap = false;
  GLenum compareMode = GL_NONE;
  GLenum compareFunc = GL_LEQUAL;
  GLenum depthTextureMode = GL_LUMINANCE;
};

struct TextureObject {
  GLuint name = 0;
  int target = -1;  // TexTargetIndex once first bound
  TexParams params;
  // [face][level]; only face 0 unless a cube map.
  std::array<std::array<TexImage, kMaxTextureLevels>, 6> images{};
};

struct TextureUnitBinding {
  std::array<std::shared_ptr<TextureObject>, kTexTargetCount> bound{};
  std::array<bool, kTexTargetCount> enabled{};  // GL_TEXTURE_1D, _2D, _3D, _CUBE_MAP
};

// Named texture objects, shared between contexts that share display lists
// (GLX 1.4 §3.3.7, OSMesaCreateContextExt's sharelist); a generated name that
// was never bound maps to null. The default objects (name 0) are per context.
// Contexts sharing it may be current in different threads: every access to
// `named` holds `mutex` (what an object holds is the application's to
// synchronise, as GL 1.5 appendix D leaves it).
struct TextureNamespace {
  std::mutex mutex;
  std::map<GLuint, std::shared_ptr<TextureObject>> named;
};

struct TextureObjectState {
  TextureObjectState();
  // The default (name 0) object of each target.
  std::array<std::shared_ptr<TextureObject>, kTexTargetCount> defaults{};
  std::shared_ptr<TextureNamespace> names = std::make_shared<TextureNamespace>();
  // Another context may change the objects: this one re-validates its
  // texture plans when it becomes current and when it rebinds an object.
  bool shared() const { return names.use_count() > 1; }
  std::array<TextureUnitBinding, kMaxTextureUnits> units{};
  // GL_PROXY_TEXTURE_*: image state only, never texels.
  std::array<TextureObject, kTexTargetCount> proxies{};
};

}  // namespace softgl::state
