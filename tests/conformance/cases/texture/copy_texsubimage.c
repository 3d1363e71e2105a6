/* glCopyTexSubImage2D (GL 1.5 3.8.2) into a defined checkerboard texture: a framebuffer
 * rectangle replaces texels (3, 2)..(10, 9). A rectangle past the image, or into an undefined
 * level, is GL_INVALID_VALUE / GL_INVALID_OPERATION. */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 48);
  tex_stage();
  /* flat colours: the copied bytes do not depend on how colours are interpolated */
  static const GLfloat quads[4][3] = {{1, 0.5f, 0}, {0, 0.5f, 1}, {1, 1, 1}, {0.2f, 0.8f, 0.2f}};
  glBegin(GL_QUADS);
  for (int q = 0; q < 4; ++q) {
    const float x = 8.0f * (float)(q % 2), y = 8.0f * (float)(q / 2);
    glColor3fv(quads[q]);
    glVertex2f(x, y);
    glVertex2f(x + 8, y);
    glVertex2f(x + 8, y + 8);
    glVertex2f(x, y + 8);
  }
  glEnd();
  static GLubyte img[16 * 16 * 4];
  const GLubyte a[4] = {40, 40, 160, 255}, b[4] = {200, 200, 200, 255};
  tex_checker(img, 16, 4, a, b);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 3, 2, 4, 4, 8, 8);
  log_error("glCopyTexSubImage2D");
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 12, 12, 0, 0, 8, 8);
  log_error("past the image");
  glCopyTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 0, 0, 1, 1);
  log_error("undefined level");
  tex_params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  glEnable(GL_TEXTURE_2D);
  tex_quad(32, 0, 80, 48, 0, 0, 1, 1);
  GLubyte back[16 * 16 * 4];
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
  log_bytes("row 5", 64, back + 5 * 64);
  return case_finish();
}
