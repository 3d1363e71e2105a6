/* Selection after clipping and culling: a triangle crossing the near plane records the depths
 * of its clipped part; a culled triangle, a line and a point outside the view record nothing;
 * glDepthRange scales the recorded depths; a wide point outside the volume makes no hit. */
#include "select_log.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  GLuint buf[128];
  glSelectBuffer(128, buf);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(0);

  glLoadName(1); /* crosses z = -1 (identity projection: window depth 0): clipped there */
  glBegin(GL_TRIANGLES);
  glVertex3f(-0.5f, -0.5f, -2.0f);
  glVertex3f(0.5f, -0.5f, 0.0f);
  glVertex3f(0.0f, 0.5f, 0.0f);
  glEnd();

  glLoadName(2); /* clockwise: culled */
  glEnable(GL_CULL_FACE);
  glBegin(GL_TRIANGLES);
  glVertex3f(-0.5f, -0.5f, 0.0f);
  glVertex3f(0.0f, 0.5f, 0.0f);
  glVertex3f(0.5f, -0.5f, 0.0f);
  glEnd();
  glDisable(GL_CULL_FACE);

  glLoadName(3); /* entirely left of the view */
  glBegin(GL_LINES);
  glVertex3f(-3.0f, -0.5f, 0.0f);
  glVertex3f(-2.0f, 0.5f, 0.0f);
  glEnd();

  glLoadName(4); /* a wide point whose centre is outside */
  glPointSize(8.0f);
  glBegin(GL_POINTS);
  glVertex3f(1.05f, 0.0f, 0.0f);
  glEnd();
  glPointSize(1.0f);

  glLoadName(5); /* a line clipped by the right edge, from depth 0.25 */
  glBegin(GL_LINES);
  glVertex3f(0.0f, 0.0f, 0.5f);
  glVertex3f(3.0f, 0.0f, -0.5f);
  glEnd();

  glLoadName(6); /* depth range [0.2, 0.6] */
  glDepthRange(0.2, 0.6);
  glBegin(GL_POINTS);
  glVertex3f(0.0f, 0.0f, -1.0f);
  glVertex3f(0.0f, 0.0f, 1.0f);
  glEnd();
  glDepthRange(0.0, 1.0);

  glLoadName(7); /* a user clip plane removes the point */
  GLdouble plane[4] = {1, 0, 0, 0};
  glClipPlane(GL_CLIP_PLANE0, plane);
  glEnable(GL_CLIP_PLANE0);
  glBegin(GL_POINTS);
  glVertex3f(-0.5f, 0.0f, 0.0f);
  glEnd();
  glDisable(GL_CLIP_PLANE0);

  glLoadName(8); /* GL_LINE polygon mode still hits */
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

  log_records("hits", glRenderMode(GL_RENDER), buf, 128);
  log_error("after selection");
  return case_finish();
}
