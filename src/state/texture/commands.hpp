#pragma once
// Texture objects, images and parameters (GL 1.5 §3.8, §6.1.3-6.1.4): the
// semantics behind the texture entry points. Errors exactly per the spec.
#include <cstdint>
#include <memory>
#include <vector>

#include "raster/pixel_unpack.hpp"
#include "state/core/context.hpp"
#include "state/texture/object_state.hpp"

namespace softgl::state {

// --- objects (objects.cpp) -------------------------------------------
void genTextures(Context& ctx, GLsizei n, GLuint* names);
void deleteTextures(Context& ctx, GLsizei n, const GLuint* names);
void bindTexture(Context& ctx, GLenum target, GLuint name);
GLboolean isTexture(Context& ctx, GLuint name);
void prioritizeTextures(Context& ctx, GLsizei n, const GLuint* names, const GLfloat* priorities);
GLboolean areTexturesResident(Context& ctx, GLsizei n, const GLuint* names, GLboolean* residences);

// The target index of a bind/enable/parameter target (GL_TEXTURE_1D .. CUBE_MAP).
int targetIndexOf(GLenum target);  // -1 if none
// The object bound to target index `t` on the active unit.
TextureObject& boundTexture(Context& ctx, int t);

// --- parameters (params.cpp) ------------------------------------------
void texParameterf(Context& ctx, GLenum target, GLenum pname, GLfloat param);
void texParameteri(Context& ctx, GLenum target, GLenum pname, GLint param);
void texParameterfv(Context& ctx, GLenum target, GLenum pname, std::array<GLfloat, 4> params);
void texParameteriv(Context& ctx, GLenum target, GLenum pname, std::array<GLint, 4> params);
void getTexParameterfv(Context& ctx, GLenum target, GLenum pname, GLfloat* params);
void getTexParameteriv(Context& ctx, GLenum target, GLenum pname, GLint* params);
// Values a pname of glTexParameter*v takes (0 for an unknown pname).
int texParameterCount(GLenum pname);

// --- images (image_specify.cpp, image_copy.cpp) -------------------------------
// The client pixels of a texture image command: the caller's memory with the
// unpack state at call time, or the copy a display list made at compile time.
struct TexSource {
  const void* data = nullptr;
  raster::UnpackLayout layout;
  std::shared_ptr<const std::vector<uint8_t>> copy;  // owns `data` in a display list
  bool outOfMemory = false;                          // the copy could not be made
};
TexSource texSource(Context& ctx, GLsizei w, GLsizei h, GLsizei d, GLenum format, GLenum type,
                    const void* data);

void texImage(Context& ctx, int dims, GLenum target, GLint level, GLint internalFormat,
              GLsizei width, GLsizei height, GLsizei depth, GLint border, GLenum format,
              GLenum type, const TexSource& src);
void texSubImage(Context& ctx, int dims, GLenum target, GLint level, GLint xoffset, GLint yoffset,
                 GLint zoffset, GLsizei width, GLsizei height, GLsizei depth, GLenum format,
                 GLenum type, const TexSource& src);
void copyTexImage(Context& ctx, int dims, GLenum target, GLint level, GLenum internalFormat,
                  GLint x, GLint y, GLsizei width, GLsizei height, GLint border);
void copyTexSubImage(Context& ctx, int dims, GLenum target, GLint level, GLint xoffset,
                     GLint yoffset, GLint zoffset, GLint x, GLint y, GLsizei width, GLsizei height);

// --- queries (level_params.cpp) -----------------------------------------------
void getTexImage(Context& ctx, GLenum target, GLint level, GLenum format, GLenum type,
                 void* pixels);
void getTexLevelParameterfv(Context& ctx, GLenum target, GLint level, GLenum pname,
                            GLfloat* params);
void getTexLevelParameteriv(Context& ctx, GLenum target, GLint level, GLenum pname, GLint* params);

// --- internal (image_targets.cpp) -----------------------------------------------
// An image target: which object of the active unit (or proxy) and which face.
struct ImageTarget {
  int target = -1;  // TexTargetIndex
  int face = 0;
  bool proxy = false;
};
// Valid targets for glTexImage<dims>D (proxies included when allowProxy).
bool imageTargetOf(GLenum target, int dims, bool allowProxy, ImageTarget& out);
TextureObject& imageObject(Context& ctx, const ImageTarget& t);
// The targets of glGetTexImage and glGetCompressedTexImage (§6.1.4): no
// proxies, faces rather than the cube map.
bool getImageTarget(GLenum target, ImageTarget& it);
// A width/height/depth including the border: 0 or 2^k + 2 * border (GL 1.5 §3.8.1).
bool validTextureSize(int size, int border);
// Levels a target's images may have, and the largest size.
int maxLevelsOf(int target);
int maxSizeOf(int target);
// Rebuilds levels base+1..q from the base level when GENERATE_MIPMAP is on
// (mipmap_generate.cpp).
void generateMipmaps(TextureObject& obj, int face);
// Texture completeness (GL 1.5 §3.8.10) of an object for its minification filter.
bool textureComplete(const TextureObject& obj);
// The last level q of the mipmap array (§3.8.8), from the base level's size.
int lastMipLevel(const TextureObject& obj);

}  // namespace softgl::state
