#pragma once
// glReadPixels (GL 1.5 §4.3.2): errors and the GL enum mapping; the packing
// itself is raster/pixel_pack.
#include "state/core/context.hpp"

namespace softgl::state {

void readPixels(Context& ctx, GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                GLenum type, void* pixels);

}  // namespace softgl::state
