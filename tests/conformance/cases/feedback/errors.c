/* Feedback errors: glFeedbackBuffer with a negative size, a bad type, or in feedback mode;
 * glPassThrough outside feedback mode writes nothing, inside glBegin/glEnd is an error. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  GLfloat buf[32];
  for (int i = 0; i < 32; ++i) buf[i] = -1;
  GLint v;
  glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, &v);
  log_int("GL_FEEDBACK_BUFFER_SIZE initially", v);
  glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, &v);
  log_int("GL_FEEDBACK_BUFFER_TYPE initially GL_2D", v == GL_2D);
  glFeedbackBuffer(-1, GL_2D, buf);
  log_error("glFeedbackBuffer(-1)");
  glFeedbackBuffer(32, GL_COLOR, buf);
  log_error("glFeedbackBuffer(GL_COLOR)");
  glFeedbackBuffer(32, GL_3D, buf);
  log_error("glFeedbackBuffer(32, GL_3D)");
  glPassThrough(5);
  log_error("glPassThrough in GL_RENDER");
  glRenderMode(GL_FEEDBACK);
  glFeedbackBuffer(32, GL_2D, buf);
  log_error("glFeedbackBuffer in GL_FEEDBACK");
  glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, &v);
  log_int("GL_FEEDBACK_BUFFER_TYPE still GL_3D", v == GL_3D);
  glBegin(GL_POINTS);
  glPassThrough(6);
  glEnd();
  log_error("glPassThrough inside glBegin/glEnd");
  glPassThrough(7);
  log_int("glRenderMode(GL_RENDER)", glRenderMode(GL_RENDER));
  log_floats("buffer", 4, buf);
  log_error("after feedback");
  return case_finish();
}
