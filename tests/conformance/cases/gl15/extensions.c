/* The GL 1.2-1.5 extensions softgl advertises are advertised by Mesa too, and their entry points
 * resolve through OSMesaGetProcAddress; GL_ARB_imaging is not required (and softgl does not list
 * it), so it is not logged. */
#define GL_GLEXT_PROTOTYPES
#include <string.h>

#include "case.h"

static int has(const char* name) {
  const char* all = (const char*)glGetString(GL_EXTENSIONS);
  size_t n = strlen(name);
  for (const char* p = all; p && (p = strstr(p, name)) != NULL; p += n)
    if ((p == all || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return 1;
  return 0;
}

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  static const char* const ext[] = {"GL_ARB_multisample",
                                    "GL_ARB_occlusion_query",
                                    "GL_ARB_point_parameters",
                                    "GL_ARB_transpose_matrix",
                                    "GL_ARB_vertex_buffer_object",
                                    "GL_ARB_window_pos",
                                    "GL_EXT_bgra",
                                    "GL_EXT_blend_color",
                                    "GL_EXT_blend_func_separate",
                                    "GL_EXT_blend_minmax",
                                    "GL_EXT_blend_subtract",
                                    "GL_EXT_draw_range_elements",
                                    "GL_EXT_fog_coord",
                                    "GL_EXT_multi_draw_arrays",
                                    "GL_EXT_packed_pixels",
                                    "GL_EXT_point_parameters",
                                    "GL_EXT_rescale_normal",
                                    "GL_EXT_secondary_color",
                                    "GL_EXT_separate_specular_color",
                                    "GL_EXT_stencil_wrap",
                                    "GL_NV_blend_square",
                                    "GL_ARB_depth_texture",
                                    "GL_ARB_multitexture",
                                    "GL_ARB_shadow",
                                    "GL_ARB_texture_border_clamp",
                                    "GL_ARB_texture_cube_map",
                                    "GL_ARB_texture_env_add",
                                    "GL_ARB_texture_env_combine",
                                    "GL_ARB_texture_env_crossbar",
                                    "GL_ARB_texture_env_dot3",
                                    "GL_ARB_texture_mirrored_repeat",
                                    "GL_EXT_texture3D",
                                    "GL_EXT_texture_env_add",
                                    "GL_EXT_texture_env_combine",
                                    "GL_EXT_texture_lod_bias",
                                    "GL_SGIS_generate_mipmap",
                                    "GL_SGIS_texture_edge_clamp",
                                    "GL_SGIS_texture_lod"};
  for (unsigned i = 0; i < sizeof ext / sizeof ext[0]; ++i) log_int(ext[i], has(ext[i]));
  static const char* const procs[] = {"glBindBufferARB",
                                      "glBufferDataARB",
                                      "glMapBufferARB",
                                      "glGetBufferPointervARB",
                                      "glGenQueriesARB",
                                      "glGetQueryObjectuivARB",
                                      "glLoadTransposeMatrixfARB",
                                      "glMultTransposeMatrixdARB",
                                      "glSampleCoverageARB",
                                      "glDrawRangeElementsEXT",
                                      "glMultiDrawArraysEXT",
                                      "glMultiDrawElementsEXT",
                                      "glPointParameterfARB",
                                      "glPointParameterfvEXT",
                                      "glWindowPos2iARB",
                                      "glWindowPos3fvARB",
                                      "glBlendColorEXT",
                                      "glBlendEquationEXT",
                                      "glBlendFuncSeparateEXT",
                                      "glFogCoordfEXT",
                                      "glFogCoordPointerEXT",
                                      "glSecondaryColor3ubEXT",
                                      "glSecondaryColorPointerEXT",
                                      "glActiveTextureARB",
                                      "glClientActiveTextureARB",
                                      "glMultiTexCoord2fARB",
                                      "glTexImage3DEXT"};
  for (unsigned i = 0; i < sizeof procs / sizeof procs[0]; ++i)
    log_int(procs[i], OSMesaGetProcAddress(procs[i]) != NULL);
  return case_finish();
}
