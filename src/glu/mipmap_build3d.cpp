// gluBuild3DMipmapLevels' core, calling glTexImage3D as libGLU does: the
// same levels, sizes, pixel-store settings and bytes. Its choices, kept:
// - level userLevel, when it is the user's image, is uploaded with the row
//   length and image height reset to 0 (so a user's ROW_LENGTH or
//   IMAGE_HEIGHT is ignored there, though the halving honours them);
// - a rescale goes through the 16-bit form (gluScaleImage3D), unpacked with
//   those reset modes and packed with the pack modes;
// - every later level is uploaded unpadded under the user's alignment, and
//   the row-size bookkeeping does not follow the width once the height is 1.
// libGLU works in two buffers reused level after level, and some of its
// walks read past the current level into what the buffer held before; the
// buffers here have its sizes and reuse, so those reads agree. Past its
// allocations libGLU reads arbitrary memory, and these read zeros.
#include <GL/glu.h>

#include <algorithm>
#include <cstring>
#include <new>
#include <vector>

#include "glu/image_store.hpp"
#include "glu/mipmap_build.hpp"
#include "glu/mipmap_kernels.hpp"

namespace softgl::glu {

namespace {

struct Size3 {
  GLint w = 1, h = 1, d = 1;
  Size3 half() const { return {std::max(w / 2, 1), std::max(h / 2, 1), std::max(d / 2, 1)}; }
};

std::size_t tightBytes(const RawType& t, Size3 s) {
  return std::size_t(s.w) * std::size_t(s.h) * std::size_t(s.d) * std::size_t(t.groupBytes);
}

// What glTexImage3D reads for an unpadded image under `alignment`.
std::size_t uploadBytes(const RawType& t, Size3 s, GLint alignment) {
  return alignRow(std::size_t(s.w) * std::size_t(t.groupBytes), alignment) * std::size_t(s.h) *
         std::size_t(s.d);
}

// One of libGLU's working buffers: `size` bytes as it allocates them, then
// zeros for the padded upload.
struct WorkImage {
  std::vector<uint8_t> bytes;
  std::size_t size = 0;
  void allocate(std::size_t n, std::size_t readable) {
    size = n;
    bytes.assign(std::max(n, readable), 0);
  }
};

RawImage view(const WorkImage& b, Size3 s, std::size_t rowBytes, std::size_t imageBytes) {
  RawImage in;
  in.data = b.bytes.data();
  in.size = b.size;
  in.width = s.w;
  in.height = s.h;
  in.depth = s.d;
  in.rowBytes = rowBytes;
  in.imageBytes = imageBytes;
  return in;
}

void halveAny(const RawType& t, const RawImage& in, uint8_t* out) {
  if (in.depth > 1)
    halveRaw3D(t, in, out);
  else
    halveRaw(t, in, out);
}

// gluScaleImage3D as the core calls it: through 16 bits, unpacked with the
// current (reset) unpack modes and packed with the pack modes.
void scale3D(const MipmapRequest& r, const void* user, Size3 to, WorkImage& out) {
  const PixelStoreModes unpack = currentUnpackModes(), pack = currentPackModes();
  const auto comps = std::size_t(componentsOf(r.format));
  std::vector<uint16_t> before(std::size_t(r.width) * std::size_t(r.height) * std::size_t(r.depth) *
                               comps);
  std::vector<uint16_t> after(std::size_t(to.w) * std::size_t(to.h) * std::size_t(to.d) * comps);
  unpackImage3D(unpack, r.width, r.height, r.depth, r.format, r.type, user, before.data());
  scaleImage3D(int(comps), r.width, r.height, r.depth, before.data(), to.w, to.h, to.d,
               after.data());
  // The pack modes may pad and skip past libGLU's tight buffer; pack into
  // room for them and keep the buffer's bytes.
  std::vector<uint8_t> packed(imageExtent(pack, to.w, to.h, to.d, r.format, r.type));
  packImage3D(pack, to.w, to.h, to.d, r.format, r.type, after.data(), packed.data());
  std::memcpy(out.bytes.data(), packed.data(), std::min(out.size, packed.size()));
}

}  // namespace

void closestFit3D(GLenum target, GLint width, GLint height, GLint depth, GLint internalFormat,
                  GLenum format, GLenum type, GLint& newWidth, GLint& newHeight, GLint& newDepth) {
  (void)target;  // libGLU asks the 3D proxy whatever the target
  Size3 s{nearestPower(width), nearestPower(height), nearestPower(depth)};
  for (;;) {
    const Size3 one{s.w > 1 ? s.w >> 1 : s.w, s.h > 1 ? s.h >> 1 : s.h, s.d > 1 ? s.d >> 1 : s.d};
    glTexImage3D(GL_PROXY_TEXTURE_3D, 1, internalFormat, one.w, one.h, one.d, 0, format, type,
                 nullptr);
    GLint fits = 0;
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, 1, GL_TEXTURE_WIDTH, &fits);
    if (fits != 0) break;
    if (s.w == 1 && s.h == 1 && s.d == 1) break;  // a 1x1x1 texture must fit
    s = one;
  }
  newWidth = s.w;
  newHeight = s.h;
  newDepth = s.d;
}

GLint build3DMipmapLevels(const MipmapRequest& r) {
  Size3 size{r.widthPow, r.heightPow, r.depthPow};
  const GLint levels =
      std::max({exactLog2(size.w), exactLog2(size.h), exactLog2(size.d)}) + r.userLevel;
  const PixelStoreModes m = currentUnpackModes();
  const RawType t = rawTypeOf(r.format, r.type);
  const RawImage user = userImage(r, m, t, true);

  UnpackModesRestore restore(m);
  resetUnpackLayout(true);
  const auto inRange = [&](GLint level) { return r.baseLevel <= level && level <= r.maxLevel; };
  const auto upload = [&](GLint level, Size3 s, const void* data) {
    if (inRange(level))
      glTexImage3D(r.target, level, r.internalFormat, s.w, s.h, s.d, 0, r.format, r.type, data);
  };

  WorkImage src, dst;
  GLint level = r.userLevel;
  try {
    if (r.width == size.w && r.height == size.h && r.depth == size.d) {
      upload(level, size, user.data);
      if (levels == 0) return 0;
      const Size3 next = size.half();
      src.allocate(tightBytes(t, next), uploadBytes(t, next, m.alignment));
      halveAny(t, user, src.bytes.data());
      dst.allocate(tightBytes(t, next), uploadBytes(t, next, m.alignment));
      size = next;
      ++level;
    } else {
      src.allocate(tightBytes(t, size), uploadBytes(t, size, m.alignment));
      scale3D(r, user.data, size, src);
      if (levels != 0)
        dst.allocate(tightBytes(t, size.half()), uploadBytes(t, size.half(), m.alignment));
    }
  } catch (const std::bad_alloc&) {
    return GLU_OUT_OF_MEMORY;
  }
  std::size_t rowSize = std::size_t(size.w) * std::size_t(t.groupBytes);
  std::size_t imageSize = rowSize * std::size_t(size.h);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  upload(level, size, src.bytes.data());
  for (++level; level <= levels; ++level) {
    halveAny(t, view(src, size, rowSize, imageSize), dst.bytes.data());
    std::swap(src, dst);
    if (size.w > 1) {
      size.w /= 2;
      rowSize /= 2;
    }
    if (size.h > 1) {
      size.h /= 2;
      imageSize = rowSize * std::size_t(size.h);
    }
    if (size.d > 1) size.d /= 2;
    upload(level, size, src.bytes.data());
  }
  return 0;
}

}  // namespace softgl::glu
