/* GL_FOG_COORDINATE_SOURCE GL_FOG_COORDINATE: the fog coordinate comes from glFogCoordf
 * per vertex, not from the depth; then back to GL_FRAGMENT_DEPTH. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

#include <GL/glext.h>

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLfloat fogColor[4] = {0, 0.3f, 0.9f, 1};
  glEnable(GL_FOG);
  glFogfv(GL_FOG_COLOR, fogColor);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 0);
  glFogf(GL_FOG_END, 10);
  glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
  glColor3f(1, 0.8f, 0.1f);
  glBegin(GL_QUADS);
  glFogCoordf(0);
  glVertex2f(4, 4);
  glFogCoordf(10);
  glVertex2f(60, 4);
  glFogCoordf(5);
  glVertex2f(60, 30);
  glFogCoordf(2);
  glVertex2f(4, 30);
  glEnd();
  GLfloat c;
  glGetFloatv(GL_CURRENT_FOG_COORDINATE, &c);
  log_float("GL_CURRENT_FOG_COORDINATE", c);
  GLint src;
  glGetIntegerv(GL_FOG_COORDINATE_SOURCE, &src);
  log_int("GL_FOG_COORDINATE_SOURCE", src);
  glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
  glRectf(4, 34, 60, 60); /* z = 0: distance 0, no fog */
  glFogi(GL_FOG_COORDINATE_SOURCE, GL_DEPTH);
  log_error("glFogi(GL_FOG_COORDINATE_SOURCE, GL_DEPTH)");
  return case_finish();
}
