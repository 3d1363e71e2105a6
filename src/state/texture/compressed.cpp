// Compressed texture commands with an empty format list (see the header).
#include "state/texture/compressed.hpp"

#include "state/core/gl_checks.hpp"
#include "state/texture/commands.hpp"

namespace softgl::state {

// A bad target and an unsupported format are both GL_INVALID_ENUM, and with
// an empty format list every format is unsupported: every image call that
// gets past Begin/End ends in that error.
void rejectCompressedImage(Context& ctx) {
  if (rejectInsideBeginEnd(ctx)) return;
  ctx.setError(GL_INVALID_ENUM);
}

// A sub-image must match the compressed format of the image it modifies
// (§3.8.3): a 2D or 3D image never has one, so a valid 2D/3D target is
// GL_INVALID_OPERATION, as Mesa reports; a bad target and any 1D call (no
// 1D image is compressed either, and no format exists for it) are
// GL_INVALID_ENUM.
void rejectCompressedSubImage(Context& ctx, int dims, GLenum target) {
  if (rejectInsideBeginEnd(ctx)) return;
  const bool face =
      target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z;
  const bool valid =
      (dims == 2 && (target == GL_TEXTURE_2D || face)) || (dims == 3 && target == GL_TEXTURE_3D);
  ctx.setError(valid ? GL_INVALID_OPERATION : GL_INVALID_ENUM);
}

void getCompressedTexImage(Context& ctx, GLenum target, GLint level, void*) {
  if (rejectInsideBeginEnd(ctx)) return;
  ImageTarget it;
  if (!getImageTarget(target, it)) return ctx.setError(GL_INVALID_ENUM);
  if (level < 0 || level >= maxLevelsOf(it.target)) return ctx.setError(GL_INVALID_VALUE);
  // Whether the level exists or not, it holds no compressed image.
  ctx.setError(GL_INVALID_OPERATION);
}

}  // namespace softgl::state
