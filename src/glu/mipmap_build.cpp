// gluBuild1D/2DMipmapLevels' cores. 1D images (and GL_BITMAP 2D images) go
// through the 16-bit working form and are uploaded as GL_UNSIGNED_SHORT;
// other 2D images stay in their own type, are rescaled to a power of two when
// needed and halved level by level with the typed kernels. libGLU's
// pixel-store handling is kept, including its quirk of uploading level
// userLevel + 1 (and the first rescaled level) without row padding.
#include "glu/mipmap_build.hpp"

#include <GL/glu.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <new>
#include <vector>

#include "glu/image_store.hpp"
#include "glu/mipmap_kernels.hpp"

namespace softgl::glu {

namespace {

bool inRange(const MipmapRequest& r, GLint level) {
  return r.baseLevel <= level && level <= r.maxLevel;
}

void upload(const MipmapRequest& r, bool oneD, GLint level, GLint w, GLint h, GLenum type,
            const void* data) {
  if (oneD)
    glTexImage1D(r.target, level, r.internalFormat, w, 0, r.format, type, data);
  else
    glTexImage2D(r.target, level, r.internalFormat, w, h, 0, r.format, type, data);
}

// The 16-bit path: the whole image unpacked once, rescaled from it for each
// level (libGLU's scale_internal), uploaded as GL_UNSIGNED_SHORT.
GLint buildFrom16(const MipmapRequest& r, bool oneD, GLint firstLevel, GLint lastLevel,
                  bool ranged) {
  const PixelStoreModes m = currentUnpackModes();
  const int comps = componentsOf(r.format);
  std::vector<uint16_t> image, other;
  try {
    image.resize(std::size_t(r.width) * std::size_t(r.height) * std::size_t(comps));
  } catch (const std::bad_alloc&) {
    return GLU_OUT_OF_MEMORY;
  }
  unpackImage(m, r.width, r.height, r.format, r.type, r.data, image.data());
  UnpackModesRestore restore(m);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  resetUnpackLayout(false);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  GLint w = r.width, h = r.height, nw = r.widthPow, nh = r.heightPow;
  for (GLint level = firstLevel; level <= lastLevel; ++level) {
    if (w != nw || h != nh) {
      try {
        other.resize(std::size_t(nw) * std::size_t(nh) * std::size_t(comps));
      } catch (const std::bad_alloc&) {
        return GLU_OUT_OF_MEMORY;
      }
      scaleImage(comps, w, h, image.data(), nw, nh, other.data());
      image.swap(other);
      w = nw;
      h = nh;
    }
    if (!ranged || inRange(r, level)) upload(r, oneD, level, w, h, GL_UNSIGNED_SHORT, image.data());
    if (nw > 1) nw /= 2;
    if (nh > 1) nh /= 2;
  }
  return 0;
}

// Bytes of a w x h image of the type, rows unpadded (libGLU's image_size).
std::size_t tightBytes(const RawType& t, GLint w, GLint h) {
  return std::size_t(w) * std::size_t(h) * std::size_t(t.groupBytes);
}

}  // namespace

// libGLU restores the image modes only after a 3D build, which is the only
// one to change them; setting them to their own values elsewhere is a no-op.
UnpackModesRestore::~UnpackModesRestore() {
  glPixelStorei(GL_UNPACK_ALIGNMENT, m_.alignment);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, m_.skipRows);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, m_.skipPixels);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, m_.rowLength);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, m_.swapBytes);
  glPixelStorei(GL_UNPACK_SKIP_IMAGES, m_.skipImages);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, m_.imageHeight);
}

RawImage userImage(const MipmapRequest& r, const PixelStoreModes& m, const RawType& t,
                   bool threeD) {
  const GLint groupsPerLine = m.rowLength > 0 ? m.rowLength : r.width;
  const std::size_t rowBytes =
      alignRow(std::size_t(groupsPerLine) * std::size_t(t.groupBytes), m.alignment);
  const GLint rows = threeD && m.imageHeight > 0 ? m.imageHeight : r.height;
  RawImage user;
  user.width = r.width;
  user.height = r.height;
  user.depth = threeD ? r.depth : 1;
  user.rowBytes = rowBytes;
  user.imageBytes = std::size_t(rows) * rowBytes;
  user.data = static_cast<const uint8_t*>(r.data) + std::size_t(m.skipRows) * rowBytes +
              std::size_t(m.skipPixels) * std::size_t(t.groupBytes) +
              (threeD ? std::size_t(m.skipImages) * user.imageBytes : 0);
  user.size = user.imageBytes * std::size_t(user.depth - 1) + rowBytes * std::size_t(r.height - 1) +
              tightBytes(t, r.width, 1);
  user.swap = m.swapBytes && t.elementBytes > 1;
  return user;
}

void resetUnpackLayout(bool images) {
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  if (!images) return;
  glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
}

GLint checkMipmapArgs(GLenum format, GLenum type) {
  if (!legalFormat(format) || !legalType(type)) return GLU_INVALID_ENUM;
  if (format == GL_STENCIL_INDEX) return GLU_INVALID_ENUM;
  if (!legalFormatForType(format, type)) return GLU_INVALID_OPERATION;
  return 0;
}

int exactLog2(GLint value) {
  if (value <= 0) return -1;
  int i = 0;
  for (auto v = static_cast<uint32_t>(value); !(v & 1); v >>= 1) ++i;
  return (static_cast<uint32_t>(value) >> i) == 1 ? i : -1;
}

GLint nearestPower(GLint value) {
  if (value <= 0) return -1;
  GLint i = 1;
  for (auto v = static_cast<uint32_t>(value);; v >>= 1, i *= 2) {
    if (v == 1) return i;
    if (v == 3) return i * 4;
  }
}

