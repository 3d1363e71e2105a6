/* Feedback overflow: values are written until the buffer is full and never past it;
 * glRenderMode returns -1. A buffer that fits exactly returns its size. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  case_pixel_projection();
  GLfloat buf[16];
  for (int i = 0; i < 16; ++i) buf[i] = -7.0f;
  glFeedbackBuffer(5, GL_2D, buf);
  glRenderMode(GL_FEEDBACK);
  glBegin(GL_POINTS);
  glVertex2f(1, 1);
  glVertex2f(2, 2);
  glVertex2f(3, 3);
  glEnd();
  log_int("glRenderMode(GL_RENDER), 9 values in 5", glRenderMode(GL_RENDER));
  log_floats("buffer (5 values, then untouched)", 16, buf);
  for (int i = 0; i < 16; ++i) buf[i] = -7.0f;
  glFeedbackBuffer(6, GL_2D, buf);
  glRenderMode(GL_FEEDBACK);
  glBegin(GL_POINTS);
  glVertex2f(4, 4);
  glVertex2f(5, 5);
  glEnd();
  glPassThrough(9);
  log_int("glRenderMode(GL_RENDER), 8 values in 6", glRenderMode(GL_RENDER));
  log_floats("buffer", 8, buf);
  glFeedbackBuffer(6, GL_2D, buf);
  glRenderMode(GL_FEEDBACK);
  glBegin(GL_POINTS);
  glVertex2f(6, 6);
  glVertex2f(7, 7);
  glEnd();
  log_int("glRenderMode(GL_RENDER), 6 values in 6", glRenderMode(GL_RENDER));
  glRenderMode(GL_FEEDBACK);
  log_int("glRenderMode(GL_RENDER), nothing fed back", glRenderMode(GL_RENDER));
  log_error("after feedback");
  return case_finish();
}
