/* Fog coordinates from a GL_FOG_COORDINATE_ARRAY (GL 1.4) with glDrawArrays; the array
 * state queries. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

#include <GL/glext.h>

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLfloat verts[] = {4, 4, 60, 4, 60, 60, 4, 60};
  static const GLdouble fog[] = {0, 1, 0.25, 0.75};
  static const GLfloat fogColor[4] = {1, 1, 1, 1};
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 0);
  glFogf(GL_FOG_END, 1);
  glFogfv(GL_FOG_COLOR, fogColor);
  glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
  glColor3f(0.8f, 0.1f, 0.3f);
  glVertexPointer(2, GL_FLOAT, 0, verts);
  glFogCoordPointer(GL_DOUBLE, 0, fog);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_FOG_COORDINATE_ARRAY);
  glDrawArrays(GL_QUADS, 0, 4);
  GLint v[3];
  glGetIntegerv(GL_FOG_COORDINATE_ARRAY, &v[0]);
  glGetIntegerv(GL_FOG_COORDINATE_ARRAY_TYPE, &v[1]);
  glGetIntegerv(GL_FOG_COORDINATE_ARRAY_STRIDE, &v[2]);
  log_ints("GL_FOG_COORDINATE_ARRAY/TYPE/STRIDE", 3, v);
  glFogCoordPointer(GL_INT, 0, fog);
  log_error("glFogCoordPointer(GL_INT)");
  glFogCoordPointer(GL_FLOAT, -1, fog);
  log_error("glFogCoordPointer(stride -1)");
  return case_finish();
}
