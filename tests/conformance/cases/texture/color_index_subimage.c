/* glTexSubImage1D/2D/3D with GL_COLOR_INDEX data (unsigned short indices and GL_BITMAP) into
 * RGBA textures, a COLOR_INDEX glTexImage2D compiled into a display list (the indices are read
 * at compile time, the maps when it runs). The errors are in color_index_errors. */
#include "color_index_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 16);
  tex_stage();
  ci_maps(16, 16, 8, 2);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  GLubyte base[4 * 16];
  GLushort idx[16];
  ci_test_data(base, idx);
  static const GLubyte bits[4] = {0xA5, 0x3C, 0xF0, 0x81};

  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, base);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 3, 2, GL_COLOR_INDEX, GL_UNSIGNED_SHORT, idx);
  log_error("glTexSubImage2D UNSIGNED_SHORT");
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 3, 4, 1, GL_COLOR_INDEX, GL_BITMAP, bits);
  log_error("glTexSubImage2D BITMAP");
  ci_log_texels("2D", GL_TEXTURE_2D, 16);
  ci_draw_cell(0);

  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, base);
  glTexSubImage1D(GL_TEXTURE_1D, 0, 2, 5, GL_COLOR_INDEX, GL_UNSIGNED_SHORT, idx + 4);
  log_error("glTexSubImage1D");
  ci_log_texels("1D", GL_TEXTURE_1D, 8);

  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, base);
  glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 1, 1, 2, 1, 3, GL_COLOR_INDEX, GL_UNSIGNED_SHORT, idx);
  log_error("glTexSubImage3D");
  ci_log_texels("3D", GL_TEXTURE_3D, 16);

  /* Compiled with these indices, run after they and the maps changed. */
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_COLOR_INDEX, GL_UNSIGNED_SHORT, idx);
  glEndList();
  for (int i = 0; i < 16; ++i) idx[i] = 0;
  ci_maps(32, 4, 16, 4);
  glCallList(list);
  log_error("glCallList COLOR_INDEX");
  ci_log_texels("display list", GL_TEXTURE_2D, 16);
  ci_draw_cell(1);

  return case_finish();
}
