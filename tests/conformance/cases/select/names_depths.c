/* Selection: nested names over quads at three depths; each hit record's name count, min/max
 * window depth (scaled to 2^32 - 1) and names, and glRenderMode's hit count. */
#include "select_log.h"

static void quad(float x, float y, float z) {
  glBegin(GL_QUADS);
  glVertex3f(x, y, z);
  glVertex3f(x + 0.5f, y, z);
  glVertex3f(x + 0.5f, y + 0.5f, z);
  glVertex3f(x, y + 0.5f, z);
  glEnd();
}

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  GLuint buf[64];
  glSelectBuffer(64, buf);
  GLint mode;
  log_int("glRenderMode(GL_SELECT) from GL_RENDER", glRenderMode(GL_SELECT));
  glGetIntegerv(GL_RENDER_MODE, &mode);
  log_int("GL_RENDER_MODE is GL_SELECT", mode == GL_SELECT);
  glInitNames();
  glPushName(1);
  quad(-0.9f, -0.9f, 0.5f); /* depth 0.25 */
  glLoadName(2);
  quad(0.0f, 0.0f, -0.5f); /* depth 0.75 */
  glPushName(20);
  quad(-0.25f, -0.25f, 0.0f); /* depth 0.5 */
  glBegin(GL_TRIANGLES);      /* a sloped triangle: depths 0.05 .. 0.95 */
  glVertex3f(-1.0f, -1.0f, 0.9f);
  glVertex3f(1.0f, -1.0f, -0.9f);
  glVertex3f(0.0f, 0.5f, 0.0f);
  glEnd();
  glPopName();
  glLoadName(3);
  quad(2.0f, 2.0f, 0.0f); /* outside the view volume: no hit */
  glLoadName(4);
  glBegin(GL_LINES);
  glVertex3f(-0.5f, 0.0f, 0.2f);
  glVertex3f(0.5f, 0.0f, -0.2f);
  glEnd();
  glLoadName(5);
  glBegin(GL_POINTS);
  glVertex3f(0.1f, 0.1f, 0.6f);
  glEnd();
  GLint depth;
  glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
  log_int("GL_NAME_STACK_DEPTH", depth);
  GLint hits = glRenderMode(GL_RENDER);
  log_records("hits", hits, buf, 64);
  glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
  log_int("GL_NAME_STACK_DEPTH after glRenderMode(GL_RENDER)", depth);
  log_int("glRenderMode(GL_RENDER) again", glRenderMode(GL_RENDER));
  log_error("after selection");
  /* Nothing was drawn while selecting. */
  glClearColor(0.2f, 0.2f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glSelectBuffer(64, buf);
  glRenderMode(GL_SELECT);
  glColor3f(1, 1, 1);
  quad(-0.5f, -0.5f, 0.0f);
  glRenderMode(GL_RENDER);
  return case_finish();
}
