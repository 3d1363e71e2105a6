/* Every GL_TEXTURE_COMPARE_FUNC (GL 1.5 3.8.14, the eight functions of 1.5) on a 2x2 depth
 * texture of 0.25 / 0.5 / 0.75 / 1, NEAREST, r rising across each cell. */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 32);
  tex_stage();
  const GLfloat d[4] = {0.25f, 0.5f, 0.75f, 1.0f};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d);
  glEnable(GL_TEXTURE_2D);
  tex_params(GL_NEAREST, GL_NEAREST, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
  const GLenum funcs[8] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                           GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
  for (int k = 0; k < 8; ++k) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, (GLint)funcs[k]);
    log_error("compare func");
    const float x = 16.0f * (float)(k % 4), y = 16.0f * (float)(k / 4);
    tex_quad_r(x, y, x + 16, y + 16, 0.125f, 0.875f);
  }
  return case_finish();
}
