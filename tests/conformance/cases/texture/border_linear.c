/* Images with a border (border = 1, GL 1.5 3.8.1): a 4x4 gradient framed by yellow border
 * texels. GL_CLAMP with GL_LINEAR blends the border texels in at the edges (left), GL_CLAMP
 * with GL_NEAREST never reaches them (middle), GL_CLAMP_TO_BORDER samples them outright
 * (right). The border colour is not used when the image has a border. */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 144, 48);
  tex_stage();
  GLubyte inner[4 * 4 * 4], img[6 * 6 * 4];
  tex_gradient(inner, 4);
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i) {
      GLubyte* t = img + 4 * (j * 6 + i);
      if (i == 0 || j == 0 || i == 5 || j == 5) {
        t[0] = 255, t[1] = 230, t[2] = 0, t[3] = 255;
      } else {
        memcpy(t, inner + 4 * ((j - 1) * 4 + i - 1), 4);
      }
    }
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 6, 1, GL_RGBA, GL_UNSIGNED_BYTE, img);
  log_error("glTexImage2D border 1");
  const GLfloat border[4] = {0, 0, 1, 1};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  GLint v[2];
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v[0]);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_BORDER, &v[1]);
  log_ints("width border", 2, v);
  glEnable(GL_TEXTURE_2D);
  tex_params(GL_LINEAR, GL_LINEAR, GL_CLAMP);
  tex_quad(0, 0, 48, 48, -0.25f, -0.25f, 1.25f, 1.25f);
  tex_params(GL_NEAREST, GL_NEAREST, GL_CLAMP);
  tex_quad(48, 0, 96, 48, -0.25f, -0.25f, 1.25f, 1.25f);
  tex_params(GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_BORDER);
  tex_quad(96, 0, 144, 48, -0.25f, -0.25f, 1.25f, 1.25f);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 6, 2, GL_RGBA, GL_UNSIGNED_BYTE, img);
  log_error("glTexImage2D border 2");
  return case_finish();
}
