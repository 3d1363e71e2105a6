/* glDrawPixels colour images go through the fragment pipeline: the depth test against a tilted
 * quad (the raster position's z), the depth written, the scissor test and the colour mask. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glColor3f(0.3f, 0.3f, 0.8f);
  glBegin(GL_QUADS); /* depth 0 at the left to 1 at the right */
  glVertex3f(0, 0, 1);
  glVertex3f(32, 0, -1);
  glVertex3f(32, 32, -1);
  glVertex3f(0, 32, 1);
  glEnd();
  static GLubyte img[32 * 32 * 3];
  for (int i = 0; i < 32 * 32; ++i)
    img[3 * i] = 255, img[3 * i + 1] = (GLubyte)(i % 32 * 8), img[3 * i + 2] = 0;
  glRasterPos3f(0, 0, 0); /* depth 0.5: in front of the right half only */
  glDrawPixels(32, 16, GL_RGB, GL_UNSIGNED_BYTE, img);
  glEnable(GL_SCISSOR_TEST);
  glScissor(4, 20, 20, 8);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  glRasterPos3f(0, 16, -0.9f); /* depth 0.95 */
  glDrawPixels(32, 16, GL_RGB, GL_UNSIGNED_BYTE, img);
  log_error("glDrawPixels through the depth test");
  GLfloat z[3];
  glReadPixels(2, 4, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z[0]);
  glReadPixels(30, 4, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z[1]);
  glReadPixels(23, 22, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z[2]);
  log_floats("depth after", 3, z);
  return case_finish();
}
