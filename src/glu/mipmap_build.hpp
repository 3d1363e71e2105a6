#pragma once
// The cores of gluBuild1D/2D/3DMipmaps(Levels) (GLU 1.3 §3.2), calling
// glTexImage as libGLU does: the same levels, sizes, pixel-store settings and
// data, so the texture images come out byte for byte the same.
#include <GL/gl.h>

#include "glu/image_store.hpp"
#include "glu/mipmap_kernels.hpp"

namespace softgl::glu {

// Puts back the unpack modes libGLU changes on the way out.
class UnpackModesRestore {
 public:
  explicit UnpackModesRestore(const PixelStoreModes& m) : m_(m) {}
  ~UnpackModesRestore();
  UnpackModesRestore(const UnpackModesRestore&) = delete;
  UnpackModesRestore& operator=(const UnpackModesRestore&) = delete;

 private:
  PixelStoreModes m_;
};

// Zeroes the unpack skips and row length (and, for 3D, the image skip and
// height) before libGLU's uploads of its own tight images.
void resetUnpackLayout(bool images);

// libGLU's argument check: 0, GLU_INVALID_ENUM or GLU_INVALID_OPERATION.
GLint checkMipmapArgs(GLenum format, GLenum type);
// log2 of a power of two, -1 otherwise.
int exactLog2(GLint value);
// libGLU's rounding of a size to a power of two (3 -> 4, 5 -> 4, 6 -> 8).
GLint nearestPower(GLint value);
// The largest power-of-two size near width x height whose mipmap fits (by
// proxy textures at level 1).
// The same for 3D textures (libGLU's closestFit3D: no version check, and
// 1x1x1 when nothing fits).
void closestFit3D(GLenum target, GLint width, GLint height, GLint depth, GLint internalFormat,
                  GLenum format, GLenum type, GLint& newWidth, GLint& newHeight, GLint& newDepth);
void closestFit(GLenum target, GLint width, GLint height, GLint internalFormat, GLenum format,
                GLenum type, GLint& newWidth, GLint& newHeight);
bool legalLevels(GLint userLevel, GLint baseLevel, GLint maxLevel, GLint totalLevels);

struct MipmapRequest {
  GLenum target;
  GLint internalFormat;
  GLint width, height;        // the user's image (height 1 for 1D)
  GLint widthPow, heightPow;  // the size of level userLevel
  GLenum format, type;
  GLint userLevel, baseLevel, maxLevel;
  const void* data;
  GLint depth = 1, depthPow = 1;  // 3D only
};

// The user's image as libGLU's typed kernels read it: the skips applied,
// rows padded to the alignment, images apart by IMAGE_HEIGHT rows (3D only).
RawImage userImage(const MipmapRequest& r, const PixelStoreModes& m, const RawType& t, bool threeD);

GLint build1DMipmapLevels(const MipmapRequest& r);
GLint build2DMipmapLevels(const MipmapRequest& r);
GLint build3DMipmapLevels(const MipmapRequest& r);

}  // namespace softgl::glu
