/* Secondary colours from a GL_SECONDARY_COLOR_ARRAY (unsigned bytes) with GL_COLOR_SUM;
 * the array state queries and the size error. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

#include <GL/glext.h>

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLfloat verts[] = {4, 4, 60, 4, 32, 60};
  static const GLubyte sec[] = {200, 0, 0, 0, 200, 0, 0, 0, 200};
  glEnable(GL_COLOR_SUM);
  glColor3f(0.2f, 0.2f, 0.2f);
  glVertexPointer(2, GL_FLOAT, 0, verts);
  glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, 0, sec);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  GLint v[4];
  glGetIntegerv(GL_SECONDARY_COLOR_ARRAY, &v[0]);
  glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_SIZE, &v[1]);
  glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_TYPE, &v[2]);
  glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_STRIDE, &v[3]);
  log_ints("GL_SECONDARY_COLOR_ARRAY/SIZE/TYPE/STRIDE", 4, v);
  glSecondaryColorPointer(4, GL_FLOAT, 0, verts);
  log_error("glSecondaryColorPointer(size 4)");
  GLfloat c[4];
  glGetFloatv(GL_CURRENT_SECONDARY_COLOR, c);
  log_floats("GL_CURRENT_SECONDARY_COLOR after the draw", 4, c);
  return case_finish();
}
