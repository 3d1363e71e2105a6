#pragma once
// glPixelStore (GL 1.5 §3.6.1, §4.3.2): the pack and unpack parameters that
// describe client memory for pixel rectangles.
#include <optional>

#include "state/core/context.hpp"

namespace softgl::state {

// glPixelStorei / glPixelStoref. Booleans accept any value (non-zero is true);
// integers are rounded (glPixelStoref) and must be >= 0; the alignment must
// be 1, 2, 4 or 8. Errors leave the state unchanged.
void pixelStorei(Context& ctx, GLenum pname, GLint param);
void pixelStoref(Context& ctx, GLenum pname, GLfloat param);

// The value of a pixel-store pname for glGet, or nullopt if pname is not one.
std::optional<GLint> pixelStoreValue(const Context& ctx, GLenum pname);

}  // namespace softgl::state
