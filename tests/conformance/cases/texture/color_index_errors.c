/* The errors of GL_COLOR_INDEX texture images (GL 1.5 §3.8.1, §3.6.4): COLOR_INDEX for a
 * DEPTH_COMPONENT texture, image or sub-image (INVALID_OPERATION: the base internal format is
 * DEPTH_COMPONENT and the format is not), GL_BITMAP with a colour format (INVALID_ENUM), a packed
 * type with COLOR_INDEX (INVALID_OPERATION), STENCIL_INDEX (not allowed: INVALID_ENUM); after
 * each, the texture keeps its image. */
#include "color_index_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  ci_maps(16, 16, 8, 2);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  GLubyte base[4 * 16];
  GLushort idx[16];
  ci_test_data(base, idx);
  static const GLubyte bits[4] = {0xA5, 0x3C, 0xF0, 0x81};
  GLfloat depth[16];
  for (int i = 0; i < 16; ++i) depth[i] = (GLfloat)i / 15.0f;
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
  log_error("depth texture");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_COLOR_INDEX, GL_UNSIGNED_SHORT,
               idx);
  log_error("COLOR_INDEX for DEPTH_COMPONENT");
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 2, GL_COLOR_INDEX, GL_UNSIGNED_SHORT, idx);
  log_error("COLOR_INDEX sub-image of a depth texture");
  GLint format = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &format);
  log_int("depth texture kept: GL_TEXTURE_INTERNAL_FORMAT", format);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, base);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_BITMAP, bits);
  log_error("RGBA with GL_BITMAP");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_COLOR_INDEX, GL_UNSIGNED_SHORT_5_6_5, idx);
  log_error("COLOR_INDEX with 5_6_5");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, base);
  log_error("STENCIL_INDEX");
  ci_log_texels("RGBA texture kept", GL_TEXTURE_2D, 16);
  return case_finish();
}