void closestFit(GLenum target, GLint width, GLint height, GLint internalFormat, GLenum format,
                GLenum type, GLint& newWidth, GLint& newHeight) {
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  if (version && std::strtod(version, nullptr) >= 1.1) {
    GLint w = nearestPower(width), h = nearestPower(height);
    for (;;) {
      const GLint w1 = w > 1 ? w >> 1 : w, h1 = h > 1 ? h >> 1 : h;
      GLenum proxy = GL_PROXY_TEXTURE_1D;
      if (target == GL_TEXTURE_2D || target == GL_PROXY_TEXTURE_2D)
        proxy = GL_PROXY_TEXTURE_2D;
      else if (target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z)
        proxy = GL_PROXY_TEXTURE_CUBE_MAP;
      if (proxy == GL_PROXY_TEXTURE_1D)
        glTexImage1D(proxy, 1, internalFormat, w1, 0, format, type, nullptr);
      else
        glTexImage2D(proxy, 1, internalFormat, w1, h1, 0, format, type, nullptr);
      GLint fits = 0;
      glGetTexLevelParameteriv(proxy, 1, GL_TEXTURE_WIDTH, &fits);
      if (fits != 0) {
        newWidth = w;
        newHeight = h;
        return;
      }
      if (w == 1 && h == 1) break;  // nothing fits: fall back to the size limit
      w = w1;
      h = h1;
    }
  }
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  newWidth = nearestPower(width);
  if (newWidth > maxSize) newWidth = maxSize;
  newHeight = nearestPower(height);
  if (newHeight > maxSize) newHeight = maxSize;
}

bool legalLevels(GLint userLevel, GLint baseLevel, GLint maxLevel, GLint totalLevels) {
  return !(baseLevel < 0 || baseLevel < userLevel || maxLevel < baseLevel ||
           totalLevels < maxLevel);
}

GLint build1DMipmapLevels(const MipmapRequest& r) {
  return buildFrom16(r, true, r.userLevel, exactLog2(r.widthPow) + r.userLevel, true);
}

GLint build2DMipmapLevels(const MipmapRequest& r) {
  if (r.type == GL_BITMAP) {
    // libGLU's bitmap path sizes the mipmap anew and ignores the level range.
    MipmapRequest b = r;
    closestFit(r.target, r.width, r.height, r.internalFormat, r.format, r.type, b.widthPow,
               b.heightPow);
    const GLint levels = std::max(exactLog2(b.widthPow), exactLog2(b.heightPow));
    return buildFrom16(b, false, 0, levels, false);
  }
  const GLint levels = std::max(exactLog2(r.widthPow), exactLog2(r.heightPow)) + r.userLevel;
  const PixelStoreModes m = currentUnpackModes();
  const RawType t = rawTypeOf(r.format, r.type);
  const RawImage user = userImage(r, m, t, false);
  UnpackModesRestore restore(m);
  resetUnpackLayout(false);

  std::vector<uint8_t> src, dst;
  GLint nw = r.widthPow, nh = r.heightPow, level = r.userLevel;
  try {
    if (r.width == nw && r.height == nh) {
      if (inRange(r, level)) {
        glPixelStorei(GL_UNPACK_ROW_LENGTH, m.rowLength);
        upload(r, false, level, r.width, r.height, r.type, user.data);
      }
      glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
      if (levels == 0) return 0;
      nw = std::max(r.width / 2, 1);
      nh = std::max(r.height / 2, 1);
      src.resize(tightBytes(t, nw, nh));
      if (r.width > 1 || r.height > 1) halveRaw(t, user, src.data());
      ++level;
    } else {
      src.resize(tightBytes(t, nw, nh));
      scaleRaw(t, user, nw, nh, src.data());
    }
  } catch (const std::bad_alloc&) {
    return GLU_OUT_OF_MEMORY;
  }
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  if (inRange(r, level)) upload(r, false, level, nw, nh, r.type, src.data());
  // libGLU halves its row size with the width (truncating for odd widths)
  // and pads and uploads by that figure.
  std::size_t rowsize = std::size_t(nw) * std::size_t(t.groupBytes);
  std::vector<uint8_t> padded;
  for (++level; level <= levels; ++level) {
    RawImage in;
    in.data = src.data();
    in.size = src.size();
    in.width = nw;
    in.height = nh;
    in.rowBytes = rowsize;
    try {
      dst.assign(tightBytes(t, std::max(nw / 2, 1), std::max(nh / 2, 1)), 0);
    } catch (const std::bad_alloc&) {
      return GLU_OUT_OF_MEMORY;
    }
    if (nw > 1 || nh > 1) halveRaw(t, in, dst.data());
    src.swap(dst);
    if (nw > 1) {
      nw /= 2;
      rowsize /= 2;
    }
    if (nh > 1) nh /= 2;
    if (!inRange(r, level)) continue;
    const std::size_t padRow = alignRow(rowsize, m.alignment);
    if (padRow == rowsize) {
      upload(r, false, level, nw, nh, r.type, src.data());
      continue;
    }
    try {
      padded.assign(padRow * std::size_t(nh), 0);
    } catch (const std::bad_alloc&) {
      return GLU_OUT_OF_MEMORY;
    }
    for (GLint y = 0; y < nh; ++y) {
      const std::size_t from = std::size_t(y) * rowsize;
      const std::size_t n = from < src.size() ? std::min(rowsize, src.size() - from) : 0;
      std::memcpy(padded.data() + std::size_t(y) * padRow, src.data() + from, n);
    }
    upload(r, false, level, nw, nh, r.type, padded.data());
  }
  return 0;
}

}  // namespace softgl::glu
