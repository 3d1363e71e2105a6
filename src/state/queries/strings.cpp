// glGetString (GL 1.5 §6.1.11).
#include "state/core/gl_checks.hpp"
#include "state/queries/commands.hpp"

namespace softgl::state {

namespace {

// Keep in step with project(softgl VERSION ...) in CMakeLists.txt.
constexpr const char kVendor[] = "softgl";
constexpr const char kRenderer[] = "softgl software rasterizer";
// GL_VERSION says 1.5: every GL 1.2-1.5 feature is implemented (the imaging
// subset is optional and not offered).
constexpr const char kVersion[] = "1.5 softgl 0.1.0";
// Only extensions whose every command and token works on main, in the
// alphabetical order of their names; add one when its feature lands. The
// ctest check_extensions checks each one's commands against gl.xml.
constexpr const char kExtensions[] =
    "GL_ARB_depth_texture "
    "GL_ARB_multisample "
    "GL_ARB_multitexture "
    "GL_ARB_occlusion_query "
    "GL_ARB_point_parameters "
    "GL_ARB_shadow "
    "GL_ARB_texture_border_clamp "
    "GL_ARB_texture_cube_map "
    "GL_ARB_texture_env_add "
    "GL_ARB_texture_env_combine "
    "GL_ARB_texture_env_crossbar "
    "GL_ARB_texture_env_dot3 "
    "GL_ARB_texture_mirrored_repeat "
    "GL_ARB_transpose_matrix "
    "GL_ARB_vertex_buffer_object "
    "GL_ARB_window_pos "
    "GL_EXT_bgra "
    "GL_EXT_blend_color "
    "GL_EXT_blend_func_separate "
    "GL_EXT_blend_minmax "
    "GL_EXT_blend_subtract "
    "GL_EXT_draw_range_elements "
    "GL_EXT_fog_coord "
    "GL_EXT_multi_draw_arrays "
    "GL_EXT_packed_pixels "
    "GL_EXT_point_parameters "
    "GL_EXT_rescale_normal "
    "GL_EXT_secondary_color "
    "GL_EXT_separate_specular_color "
    "GL_EXT_stencil_wrap "
    "GL_EXT_texture3D "
    "GL_EXT_texture_env_add "
    "GL_EXT_texture_env_combine "
    "GL_EXT_texture_lod_bias "
    "GL_NV_blend_square "
    "GL_SGIS_generate_mipmap "
    "GL_SGIS_texture_edge_clamp "
    "GL_SGIS_texture_lod";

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
