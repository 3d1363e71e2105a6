/* glCopyPixels GL_DEPTH with GL_DEPTH_SCALE and GL_DEPTH_BIAS (GL 1.5 4.3.3: processed as
 * glDrawPixels of DEPTH_COMPONENT), read back and shown by a quad at mid depth (GL_LESS). */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  case_pixel_projection();
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glBegin(GL_QUADS); /* a depth ramp from 0.25 (left) to 0.75 (right) in z = -0.5 .. 0.5 */
  glVertex3f(0, 0, 0.5f);
  glVertex3f(16, 0, -0.5f);
  glVertex3f(16, 16, -0.5f);
  glVertex3f(0, 16, 0.5f);
  glEnd();
  glRasterPos2i(16, 0);
  glCopyPixels(0, 0, 16, 16, GL_DEPTH);
  glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
  glPixelTransferf(GL_DEPTH_BIAS, 0.5f);
  glRasterPos2i(0, 16);
  glCopyPixels(0, 0, 16, 16, GL_DEPTH);
  glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
  glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
  log_error("glCopyPixels GL_DEPTH");
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthFunc(GL_LESS);
  glColor3f(0, 1, 0);
  glBegin(GL_QUADS); /* z = 0: depth 0.5, visible where the buffer is farther */
  glVertex2i(0, 0);
  glVertex2i(32, 0);
  glVertex2i(32, 32);
  glVertex2i(0, 32);
  glEnd();
  GLfloat z[4];
  glReadPixels(18, 4, 4, 1, GL_DEPTH_COMPONENT, GL_FLOAT, z);
  log_floats("copied depth", 4, z);
  glReadPixels(2, 20, 4, 1, GL_DEPTH_COMPONENT, GL_FLOAT, z);
  log_floats("scaled depth", 4, z);
  return case_finish();
}
