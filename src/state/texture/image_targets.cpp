// Image targets, level limits, completeness and the last mipmap level
// (GL 1.5 §3.8.1, §3.8.8, §3.8.10).
#include <algorithm>

#include <GL/glext.h>

#include "state/texture/commands.hpp"

namespace softgl::state {

bool imageTargetOf(GLenum target, int dims, bool allowProxy, ImageTarget& out) {
  out = {};
  switch (dims) {
    case 1:
      if (target == GL_TEXTURE_1D || (allowProxy && target == GL_PROXY_TEXTURE_1D)) {
        out = {kTex1D, 0, target == GL_PROXY_TEXTURE_1D};
        return true;
      }
      return false;
    case 2:
      if (target == GL_TEXTURE_2D || (allowProxy && target == GL_PROXY_TEXTURE_2D)) {
        out = {kTex2D, 0, target == GL_PROXY_TEXTURE_2D};
        return true;
      }
      if (target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z) {
        out = {kTexCube, static_cast<int>(target - GL_TEXTURE_CUBE_MAP_POSITIVE_X), false};
        return true;
      }
      if (allowProxy && target == GL_PROXY_TEXTURE_CUBE_MAP) {
        out = {kTexCube, 0, true};
        return true;
      }
      return false;
    case 3:
      if (target == GL_TEXTURE_3D || (allowProxy && target == GL_PROXY_TEXTURE_3D)) {
        out = {kTex3D, 0, target == GL_PROXY_TEXTURE_3D};
        return true;
      }
      return false;
    default:
      return false;
  }
}

TextureObject& imageObject(Context& ctx, const ImageTarget& t) {
  if (t.proxy) return ctx.texture.objects.proxies[static_cast<size_t>(t.target)];
  return boundTexture(ctx, t.target);
}

bool validTextureSize(int size, int border) {
  const int inner = size - 2 * border;
  return size >= 0 && (inner == 0 || (inner > 0 && (inner & (inner - 1)) == 0));
}

int maxLevelsOf(int target) {
  return target == kTex3D ? kMax3DTextureLevels : kMaxTextureLevels;
}

int maxSizeOf(int target) {
  return target == kTex3D     ? kMax3DTextureSize
         : target == kTexCube ? kMaxCubeMapTextureSize
                              : kMaxTextureSize;
}

namespace {

int log2Floor(int v) {
  int l = 0;
  while (v > 1) {
    v >>= 1;
    ++l;
  }
  return l;
}

bool mipmapFilter(GLenum f) {
  return f != GL_NEAREST && f != GL_LINEAR;
}

// The image dimensions without the border that matter for the target.
void innerSize(const TexImage& im, int target, int& w, int& h, int& d) {
  w = im.width - 2 * im.border;
  h = target == kTex1D ? 1 : im.height - 2 * im.border;
  d = target == kTex3D ? im.depth - 2 * im.border : 1;
}

}  // namespace

int lastMipLevel(const TextureObject& obj) {
  const int base = obj.params.baseLevel;
  if (base >= maxLevelsOf(obj.target)) return base;
  const TexImage& im = obj.images[0][static_cast<size_t>(base)];
  int w, h, d;
  innerSize(im, obj.target, w, h, d);
  const int p = log2Floor(std::max({w, h, d, 1})) + base;
  return std::min(p, obj.params.maxLevel);
}

bool textureComplete(const TextureObject& obj) {
  const TexParams& p = obj.params;
  const int base = p.baseLevel;
  if (obj.target < 0 || base >= maxLevelsOf(obj.target)) return false;
  const int faces = obj.target == kTexCube ? 6 : 1;
  const TexImage& b0 = obj.images[0][static_cast<size_t>(base)];
  if (!b0.defined()) return false;
  // Cube maps: six square base images of one size and format (§3.8.10).
  for (int f = 1; f < faces; ++f) {
    const TexImage& bf = obj.images[static_cast<size_t>(f)][static_cast<size_t>(base)];
    if (bf.width != b0.width || bf.height != b0.height || bf.border != b0.border ||
        bf.internalFormat != b0.internalFormat)
      return false;
  }
  if (!mipmapFilter(p.minFilter)) return true;
  if (p.maxLevel < base) return false;
  const int q = lastMipLevel(obj);
  if (q >= maxLevelsOf(obj.target)) return false;
  for (int f = 0; f < faces; ++f) {
    int w, h, d;
    innerSize(obj.images[static_cast<size_t>(f)][static_cast<size_t>(base)], obj.target, w, h, d);
    for (int l = base + 1; l <= q; ++l) {
      w = std::max(w / 2, 1);
      h = std::max(h / 2, 1);
      d = std::max(d / 2, 1);
      const TexImage& im = obj.images[static_cast<size_t>(f)][static_cast<size_t>(l)];
      int iw, ih, id;
      innerSize(im, obj.target, iw, ih, id);
      if (!im.defined() || iw != w || ih != h || id != d || im.border != b0.border ||
          im.internalFormat != b0.internalFormat)
        return false;
    }
  }
  return true;
}

}  // namespace softgl::state
