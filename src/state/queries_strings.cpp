// glGetString (GL 1.5 §6.1.11).
#include "state/gl_checks.hpp"
#include "state/queries.hpp"

namespace softgl::state {

namespace {

// Keep in step with project(softgl VERSION ...) in CMakeLists.txt.
constexpr const char kVendor[] = "softgl";
constexpr const char kRenderer[] = "softgl software rasterizer";
// GL_VERSION says 1.1: texturing, pixel rectangles (glDrawPixels, glBitmap,
// glCopyPixels), fog, blending, alpha and stencil tests and the later 1.2-1.5
// features (3D textures, buffer objects, ...) are not implemented yet, and a
// program that trusts the version would call them. Raise it with them.
constexpr const char kVersion[] = "1.1 softgl 0.1.0";
// Only extensions whose every command and token works on main, in the
// alphabetical order of their names; add one when its feature lands.
constexpr const char kExtensions[] =
    "GL_ARB_multisample GL_ARB_occlusion_query GL_ARB_transpose_matrix "
    "GL_ARB_vertex_buffer_object GL_EXT_draw_range_elements GL_EXT_multi_draw_arrays "
    "GL_EXT_rescale_normal";

const GLubyte* bytes(const char* s) {
  return reinterpret_cast<const GLubyte*>(s);
}

}  // namespace

const GLubyte* getString(Context& ctx, GLenum name) {
  if (rejectInsideBeginEnd(ctx)) return nullptr;
  switch (name) {
    case GL_VENDOR:
      return bytes(kVendor);
    case GL_RENDERER:
      return bytes(kRenderer);
    case GL_VERSION:
      return bytes(kVersion);
    case GL_EXTENSIONS:
      return bytes(kExtensions);
    default:
      ctx.setError(GL_INVALID_ENUM);
      return nullptr;
  }
}

}  // namespace softgl::state
