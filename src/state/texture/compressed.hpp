#pragma once
// Compressed textures (GL 1.5 §3.8.3, §6.1.4). softgl offers no compressed
// internal format: GL_NUM_COMPRESSED_TEXTURE_FORMATS is 0 and
// GL_COMPRESSED_TEXTURE_FORMATS is empty, which §3.8.1 allows. Every
// glCompressedTexImage*D therefore names an unsupported format
// (GL_INVALID_ENUM), and no texture image is compressed, so a
// glCompressedTexSubImage2D/3D cannot match its image's format and
// glGetCompressedTexImage is GL_INVALID_OPERATION.
#include "state/core/context.hpp"

namespace softgl::state {

// glCompressedTexImage*D (any dimension): raises its error.
void rejectCompressedImage(Context& ctx);
// glCompressedTexSubImage{dims}D: raises its error.
void rejectCompressedSubImage(Context& ctx, int dims, GLenum target);
void getCompressedTexImage(Context& ctx, GLenum target, GLint level, void* img);

}  // namespace softgl::state
