/* Feedback of polygons: a triangle, a culled triangle and one outside the view (nothing), as
 * tokens and GL_3D vertices (clipped_polygon and polygon_mode test the rest). */
#include "feedback_log.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  case_pixel_projection();
  GLfloat buf[512];
  glFeedbackBuffer(512, GL_3D, buf);
  glRenderMode(GL_FEEDBACK);
  glPassThrough(1);
  glBegin(GL_TRIANGLES);
  glVertex3f(2, 2, 0.5f);
  glVertex3f(12, 2, 0);
  glVertex3f(2, 12, -0.5f);
  glEnd();
  glPassThrough(2); /* a strip: the odd triangle keeps its vertex order */
  glBegin(GL_TRIANGLE_STRIP);
  glVertex3f(14, 2, 0);
  glVertex3f(24, 2, 0);
  glVertex3f(14, 12, 0);
  glVertex3f(24, 12, 0);
  glEnd();
  glPassThrough(3); /* culled */
  glEnable(GL_CULL_FACE);
  glBegin(GL_TRIANGLES);
  glVertex3f(2, 2, 0);
  glVertex3f(2, 12, 0);
  glVertex3f(12, 2, 0);
  glEnd();
  glDisable(GL_CULL_FACE);
  glPassThrough(5); /* entirely outside */
  glBegin(GL_TRIANGLES);
  glVertex3f(40, 40, 0);
  glVertex3f(50, 40, 0);
  glVertex3f(40, 50, 0);
  glEnd();
  GLint n = glRenderMode(GL_RENDER);
  log_int("glRenderMode(GL_RENDER)", n);
  log_feedback(n, buf, 3);
  log_error("after feedback");
  return case_finish();
}
