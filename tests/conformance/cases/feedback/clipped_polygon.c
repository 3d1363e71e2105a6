/* Feedback of a triangle clipped by the view volume (x = 32): the clipped polygon as
 * triangles, each a GL_POLYGON_TOKEN with 3 vertices. */
#include "feedback_log.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  case_pixel_projection();
  GLfloat buf[512];
  glFeedbackBuffer(512, GL_3D, buf);
  glRenderMode(GL_FEEDBACK);
  glPassThrough(1); /* clipped by x = 32 */
  glBegin(GL_TRIANGLES);
  glVertex3f(20, 4, 0);
  glVertex3f(44, 4, 0);
  glVertex3f(20, 28, 0);
  glEnd();
  GLint n = glRenderMode(GL_RENDER);
  log_int("glRenderMode(GL_RENDER)", n);
  log_feedback(n, buf, 3);
  log_error("after feedback");
  return case_finish();
}
