/* Feedback under glPolygonMode: GL_POINT gives a GL_POINT_TOKEN per vertex whose edge flag is
 * set, GL_LINE a line token per boundary edge (GL 1.5 §3.5.4, §5.3). */
#include "feedback_log.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  case_pixel_projection();
  GLfloat buf[512];
  glFeedbackBuffer(512, GL_3D, buf);
  glRenderMode(GL_FEEDBACK);
  glPassThrough(4); /* polygon mode point, the middle vertex's edge flag off */
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  glBegin(GL_TRIANGLES);
  glVertex3f(2, 20, 0);
  glEdgeFlag(GL_FALSE);
  glVertex3f(12, 20, 0);
  glEdgeFlag(GL_TRUE);
  glVertex3f(2, 30, 0);
  glEnd();
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glPassThrough(5);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glBegin(GL_TRIANGLES);
  glVertex3f(2, 2, 0);
  glVertex3f(12, 2, 0);
  glVertex3f(2, 12, 0);
  glEnd();
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  GLint n = glRenderMode(GL_RENDER);
  log_int("glRenderMode(GL_RENDER)", n);
  log_feedback(n, buf, 3);
  log_error("after feedback");
  return case_finish();
}
