/* Different wrap modes on s and t (GL 1.5 3.8.7): REPEAT on s with CLAMP_TO_EDGE on t, and
 * MIRRORED_REPEAT on s with CLAMP_TO_BORDER on t, GL_LINEAR, over texcoords -1.25..2.25. */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 128, 64);
  tex_stage();
  GLubyte img[4 * 4 * 4];
  tex_gradient(img, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  tex_params(GL_LINEAR, GL_LINEAR, GL_REPEAT);
  const GLfloat border[4] = {0.9f, 0.2f, 0.6f, 1.0f};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  glEnable(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  tex_quad(0, 0, 64, 64, -1.25f, -1.25f, 2.25f, 2.25f);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  tex_quad(64, 0, 128, 64, -1.25f, -1.25f, 2.25f, 2.25f);
  GLint v[2];
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &v[0]);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, &v[1]);
  log_ints("WRAP_S WRAP_T", 2, v);
  return case_finish();
}
