/* glDrawPixels GL_DEPTH_COMPONENT (float, unsigned short, unsigned int): fragments with the
 * image's depth and the raster colour go through the depth test; the depth buffer is read back.
 */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 16);
  case_pixel_projection();
  glClearDepth(0.5);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  GLfloat f[16 * 16];
  GLushort us[16 * 16];
  GLuint ui[16 * 16];
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      f[y * 16 + x] = (x + y) / 30.0f;
      us[y * 16 + x] = (GLushort)(x * 4369);
      ui[y * 16 + x] = (GLuint)y * 268435456u;
    }
  glColor3f(1, 0, 0);
  glRasterPos2i(0, 0);
  glDrawPixels(16, 16, GL_DEPTH_COMPONENT, GL_FLOAT, f);
  glColor3f(0, 1, 0);
  glRasterPos2i(16, 0);
  glDrawPixels(16, 8, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, us);
  glColor3f(0, 0, 1);
  glRasterPos2i(16, 8);
  glDrawPixels(16, 8, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, ui);
  log_error("glDrawPixels GL_DEPTH_COMPONENT");
  GLfloat z[4];
  glReadPixels(0, 2, 4, 1, GL_DEPTH_COMPONENT, GL_FLOAT, z);
  log_floats("depth row 2", 4, z);
  GLuint zi[4];
  glReadPixels(16, 3, 4, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, zi);
  log_ints("depth as uint", 4, (GLint*)zi);
  return case_finish();
}
